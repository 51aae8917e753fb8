#include "mxkit/library/document_definitions.h"

namespace mxkit {

DocumentDefinitions::DocumentDefinitions(const Document& document, const LibrarySet& libraries) : libraries_(libraries) {
    own_.addDocument(document);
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
