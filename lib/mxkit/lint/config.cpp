#include "mxkit/lint/config.h"

#include <fstream>
#include <sstream>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "mxkit/io/reader.h"
#include "mxkit/lint/rule.h"

namespace fs = std::filesystem;

namespace mxkit::lint {
namespace {

using json = nlohmann::json;

// nlohmann::json keeps no positions; a key is found again in the text (its first occurrence as a key,
// after the previous key looked up), which is exact for the small, flat files this schema allows.
class Locator {
public:
    Locator(std::string_view text, const fs::path& file)
        : text_(text), table_(text), file_(std::make_shared<std::string>(file.string())) {}
    SourceLocation at(std::size_t offset) const {
        SourceLocation where;
        where.file = file_;
        LineTable::Position p = table_.locate(std::min(offset, text_.size()));
        where.line = p.line;
        where.column = p.column;
        return where;
    }
    SourceLocation key(std::string_view name, std::string_view within = {}) const {
        std::size_t from = 0;
        if (!within.empty()) {
            std::size_t w = findKey(within, 0);
            if (w != std::string_view::npos) from = w;
        }
        std::size_t k = findKey(name, from);
        return at(k == std::string_view::npos ? 0 : k);
    }
    const std::shared_ptr<const std::string>& file() const { return file_; }

private:
    std::size_t findKey(std::string_view name, std::size_t from) const {
        std::string quoted = "\"" + std::string(name) + "\"";
        for (std::size_t pos = text_.find(quoted, from); pos != std::string_view::npos; pos = text_.find(quoted, pos + 1)) {
            std::size_t after = pos + quoted.size();
            while (after < text_.size() && std::isspace(static_cast<unsigned char>(text_[after]))) ++after;
            if (after < text_.size() && text_[after] == ':') return pos;
        }
        return std::string_view::npos;
    }
    std::string_view text_;
    LineTable table_;
    std::shared_ptr<const std::string> file_;
};

struct ConfigError {
    Diagnostic diagnostic;
};

[[noreturn]] void fail(SourceLocation where, std::string message) {
    Diagnostic d;
    d.severity = Severity::Error;
    d.code = "config/invalid";
    d.message = std::move(message);
    d.location = std::move(where);
    throw ConfigError{std::move(d)};
}

std::vector<std::string> stringList(const json& value, std::string_view key, const Locator& locate,
                                    std::string_view within = {}) {
    if (!value.is_array()) fail(locate.key(key, within), fmt::format("'{}' must be a list of strings", key));
    std::vector<std::string> items;
    for (const json& item : value) {
        if (!item.is_string()) fail(locate.key(key, within), fmt::format("'{}' must be a list of strings", key));
        items.push_back(item.get<std::string>());
    }
    return items;
}

std::vector<std::string> ruleList(const json& value, std::string_view key, const Locator& locate,
                                  std::string_view within = {}) {
    std::vector<std::string> rules = stringList(value, key, locate, within);
    for (const std::string& rule : rules)
        if (!patternKnown(rule))
            fail(locate.key(key, within), fmt::format("'{}' names no rule or family: '{}'", key, rule));
    return rules;
}

}  // namespace

ConfigResult parseConfig(std::string_view text, const fs::path& file) {
    ConfigResult result;
    Locator locate(text, file);
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        Diagnostic d;
        d.code = "config/syntax";
        std::string what = e.what();
        if (auto colon = what.find("]: "); colon != std::string::npos) what = what.substr(colon + 3);
        d.message = "invalid JSON: " + what;
        d.location = locate.at(e.byte > 0 ? e.byte - 1 : 0);
        result.error = std::move(d);
        return result;
    }
    try {
        if (!root.is_object()) fail(locate.at(0), "the configuration must be a JSON object");
        LintConfig config;
        config.file = file;
        fs::path base = file.parent_path();
        for (const auto& [key, value] : root.items()) {
            if (key == "select") {
                config.select = ruleList(value, key, locate);
            } else if (key == "ignore") {
                config.ignore = ruleList(value, key, locate);
            } else if (key == "exclude") {
                config.exclude = stringList(value, key, locate);
                for (const std::string& glob : config.exclude)
                    if (glob.empty() || glob[0] == '/')
                        fail(locate.key(key), fmt::format("'exclude' globs are relative to the folder of {}: '{}'", kConfigFileName, glob));
            } else if (key == "targets") {
                config.targets = stringList(value, key, locate);
            } else if (key == "libraries" || key == "paths") {
                for (const std::string& p : stringList(value, key, locate))
                    (key == "libraries" ? config.libraries : config.paths).push_back(base / p);
            } else if (key == "severity") {
                if (!value.is_object()) fail(locate.key(key), "'severity' must be an object: {\"rule\": \"error|warning|info|off\"}");
                for (const auto& [rule, level] : value.items()) {
                    if (!patternKnown(rule)) fail(locate.key(rule, key), fmt::format("'severity' names no rule or family: '{}'", rule));
                    std::string word = level.is_string() ? level.get<std::string>() : std::string();
                    std::optional<Severity> severity;
                    if (word == "error") severity = Severity::Error;
                    else if (word == "warning") severity = Severity::Warning;
                    else if (word == "info") severity = Severity::Note;
                    else if (word != "off")
                        fail(locate.key(rule, key), fmt::format("the severity of '{}' must be \"error\", \"warning\", \"info\" or \"off\"", rule));
                    config.severity.emplace_back(rule, severity);
                }
            } else if (key == "per-file-ignores") {
                if (!value.is_object()) fail(locate.key(key), "'per-file-ignores' must be an object: {\"glob\": [\"rule\", ...]}");
                for (const auto& [glob, rules] : value.items())
                    config.perFileIgnores.emplace_back(glob, ruleList(rules, glob, locate, key));
            } else {
                fail(locate.key(key), fmt::format("unknown key '{}' (known: select, ignore, severity, per-file-ignores, "
                                                  "exclude, targets, libraries, paths)", key));
            }
        }
        result.config = std::move(config);
    } catch (const ConfigError& e) {
        result.error = e.diagnostic;
    }
    return result;
}

