#include "mxkit/flatten/definitions.h"

#include "mxkit/library/core_libraries.h"

namespace mxkit {

bool FlattenDefinitions::isCore(const Found& found) const {
    return found.nodedef && found.set != &own() && isInCoreLibrary(libraries(), found.nodedef->element);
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
