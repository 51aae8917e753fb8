#include "mxkit/semantics/resolution.h"

#include <algorithm>
#include <set>

#include "mxkit/model/qualified_name.h"
#include "mxkit/semantics/connections.h"

namespace mxkit {

NodeDefResolution resolveNodeDef(const LibrarySet& own, const LibrarySet& libraries, const Element& node,
                                 std::string_view target, std::string_view ns) {
    // The name qualified by the namespace in force, or empty when that is the name as written.
    auto qualified = [&](std::string_view name) {
        if (ns.empty() || isQualifiedBy(ns, name)) return std::string();
        return qualifyName(ns, name);
    };
    if (node.hasAttribute("nodedef")) {
        // An explicit nodedef= may name a library nodedef from a document that defines others.
        std::string_view written = node.attribute("nodedef");
        const std::string inNamespace = qualified(written);
        for (std::string_view name : {std::string_view(inNamespace), written}) {
            if (name.empty()) continue;
            const NodeDef* n = own.nodeDef(name);
            if (!n) n = libraries.nodeDef(name);
            if (!n) continue;
            NodeDefResolution r;
            r.nodedef = n;
            r.via = NodeDefResolution::Via::Explicit;
            return r;
        }
        return libraries.resolveNodeDef(node, target);
    }
    if (const std::string category = qualified(node.category); !category.empty()) {
        NodeDefResolution r = own.resolveNodeDef(node, target, category);
        if (!r.nodedef) r = libraries.resolveNodeDef(node, target, category);
        if (r.nodedef) return r;
    }
    NodeDefResolution ownMatch = own.resolveNodeDef(node, target);
    if (ownMatch.nodedef) return ownMatch;
    // A namespaced category ("ns:node") needs nothing more: the namespace in force at a nodedef qualifies
    // its node when definitions are indexed (library/document_index.cpp).
    return libraries.resolveNodeDef(node, target);
}

DocumentDefinitions::DocumentDefinitions(const Document& document, const LibrarySet& libraries)
    : libraries_(&libraries) {
    own_.inheritFrom(&libraries);
    own_.addDocument(document);
}

DocumentDefinitions::DocumentDefinitions(const Document& document, const LibrarySet& libraries, Borrow)
    : libraries_(&libraries) {
    own_.inheritFrom(&libraries);
    own_.addBorrowedDocument(document);
}

DocumentDefinitions::Found DocumentDefinitions::record(const Element& nodedef) const {
    // Most nodedefs are indexed under their name as written; the index by element (built on its first use)
    // answers for the rest, whose name a namespace qualifies.
    if (Found found = nodeDef(nodedef.name()); found && found.nodedef->element == &nodedef) return found;
    if (const NodeDef* nd = own_.nodeDefOf(nodedef)) return {nd, &own_};
    if (const NodeDef* nd = libraries_->nodeDefOf(nodedef)) return {nd, libraries_};
    return {};
}

DocumentDefinitions::Found DocumentDefinitions::nodeDef(std::string_view name) const {
    if (const NodeDef* nd = own_.nodeDef(name)) return {nd, &own_};
    if (const NodeDef* nd = libraries_->nodeDef(name)) return {nd, libraries_};
    return {};
}

DocumentDefinitions::Found DocumentDefinitions::nodedefFor(const Element& node, std::string& why, std::string_view ns) const {
    NodeDefResolution r = resolve(node, {}, ns);
    if (!r.nodedef) {
        why = r.message;
        return {};
    }
    return {r.nodedef, own_.nodeDef(r.nodedef->name) == r.nodedef ? &own_ : libraries_};
}

const LibrarySet& DocumentDefinitions::setOf(const NodeDef& nodedef) const {
    return own_.nodeDef(nodedef.name) == &nodedef ? own_ : *libraries_;
}

std::vector<PortDef> DocumentDefinitions::allInputs(const NodeDef& nodedef) const { return setOf(nodedef).allInputs(nodedef); }

std::vector<PortDef> DocumentDefinitions::allOutputs(const NodeDef& nodedef) const {
    return setOf(nodedef).allOutputs(nodedef);
}

const ImplementationDef* DocumentDefinitions::implementationFor(std::string_view nodedefName, std::string_view target) const {
    if (const ImplementationDef* impl = own_.implementationFor(nodedefName, target)) return impl;
    return libraries_->implementationFor(nodedefName, target);
}

const Element* DocumentDefinitions::element(std::string_view name) const {
    if (const Element* e = own_.element(name)) return e;
    return libraries_->element(name);
}

bool isShaderType(std::string_view type) {
    return type.size() > 6 && type.substr(type.size() - 6) == "shader";
}

namespace {

struct ShaderSearch {
    const Element& root;
    std::vector<const Element*>* unresolved;
    const DocumentDefinitions* definitions;
    GraphNodes nodes;
    std::vector<MaterialShader> shaders;
    std::set<const Element*> visited;  // material nodes whose shaders were taken, against a cycle of graphs