ConfigResult readConfig(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        ConfigResult result;
        Diagnostic d;
        d.code = "config/unreadable";
        d.message = fmt::format("cannot read configuration file '{}'", file.string());
        result.error = std::move(d);
        return result;
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    return parseConfig(buffer.str(), file);
}

std::optional<fs::path> findConfig(const fs::path& path) {
    std::error_code ec;
    fs::path dir = fs::absolute(path, ec);
    if (!fs::is_directory(dir, ec)) dir = dir.parent_path();
    for (; !dir.empty(); dir = dir.parent_path()) {
        fs::path candidate = dir / kConfigFileName;
        if (fs::is_regular_file(candidate, ec)) return candidate;
        if (dir == dir.parent_path()) break;
    }
    return std::nullopt;
}

bool globMatches(std::string_view pattern, std::string_view path) {
    if (pattern.empty()) return path.empty();
    if (pattern.substr(0, 2) == "**") {
        std::string_view rest = pattern.substr(2);
        if (!rest.empty() && rest[0] == '/') {
            // "**/x" also matches "x" at the top.
            if (globMatches(rest.substr(1), path)) return true;
        }
        for (std::size_t i = 0; i <= path.size(); ++i)
            if (globMatches(rest, path.substr(i))) return true;
        return false;
    }
    if (pattern[0] == '*') {
        for (std::size_t i = 0; i <= path.size(); ++i) {
            if (globMatches(pattern.substr(1), path.substr(i))) return true;
            if (i < path.size() && path[i] == '/') break;
        }
        return false;
    }
    if (path.empty()) return false;
    if (pattern[0] == '?') return path[0] != '/' && globMatches(pattern.substr(1), path.substr(1));
    return pattern[0] == path[0] && globMatches(pattern.substr(1), path.substr(1));
}

}  // namespace mxkit::lint
