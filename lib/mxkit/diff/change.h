#pragma once
// What mxdiff reports: one Change per difference between two versions of a node library, each with a
// severity that says what it does to the documents using the library (docs/mxdiff.md lists every kind).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/model/source_location.h"

namespace mxkit::diff {

enum class Impact {
    Compatible,  // every document resolves and renders as before
    Look,        // documents still resolve, but may render differently
    Breaking,    // a document that worked stops resolving, or a node changes type
};
// "compatible", "look", "breaking".
const char* impactWord(Impact impact);

struct Change {
    std::string kind;      // "input-removed", "look-changed", ... (docs/mxdiff.md)
    Impact impact = Impact::Compatible;
    std::string nodedef;   // the nodedef it is about (NEW's name, OLD's for a removal); empty for a typedef
    std::string element;   // the name path: "ND_foo_color3/scale"
    std::optional<std::string> oldValue, newValue;  // as strings, where the kind has them
    SourceLocation location;  // in NEW, or in OLD for a removal
    std::string message;
    std::optional<double> lookDelta;  // the largest difference found, on look-changed only
    // The nodes of --documents that use what changed: "file:line:col: path", in document order.
    std::vector<std::string> affected;
};

struct Summary {
    std::size_t breaking = 0, look = 0, compatible = 0;
};
Summary summarize(const std::vector<Change>& changes);

// Sorts changes by nodedef, then element, then kind: the report reads the same however the files were
// ordered, so reordering a library is no change to the report either.
void sortChanges(std::vector<Change>& changes);

}  // namespace mxkit::diff
