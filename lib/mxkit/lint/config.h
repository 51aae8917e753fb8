#pragma once
// .mxlint.json: per-project lint configuration, found by walking up from each linted path (nearest wins).
// Schema: schemas/mxlint-config.schema.json; docs/lint.md describes every key.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mxkit/model/diagnostic.h"

namespace mxkit::lint {

inline constexpr const char* kConfigFileName = ".mxlint.json";

struct LintConfig {
    std::filesystem::path file;  // the file read; empty for the built-in defaults
    std::optional<std::vector<std::string>> select;  // rule ids or families; absent: every rule
    std::vector<std::string> ignore;
    // Severity overrides by rule id or family; an absent value means "off".
    std::vector<std::pair<std::string, std::optional<Severity>>> severity;
    // Glob (relative to the config file's folder; without '/' it matches the file name) -> rules.
    std::vector<std::pair<std::string, std::vector<std::string>>> perFileIgnores;
    // Globs of paths (relative to the config file's folder) not linted at all; project.h's collectFiles.
    std::vector<std::string> exclude;
    std::vector<std::string> targets;
    std::vector<std::filesystem::path> libraries;  // resolved against the config file's folder
    std::vector<std::filesystem::path> paths;      // likewise
};

struct ConfigResult {
    std::optional<LintConfig> config;
    std::optional<Diagnostic> error;  // with file:line:col of the offending key or value
};

ConfigResult parseConfig(std::string_view text, const std::filesystem::path& file);
ConfigResult readConfig(const std::filesystem::path& file);
// The nearest .mxlint.json in the folder of `path` (or `path` itself when a folder) or above it.
std::optional<std::filesystem::path> findConfig(const std::filesystem::path& path);

// Glob matching for per-file-ignores: '*' and '?' stay within a path component, '**' crosses them.
bool globMatches(std::string_view pattern, std::string_view path);

}  // namespace mxkit::lint
