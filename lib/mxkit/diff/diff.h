#pragma once
// mxdiff's comparison as one call: interface changes, then look changes (docs/mxdiff.md).

#include <vector>

#include "mxkit/diff/change.h"
#include "mxkit/diff/interface.h"
#include "mxkit/diff/look.h"
#include "mxkit/diff/version.h"

namespace mxkit::diff {

struct DiffOptions {
    bool looks = true;  // evaluate the nodedefs whose implementation or defaults changed
    LookOptions look;
};

struct DiffResult {
    InterfaceDiff interface;  // its changes are moved into `changes`; `matched` stays
    std::vector<Change> changes;  // interface and look changes, sorted (sortChanges)
    Diagnostics notes;            // what could not be compared, and why
    std::map<std::string, InputValues> largestAt;  // LookDiff::largestAt
    std::size_t evaluated = 0;    // nodedefs compared by evaluation
};

DiffResult compareLibraries(const LibraryVersion& oldVersion, const LibraryVersion& newVersion, const DiffOptions& options = {});

}  // namespace mxkit::diff
