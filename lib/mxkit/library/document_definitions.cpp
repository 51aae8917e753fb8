#include "mxkit/library/document_definitions.h"

namespace mxkit {

DocumentDefinitions::DocumentDefinitions(const Document& document, const LibrarySet& libraries)
    : libraries_(libraries), rootNamespace_(document.root.attribute("namespace")) {
    own_.addDocument(document);
}

DocumentDefinitions::Found DocumentDefinitions::record(const Element& nodedef) const {
    std::string_view name = nodedef.name();
    auto same = [&](std::string_view candidate) -> Found {
        Found found = nodeDef(candidate);
        return found && found.nodedef->element == &nodedef ? found : Found{};
    };
    if (Found found = same(name)) return found;
    if (name.find(':') != std::string_view::npos) return {};
    // Qualified as document_index.cpp qualifies it: by the element's own namespace, else its file root's.
    std::string_view ns = nodedef.attribute("namespace");
    if (ns.empty()) {
        const LibraryFile* file = libraries_.fileOf(&nodedef);
        ns = file && file->document ? file->document->root.attribute("namespace") : std::string_view(rootNamespace_);
    }
    if (ns.empty()) return {};
    return same(std::string(ns) + ":" + std::string(name));
}

DocumentDefinitions::Found DocumentDefinitions::nodeDef(std::string_view name) const {
    if (const NodeDef* nd = own_.nodeDef(name)) return {nd, &own_};
    if (const NodeDef* nd = libraries_.nodeDef(name)) return {nd, &libraries_};
    return {};
}

DocumentDefinitions::Found DocumentDefinitions::nodedefFor(const Element& node, std::string& why) const {
    if (std::string_view explicitName = node.attribute("nodedef"); !explicitName.empty()) {
        Found found = nodeDef(explicitName);
        if (!found) why = "its nodedef '" + std::string(explicitName) + "' does not exist";
        return found;
    }
    NodeDefResolution own = own_.resolveNodeDef(node);
    if (own.nodedef) return {own.nodedef, &own_};
    NodeDefResolution lib = libraries_.resolveNodeDef(node);
    if (lib.nodedef) return {lib.nodedef, &libraries_};
    why = lib.message;
    return {};
}

const ImplementationDef* DocumentDefinitions::implementationFor(std::string_view nodedefName, std::string_view target) const {
    if (const ImplementationDef* impl = own_.implementationFor(nodedefName, target)) return impl;
    return libraries_.implementationFor(nodedefName, target);
}

const Element* DocumentDefinitions::element(std::string_view name) const {
    if (const Element* e = own_.element(name)) return e;
    return libraries_.element(name);
}

}  // namespace mxkit
