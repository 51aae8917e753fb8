#include "mxkit/eval/library_lookup.h"

namespace mxkit::eval {

LibraryLookup::LibraryLookup(const Document& document, const LibrarySet& libraries) : libraries_(libraries) {
    own_.addDocument(document);
}

const Element* LibraryLookup::findNodeDef(std::string_view name) const {
    if (const NodeDef* nd = own_.nodeDef(name)) return nd->element;
    if (const NodeDef* nd = libraries_.nodeDef(name)) return nd->element;
    return nullptr;
}

const Element* LibraryLookup::nodedefFor(const Element& node, std::string& why) const {
    if (std::string_view explicitName = node.attribute("nodedef"); !explicitName.empty()) {
        const Element* nd = findNodeDef(explicitName);
        if (!nd) why = "its nodedef '" + std::string(explicitName) + "' does not exist";
        return nd;
    }
    NodeDefResolution own = own_.resolveNodeDef(node);
    if (own.nodedef) return own.nodedef->element;
    NodeDefResolution lib = libraries_.resolveNodeDef(node);
    if (lib.nodedef) return lib.nodedef->element;
    why = lib.message;
    return nullptr;
}

std::optional<Implementation> LibraryLookup::implementationFor(const Element& nodedef, std::string_view target) const {
    std::string name(nodedef.name());
    const ImplementationDef* impl = own_.implementationFor(name, target);
    if (!impl) impl = libraries_.implementationFor(name, target);
    if (!impl) return std::nullopt;
    Implementation out;
    out.element = impl->element;
    if (impl->kind == ImplementationDef::Kind::NodeGraph) out.nodegraph = impl->element;
    else out.function = std::string(impl->element->attribute("function"));
    return out;
}

const Element* LibraryLookup::findGeomPropDef(std::string_view name) const {
    for (const LibrarySet* set : {&own_, &libraries_}) {
        const Element* e = set->element(name);
        if (e && e->category == "geompropdef") return e;
    }
    return nullptr;
}

}  // namespace mxkit::eval
