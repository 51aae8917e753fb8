#pragma once
// The lint report and its formats: text, JSON (schemas/lint-report.schema.json), SARIF 2.1.0, GitHub
// workflow commands, GitLab Code Quality and JUnit XML (report_junit.h). docs/lint.md, "Report formats".

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/lint/context.h"

namespace mxkit::lint {

enum class ReportFormat { Text, Json, Sarif, Github, Gitlab, Junit };

struct LintReport {
    std::vector<std::string> files;  // every file linted, as shown
    std::vector<Finding> findings;   // in file order, each file's sorted
    // The project root (project.h): SARIF's URIs, and the paths of the GitHub, GitLab and JUnit formats,
    // are relative to it. Empty: the working folder.
    std::filesystem::path root;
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
