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

std::vector<MaterialShader> materialShaders(const Element& material, const Element& root,
                                            std::vector<const Element*>* unresolved) {
    std::vector<MaterialShader> shaders;
    GraphNodes nodes;
    for (const Element& input : material.children) {
        if (!input.isElement() || !input.is("input") || !isShaderType(input.type())) continue;
        Connection c = connectionOf(input, root, root, nodes);
        MaterialShader found{&input, nullptr, &root};
        if (c.kind == Connection::Kind::Node) {
            found.shader = c.node;
        } else if (c.kind == Connection::Kind::GraphOutput || c.kind == Connection::Kind::DocumentOutput) {
            // The node behind the output, in the output's own graph.
            const Element& graph = c.kind == Connection::Kind::GraphOutput ? *c.nodeGraph : root;
            Connection behind = connectionOf(*c.output, graph, root, nodes);
            if (behind.kind == Connection::Kind::Node) {
                found.shader = behind.node;
                found.graph = &graph;
            }
        }
        if (!found.shader) {
            if (c.kind != Connection::Kind::None && unresolved) unresolved->push_back(&input);
            continue;
        }
        bool seen = std::any_of(shaders.begin(), shaders.end(), [&](const MaterialShader& s) { return s.shader == found.shader; });
        if (!seen) shaders.push_back(found);
    }
    return shaders;
}

}  // namespace mxkit
