#include "mxkit/diff/change.h"

#include <algorithm>
#include <tuple>

namespace mxkit::diff {

const char* impactWord(Impact impact) {
    switch (impact) {
        case Impact::Compatible: return "compatible";
        case Impact::Look: return "look";
        case Impact::Breaking: return "breaking";
    }
    return "compatible";
}

Summary summarize(const std::vector<Change>& changes) {
    Summary s;
    for (const Change& c : changes) {
        if (c.impact == Impact::Breaking) ++s.breaking;
        else if (c.impact == Impact::Look) ++s.look;
        else ++s.compatible;
    }
    return s;
}

void sortChanges(std::vector<Change>& changes) {
    std::stable_sort(changes.begin(), changes.end(), [](const Change& a, const Change& b) {
        return std::tie(a.nodedef, a.element, a.kind) < std::tie(b.nodedef, b.element, b.kind);
    });
}

}  // namespace mxkit::diff
