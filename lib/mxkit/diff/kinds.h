#pragma once
// Every kind of change mxdiff reports, with what it means: the SARIF rules of a report and the table of
// docs/mxdiff.md.

#include <string_view>
#include <vector>

namespace mxkit::diff {

struct ChangeKind {
    std::string_view id;       // "input-removed"
    std::string_view summary;  // one line: what changed
    std::string_view impact;   // when it is breaking, look or compatible
};
const std::vector<ChangeKind>& allChangeKinds();

}  // namespace mxkit::diff