    void material(const Element& node, const Element& graph) {
        if (!visited.insert(&node).second) return;
        if (node.is("output")) {
            // A material-typed output stands for the material node behind it (as MaterialX's renderable
            // material discovery takes it).
            if (const Element* behind = nodeBehind(node, graph); behind && behind->type() == "material")
                material(*behind, *behindGraph);
            return;
        }
        const std::size_t before = shaders.size();
        for (const Element& input : node.children)
            if (input.isElement() && input.is("input") && isShaderType(input.type())) shaderOf(input, node, graph);
        if (shaders.size() == before && definitions) implementation(node);
    }

    // The node `port` is connected to: by nodename in `graph`, or through a nodegraph's (or the document's)
    // output to the node behind it, in the output's own graph (left in behindGraph).
    const Element* behindGraph = nullptr;
    const Element* nodeBehind(const Element& port, const Element& graph) {
        Connection c = connectionOf(port, graph, root, nodes);
        behindGraph = &graph;
        if (c.kind == Connection::Kind::Node) return c.node;
        if (c.kind != Connection::Kind::GraphOutput && c.kind != Connection::Kind::DocumentOutput) return nullptr;
        const Element& outputGraph = c.kind == Connection::Kind::GraphOutput ? *c.nodeGraph : root;
        Connection behind = connectionOf(*c.output, outputGraph, root, nodes);
        behindGraph = &outputGraph;
        return behind.kind == Connection::Kind::Node ? behind.node : nullptr;
    }

    void shaderOf(const Element& input, const Element& node, const Element& graph) {
        MaterialShader found{&input, nodeBehind(input, graph), behindGraph, &node, &graph};
        if (!found.shader) {
            if (connectionOf(input, graph, root, nodes).kind != Connection::Kind::None && unresolved)
                unresolved->push_back(&input);
            return;
        }
        bool seen = std::any_of(shaders.begin(), shaders.end(), [&](const MaterialShader& s) { return s.shader == found.shader; });
        if (!seen) shaders.push_back(found);
    }

    // getShaderNodes' fallback for a material node whose inputs reach no shader: the material nodes its
    // implementation graph's material-typed outputs reach, upstream through the graph's nodes.
    void implementation(const Element& node) {
        std::string why;
        DocumentDefinitions::Found found = definitions->nodedefFor(node, why);
        if (!found) return;
        const ImplementationDef* impl = definitions->implementationFor(found.nodedef->name, {});
        if (!impl || impl->kind != ImplementationDef::Kind::NodeGraph) return;
        const Element& graph = *impl->element;
        std::set<const Element*> reached;
        std::vector<const Element*> pending;
        for (const PortDef& out : definitions->allOutputs(*found.nodedef)) {
            if (out.type != "material") continue;
            const Element* graphOutput = nodes.output(graph, out.name);
            if (!graphOutput) continue;
            Connection c = connectionOf(*graphOutput, graph, root, nodes);
            if (c.kind == Connection::Kind::Node) pending.push_back(c.node);
        }
        while (!pending.empty()) {
            const Element* upstream = pending.back();
            pending.pop_back();
            if (!reached.insert(upstream).second) continue;
            if (upstream->type() == "material") material(*upstream, graph);
            // Depth first, inputs in their order (MaterialX's GraphIterator): the first on top of the stack.
            for (auto in = upstream->children.rbegin(); in != upstream->children.rend(); ++in) {
                if (!in->isElement() || !in->is("input")) continue;
                Connection c = connectionOf(*in, graph, root, nodes);
                if (c.kind == Connection::Kind::Node) pending.push_back(c.node);
            }
        }
    }
};

}  // namespace

std::vector<MaterialShader> materialShaders(const Element& material, const Element& root,
                                            std::vector<const Element*>* unresolved,
                                            const DocumentDefinitions* definitions, const Element* graph) {
    ShaderSearch search{root, unresolved, definitions, {}, {}, {}};
    search.material(material, graph ? *graph : root);
    return std::move(search.shaders);
}

}  // namespace mxkit
