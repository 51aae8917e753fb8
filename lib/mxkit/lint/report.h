#pragma once
// The lint report and its formats: text, JSON (schemas/lint-report.schema.json), SARIF 2.1.0 and GitHub
// workflow commands.

#include <string>
#include <string_view>
#include <vector>

#include "mxkit/lint/context.h"

namespace mxkit::lint {

enum class ReportFormat { Text, Json, Sarif, Github };

struct LintReport {
    std::vector<std::string> files;  // every file linted, as shown
    std::vector<Finding> findings;   // in file order, each file's sorted
};

struct Counts {
    std::size_t errors = 0, warnings = 0, infos = 0;
};
Counts countFindings(const std::vector<Finding>& findings);

// `color` only affects Text.
std::string formatReport(const LintReport& report, ReportFormat format, bool color = false);
// "  12  spec/duplicate-name" lines, most frequent first, for --statistics.
std::string formatStatistics(const std::vector<Finding>& findings);

}  // namespace mxkit::lint
