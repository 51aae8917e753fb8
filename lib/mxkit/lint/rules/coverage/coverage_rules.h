#pragma once
// What the coverage/ rules share: whether a nodedef can be generated for a target, and reading an
// implementation's source.

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>

#include "mxkit/archive/file_tree.h"
#include "mxkit/lint/context.h"
#include "mxkit/semantics/file_reference.h"

namespace mxkit::lint::coverage {

// The implementation of a nodedef for a target, the linted document's own first (as eval finds it).
inline const ImplementationDef* implementationFor(const Definitions& definitions, const std::string& nodedef, const std::string& target) {
    return definitions.implementationFor(nodedef, target);
}

// Whether a nodedef has an implementation for the target, or a nodegraph whose nodes all have one. The
// first nodedef found uncovered is returned in `missing` (the nodedef itself or a node of its graph).
class CoverageCheck {
public:
    CoverageCheck(const Definitions& definitions, std::string target) : definitions_(definitions), target_(std::move(target)) {}

    bool covered(const NodeDef& nodedef, std::string* missing = nullptr) {
        auto known = memo_.find(nodedef.name);
        if (known != memo_.end()) {
            if (!known->second.first && missing) *missing = known->second.second;
            return known->second.first;
        }
        if (!visiting_.insert(nodedef.name).second) return true;  // a cycle is spec/graph-cycle's business
        std::string why = nodedef.name;
        bool ok = false;
        if (const ImplementationDef* impl = implementationFor(definitions_, nodedef.name, target_)) {
            ok = true;
            const Element* graph = nullptr;
            if (impl->kind == ImplementationDef::Kind::NodeGraph) graph = impl->element;
            else if (impl->element && impl->element->hasAttribute("nodegraph"))
                graph = definitions_.element(impl->element->attribute("nodegraph"));
            if (graph) ok = graphCovered(*graph, why);
        }
        visiting_.erase(nodedef.name);
        memo_[nodedef.name] = {ok, why};
        if (!ok && missing) *missing = why;
        return ok;
    }

private:
    bool graphCovered(const Element& graph, std::string& why) {
        for (const Element* node : graph.childElements()) {
            if (node->is("input") || node->is("output") || node->is("token") || !node->isElement()) continue;
            NodeDefResolution r = definitions_.resolveNodeDef(*node);
            if (!r.nodedef) continue;  // an unknown node is spec/unknown-node's finding
            std::string inner;
            if (!covered(*r.nodedef, &inner)) {
                why = inner;
                return false;
            }
        }
        return true;
    }

    const Definitions& definitions_;
    std::string target_;
    std::map<std::string, std::pair<bool, std::string>> memo_;
    std::set<std::string> visiting_;
};

// The text of an implementation's source, or nothing when it cannot be found or read, or is empty: an
// empty file (a placeholder, as the MaterialX corpus ships its sources) says nothing about its functions.
inline std::optional<std::string> readSource(const Element& implementation, const LintContext& context) {
    std::string_view file = implementation.attribute("file");
    if (file.empty()) return std::nullopt;
    FileReference source = locateReference(std::string(file), context.raw->path(), *context.searchPath);
    if (!source.found()) return std::nullopt;
    std::optional<std::string> s = readFileBytes(source.located);
    if (!s || s->find_first_not_of(" \t\r\n") == std::string::npos) return std::nullopt;
    return s;
}

inline bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Whether `word` occurs in `text` with no identifier character on either side.
inline bool containsWord(const std::string& text, const std::string& word) {
    if (word.empty()) return false;
    for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
        bool before = at > 0 && isWordChar(text[at - 1]);
        bool after = at + word.size() < text.size() && isWordChar(text[at + word.size()]);
        if (!before && !after) return true;
    }
    return false;
}

inline std::string qualified(const LintContext& context, std::string_view name) {
    std::string ns(context.raw->root.attribute("namespace"));
    return ns.empty() ? std::string(name) : ns + ":" + std::string(name);
}

}  // namespace mxkit::lint::coverage
