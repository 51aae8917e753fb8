#include "mxkit/diff/diff.h"

namespace mxkit::diff {

DiffResult compareLibraries(const LibraryVersion& oldVersion, const LibraryVersion& newVersion, const DiffOptions& options) {
    DiffResult result;
    result.interface = compareInterfaces(oldVersion, newVersion);
    result.changes = std::move(result.interface.changes);
    result.interface.changes.clear();
    if (options.looks) {
        LookDiff looks = compareLooks(oldVersion, newVersion, result.interface, options.look);
        result.changes.insert(result.changes.end(), looks.changes.begin(), looks.changes.end());
        result.notes = std::move(looks.notes);
        result.evaluated = looks.evaluated;
        result.largestAt = std::move(looks.largestAt);
    }
    sortChanges(result.changes);
    return result;
}

}  // namespace mxkit::diff
