#include "mxkit/flatten/definitions.h"

#include "mxkit/flatten/core_library.h"

namespace mxkit {

FlattenDefinitions::FlattenDefinitions(const Document& document, const LibrarySet& libraries) : libraries_(libraries) {
    own_.addDocument(document);
}

FlattenDefinitions::Found FlattenDefinitions::nodeDef(std::string_view name) const {
    if (const NodeDef* nd = own_.nodeDef(name)) return {nd, &own_};
    if (const NodeDef* nd = libraries_.nodeDef(name)) return {nd, &libraries_};
    return {};
}

FlattenDefinitions::Found FlattenDefinitions::nodedefFor(const Element& node, std::string& why) const {
    if (std::string_view explicitName = node.attribute("nodedef"); !explicitName.empty()) {
        Found found = nodeDef(explicitName);
        if (!found.nodedef) why = "its nodedef '" + std::string(explicitName) + "' does not exist";
        return found;
    }
    NodeDefResolution own = own_.resolveNodeDef(node);
    if (own.nodedef) return {own.nodedef, &own_};
    NodeDefResolution lib = libraries_.resolveNodeDef(node);
    if (lib.nodedef) return {lib.nodedef, &libraries_};
    why = lib.message;
    return {};
}

bool FlattenDefinitions::isCore(const Found& found) const {
    if (!found.nodedef || found.set == &own_) return false;
    const LibraryFile* file = libraries_.fileOf(found.nodedef->element);
    if (!file) return false;
    if (file->root.empty()) return isCoreLibraryFile(file->path);
    // Only the folders from the root down count: a checkout under ~/stdlib/ does not make a library core.
    std::filesystem::path root = file->root.lexically_normal();
    if (!root.has_filename()) root = root.parent_path();
    return isCoreLibraryFile(root.filename() / file->path.lexically_normal().lexically_relative(root));
}

const Element* FlattenDefinitions::graphImplementation(const Found& found) const {
    if (!found.nodedef) return nullptr;
    for (const LibrarySet* set : {found.set, found.set == &own_ ? &libraries_ : &own_}) {
        for (const ImplementationDef* impl : set->implementationsOf(found.nodedef->name))
            if (impl->kind == ImplementationDef::Kind::NodeGraph && impl->target.empty()) return impl->element;
    }
    return nullptr;
}

}  // namespace mxkit
