#pragma once
// Interface changes: what a document sees of a library (nodedefs, their inputs and outputs, versions,
// implementations per target, typedefs), compared nodedef by nodedef between two versions.

#include <map>
#include <string>
#include <vector>

#include "mxkit/diff/change.h"
#include "mxkit/diff/version.h"

namespace mxkit::diff {

struct InterfaceDiff {
    std::vector<Change> changes;
    // The nodedefs found in both versions, NEW's name -> OLD's (equal unless renamed): the pairs whose
    // looks can be compared (look.h).
    std::map<std::string, std::string> matched;
};

// Nodedefs are matched by name; a nodedef only OLD has and one only NEW has with the same node, output
// and input signature and the same implementations are one nodedef renamed. Inputs are matched by name
// (with inherited ones), likewise with renames. Order and formatting play no part.
InterfaceDiff compareInterfaces(const LibraryVersion& oldVersion, const LibraryVersion& newVersion);

}  // namespace mxkit::diff
