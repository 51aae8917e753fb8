#pragma once
// The mxdiff report and its formats: text, JSON (schemas/mxdiff-report.schema.json), SARIF 2.1.0 and GitHub
// workflow commands (the last two through mxlint's writers, lint/report.h).

#include <string>
#include <vector>

#include "mxkit/diff/change.h"

namespace mxkit::diff {

enum class ReportFormat { Text, Json, Sarif, Github };

struct DiffReport {
    std::string oldLabel, newLabel;  // how the two versions were named
    std::vector<Change> changes;
};

// `color` only affects Text.
std::string formatReport(const DiffReport& report, ReportFormat format, bool color = false);

}  // namespace mxkit::diff
