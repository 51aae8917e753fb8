#pragma once
// What the spec/ rules share: which elements are nodes, the graph a port belongs to, and how connection
// attributes (nodename, nodegraph, output, interfacename) resolve, following MaterialX's rules.

#include <array>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "mxkit/lint/context.h"

namespace mxkit::lint::spec {

// Categories that are never node instances, at a document's top level or inside a nodegraph.
inline bool isNonNodeCategory(std::string_view c) {
    static constexpr std::string_view kNonNodes[] = {
        "input", "output", "token", "parameter", "nodedef", "nodegraph", "implementation", "typedef", "member",
        "unittypedef", "unitdef", "unit", "geompropdef", "targetdef", "attributedef", "look", "lookgroup",
        "materialassign", "visibility", "propertyset", "propertysetassign", "propertyassign", "property",
        "variantset", "variant", "variantassign", "collection", "geominfo", "geomprop", "backdrop", "comment",
        "generic", "newline", "material", "shaderref", "bindinput", "bindparam", "bindtoken", "override",
        "materialinherit"};
    // Grouped by length once: rules ask this for every element they walk, several times per element and
    // file, and a category is then compared with the few names of its length only.
    constexpr std::size_t kLongest = 24;
    static const auto byLength = [] {
        std::array<std::vector<std::string_view>, kLongest + 1> groups;
        for (std::string_view n : kNonNodes) groups[n.size()].push_back(n);
        return groups;
    }();
    if (c.size() <= kLongest)
        for (std::string_view n : byLength[c.size()])
            if (c == n) return true;
    std::size_t colon = c.find(':');
    return colon != std::string_view::npos && c.substr(colon) == ":include";
}

inline bool isNode(const Element& e) { return e.isElement() && !isNonNodeCategory(e.category); }
inline bool isGraph(const Element& e) { return e.is("nodegraph") || e.is("materialx"); }

// The nodes of each graph by name, built on first use: rules look nodes up once per connection, and a
// linear search per connection would make large graphs quadratic.
class NodeIndex {
public:
    const Element* find(const Element& graph, std::string_view name) {
        auto [it, inserted] = graphs_.try_emplace(&graph);
        if (inserted)
            for (const Element& c : graph.children)
                if (isNode(c)) it->second.emplace(c.name(), &c);
        auto found = it->second.find(name);
        return found == it->second.end() ? nullptr : found->second;
    }

private:
    std::unordered_map<const Element*, std::unordered_map<std::string_view, const Element*>> graphs_;
};

inline const Element* findChildOf(const Element& parent, std::string_view category, std::string_view name) {
    for (const Element& c : parent.children)
        if (c.isElement() && c.category == category && c.name() == name) return &c;
    return nullptr;
}

// A port (input or output) with what it connects to. `graph` is where nodename and output resolve: for a
// node's input, the graph holding the node; for a graph's output, the graph itself.
struct Port {
    const Element* element = nullptr;
    const Element* owner = nullptr;  // the node (or graph, nodedef) the port belongs to
    const Element* graph = nullptr;
};

// Every input and output of a node or graph of the document, with its graph; ports of nodedefs are skipped.
template <typename Visit>
void forEachPort(const Document& document, Visit&& visit) {
    forEachElement(document.root, [&](const Element& e, const std::vector<const Element*>& ancestry) {
        if (!e.is("input") && !e.is("output")) return;
        const Element* owner = ancestry.empty() ? &document.root : ancestry.back();
        if (owner->is("nodedef") || owner->is("implementation")) return;
        const Element* graph = nullptr;
        if (isGraph(*owner) && e.is("input")) {
            // A nodegraph's own input connects to the scope around the graph.
            if (owner == &document.root) return;
            graph = ancestry.size() >= 2 ? ancestry[ancestry.size() - 2] : &document.root;
        } else if (isGraph(*owner)) {
            graph = owner;
        } else if (isNode(*owner)) {
            graph = ancestry.size() >= 2 ? ancestry[ancestry.size() - 2] : &document.root;
            if (!isGraph(*graph)) return;
        } else {
            return;
        }
        visit(Port{&e, owner, graph});
    });
}

// The document's top-level nodegraph of that name, else a library's.
inline const Element* findNodeGraph(const LintContext& context, std::string_view name) {
    if (const Element* g = findChildOf(context.document->root, "nodegraph", name)) return g;
    const Element* e = context.definitions->element(name);
    return e && e->is("nodegraph") ? e : nullptr;
}

// The declaration whose inputs an interfacename inside `graph` names: the nodedef of a functional nodegraph,
// else the nodegraph itself. Null for the document root.
struct Interface {
    const Element* graph = nullptr;
    const NodeDef* nodedef = nullptr;
};
inline Interface interfaceOf(const LintContext& context, const Element& graph) {
    Interface i;
    // At the top level, interfacename names an <input> of the document itself.
    i.graph = &graph;
    if (!graph.is("nodegraph")) return i;
    i.nodedef = context.definitions->nodeDefOfGraph(graph);
    return i;
}

// The type of the interface input named `name`, or empty when there is none.
inline std::string interfaceInputType(const LintContext& context, const Interface& i, std::string_view name) {
    if (i.nodedef) {
        for (const PortDef& p : context.definitions->allInputs(*i.nodedef))
            if (p.name == name) return p.type.empty() ? std::string("?") : p.type;
        return {};
    }
    if (i.graph)
        for (const Element& c : i.graph->children)
            if (c.isElement() && (c.is("input") || c.is("token")) && c.name() == name)
                return std::string(c.type().empty() ? "?" : c.type());
    return {};
}

// The outputs of a node: its nodedef's when it resolves, else nothing.
inline std::vector<PortDef> nodeOutputs(const LintContext& context, const Element& node) {
    NodeDefResolution r = context.definitions->resolveNodeDef(node);
    if (!r.nodedef) return {};
    return context.definitions->allOutputs(*r.nodedef);
}

}  // namespace mxkit::lint::spec
