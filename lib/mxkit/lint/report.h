#pragma once
// The lint report and its formats: text, JSON (schemas/lint-report.schema.json), SARIF 2.1.0, GitHub
// workflow commands, GitLab Code Quality and JUnit XML (report_junit.h). docs/lint.md, "Report formats".

#include <filesystem>
#include <optional>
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
// The SARIF 2.1.0 and GitHub writers for any tool's findings (mxdiff's as well as mxlint's): the tool's name
// and the rules (or kinds) its findings name, each described once in the SARIF run.
struct RuleDescription {
    std::string id, summary, description, help;
    Severity severity = Severity::Warning;
    std::optional<std::string> helpUri;
};
// Paths are shown relative to `root` (SARIF: under the PROJECTROOT base id), as mxlint's reports show them;
// empty: the working folder.
std::string formatSarif(std::string_view tool, const std::vector<RuleDescription>& rules, const std::vector<std::string>& files,
                        const std::vector<Finding>& findings, const std::filesystem::path& root = {});
std::string formatGithub(const std::vector<Finding>& findings, const std::filesystem::path& root = {});

// The file:// URI of an absolute path, percent-encoded as RFC 3986 asks (SARIF's URIs, the language server's).
std::string fileUri(const std::filesystem::path& absolute);
// The page documenting a rule (docs/rules/<family>.md#<name>) as a file:// URI; none when the docs are not found.
std::optional<std::string> ruleHelpUri(const Rule& rule);

// "  12  spec/duplicate-name" lines, most frequent first, for --statistics.
std::string formatStatistics(const std::vector<Finding>& findings);

}  // namespace mxkit::lint
