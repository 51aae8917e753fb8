#pragma once
// Linting through mxkit's public C++ API (docs/api.md), as mxlint lints (docs/lint.md).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/libraries.h"

namespace mxkit {

// With the configuration found beside each file, unless `useConfig` is false or `configFile` names one.
struct LintSettings {
    LibrarySettings libraries;
    std::optional<std::vector<std::string>> select;  // rule ids or families; none: the configuration's
    std::vector<std::string> ignore;
    std::vector<std::string> targets;
    bool useConfig = true;
    std::optional<std::filesystem::path> configFile;
    bool warningsAsErrors = false;
    unsigned threads = 0;  // 0: one per core
};
struct LintFinding {
    Diagnostic diagnostic;  // code is the rule id ("naming/nodedef")
    std::string element;    // "ND_foo", "NG_bar/node1"; empty when about the file as a whole
};
struct LintReport {
    std::vector<LintFinding> findings;  // sorted by file, line, column, rule
    // Linting could not run (a bad configuration, the libraries missing): the reason; findings are empty.
    std::optional<Diagnostic> fatal;
    MXKIT_API std::size_t errors() const;
    MXKIT_API std::size_t warnings() const;
};
// `paths` are files and folders, collected as mxlint collects them (docs/lint.md, "Paths, the project root and
// what is linted": hidden, git-ignored and excluded entries skipped); package folders get their package check.
MXKIT_API LintReport lintFiles(const std::vector<std::filesystem::path>& paths, const LintSettings& settings = {});
// Lints `text` as if it were the contents of `file` (which need not exist): relative references and the
// configuration are looked up from the file's folder.
MXKIT_API LintReport lintString(std::string_view text, const std::filesystem::path& file,
                               const LintSettings& settings = {});

}  // namespace mxkit
