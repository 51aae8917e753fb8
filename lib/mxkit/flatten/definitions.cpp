#include "mxkit/flatten/definitions.h"

#include "mxkit/flatten/core_library.h"

namespace mxkit {

bool FlattenDefinitions::isCore(const Found& found) const {
    if (!found.nodedef || found.set == &own()) return false;
    const LibraryFile* file = libraries().fileOf(found.nodedef->element);
    if (!file) return false;
    if (file->root.empty()) return isCoreLibraryFile(file->path);
    // Only the folders from the root down count: a checkout under ~/stdlib/ does not make a library core.
    std::filesystem::path root = file->root.lexically_normal();
    if (!root.has_filename()) root = root.parent_path();
    return isCoreLibraryFile(root.filename() / file->path.lexically_normal().lexically_relative(root));
}

const Element* FlattenDefinitions::graphImplementation(const Found& found) const {
    if (!found.nodedef) return nullptr;
    for (const LibrarySet* set : {found.set, found.set == &own() ? &libraries() : &own()}) {
        for (const ImplementationDef* impl : set->implementationsOf(found.nodedef->name))
            if (impl->kind == ImplementationDef::Kind::NodeGraph && impl->target.empty()) return impl->element;
    }
    return nullptr;
}

}  // namespace mxkit
