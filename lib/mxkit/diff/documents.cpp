#include "mxkit/diff/documents.h"

#include <algorithm>
#include <map>
#include <set>

#include <fmt/core.h>

#include "mxkit/resolve/loader.h"
#include "mxkit/semantics/connections.h"
#include "mxkit/semantics/inheritance.h"
#include "mxkit/semantics/resolution.h"

namespace mxkit::diff {
namespace {

std::vector<std::filesystem::path> documentFiles(const std::vector<std::filesystem::path>& paths) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const std::filesystem::path& p : paths) {
        if (!std::filesystem::is_directory(p, ec)) {
            files.push_back(p);
            continue;
        }
        std::vector<std::filesystem::path> found;
        for (auto it = std::filesystem::recursive_directory_iterator(p, ec); !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
            if (std::error_code entryError; it->is_regular_file(entryError) && it->path().extension() == ".mtlx")
                found.push_back(it->path());
        std::sort(found.begin(), found.end());
        files.insert(files.end(), found.begin(), found.end());
    }
    return files;
}

struct Walker {
    const Element& root;
    const DocumentDefinitions& definitions;
    GraphNodes nodes;
    // OLD nodedef name -> the nodes resolving to it, as "path" with the element.
    std::map<std::string, std::vector<std::pair<std::string, const Element*>>> users;
    std::map<const Element*, std::string> nodedefOf;

    void walk(const Element& graph, const std::string& prefix, std::vector<const Element*>& chain) {
        chain.push_back(&graph);
        for (const Element& child : graph.children) {
            if (!isNodeElement(child)) {
                if (child.is("nodegraph")) walk(child, prefix + std::string(child.name()) + "/", chain);
                continue;
            }
            std::string why;
            chain.push_back(&child);
            DocumentDefinitions::Found found = definitions.nodedefFor(child, why, activeNamespace(chain));
            chain.pop_back();
            if (!found) continue;
            users[found.nodedef->name].emplace_back(prefix + std::string(child.name()), &child);
            nodedefOf[&child] = found.nodedef->name;
        }
        chain.pop_back();
    }

    // The nodes upstream of `node` (itself included) in `graph`, through nodename and nodegraph= connections.
    void upstream(const Element& node, const Element& graph, std::set<const Element*>& seen) {
        if (!seen.insert(&node).second) return;
        for (const Element& port : node.children) {
            if (!port.is("input")) continue;
            Connection c = connectionOf(port, graph, root, nodes);
            if (c.kind == Connection::Kind::Node && c.node) upstream(*c.node, graph, seen);
            if (c.kind == Connection::Kind::GraphOutput && c.nodeGraph)
                for (const Element& inner : c.nodeGraph->children)
                    if (isNodeElement(inner)) upstream(inner, *c.nodeGraph, seen);
        }
    }
};

std::string where(const Element& e, const std::string& path) { return fmt::format("{}: {}", e.location.str(), path); }

}  // namespace

Diagnostics markAffected(std::vector<Change>& changes, const InterfaceDiff& interface, const LibraryVersion& oldVersion,
                         const std::vector<std::filesystem::path>& documents, const SearchPath& searchPath) {
    Diagnostics problems;
    // A change names NEW's nodedef; the documents resolve OLD's.
    std::map<std::string, std::vector<Change*>> byOldName;
    for (Change& c : changes) {
        if (c.impact == Impact::Compatible || c.nodedef.empty()) continue;
        auto m = interface.matched.find(c.nodedef);
        byOldName[m != interface.matched.end() ? m->second : c.nodedef].push_back(&c);
    }
    if (byOldName.empty()) return problems;
    for (const std::filesystem::path& file : documentFiles(documents)) {
        LoadResult loaded = loadDocument(file, searchPath);
        for (const Diagnostic& d : loaded.diagnostics)
            if (d.severity == Severity::Error) problems.push_back(d);
        if (!loaded.document) continue;
        const Element& root = loaded.document->root;
        DocumentDefinitions definitions(*loaded.document, oldVersion.evaluation);
        Walker walker{root, definitions, {}, {}, {}};
        std::vector<const Element*> chain;
        walker.walk(root, "", chain);
        for (const auto& [oldName, users] : walker.users) {
            auto it = byOldName.find(oldName);
            if (it == byOldName.end()) continue;
            for (Change* c : it->second)
                for (const auto& [path, node] : users) c->affected.push_back(where(*node, path));
        }
        // Materials whose shaders reach an affected node.
        for (const Element& child : root.children) {
            if (!isNodeElement(child) || child.type() != "material") continue;
            std::set<const Element*> reached;
            for (const MaterialShader& shader : materialShaders(child, root, nullptr, &definitions))
                walker.upstream(*shader.shader, shader.graph ? *shader.graph : root, reached);
            std::set<Change*> hit;
            for (const Element* node : reached) {
                auto n = walker.nodedefOf.find(node);
                if (n == walker.nodedefOf.end()) continue;
                auto it = byOldName.find(n->second);
                if (it != byOldName.end()) hit.insert(it->second.begin(), it->second.end());
            }
            for (Change* c : hit) c->affected.push_back(where(child, "material " + std::string(child.name())));
        }
    }
    return problems;
}

}  // namespace mxkit::diff
