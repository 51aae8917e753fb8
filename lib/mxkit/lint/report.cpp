#include "mxkit/lint/report.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "mxkit/archive/file_tree.h"
#include "mxkit/library/default_libraries.h"
#include "mxkit/lint/baseline.h"
#include "mxkit/lint/linter.h"
#include "mxkit/lint/project.h"
#include "mxkit/lint/report_junit.h"
#include "mxkit/version.h"

namespace mxkit::lint {
namespace {

using ordered_json = nlohmann::ordered_json;

std::filesystem::path rootOr(const std::filesystem::path& root) {
    if (!root.empty()) return root;
    std::error_code ec;
    std::filesystem::path cwd = std::filesystem::current_path(ec);
    return ec ? std::filesystem::path("/") : cwd.lexically_normal();
}

std::filesystem::path rootOf(const LintReport& report) { return rootOr(report.root); }

std::string locationText(const SourceLocation& where, DisplayPaths& displayPath) {
    SourceLocation shown = where;
    if (where.file) shown.file = std::make_shared<std::string>(displayPath(where.path()));
    return shown.str();
}

std::string text(const LintReport& report, bool color) {
    DisplayPaths displayPath;
    std::string out;
    for (const Finding& f : report.findings) {
        const Diagnostic& d = f.diagnostic;
        std::string where = locationText(d.location, displayPath);
        const char* tint = d.severity == Severity::Error ? "\x1b[1;31m" : d.severity == Severity::Warning ? "\x1b[1;35m" : "\x1b[1;36m";
        if (color) {
            if (!where.empty()) out += fmt::format("\x1b[1m{}:\x1b[0m ", where);
            out += fmt::format("{}{}:\x1b[0m {} \x1b[2m[{}]\x1b[0m\n", tint, severityName(d.severity), d.message, d.code);
        } else {
            if (!where.empty()) out += where + ": ";
            out += fmt::format("{}: {} [{}]\n", severityName(d.severity), d.message, d.code);
        }
        for (const Diagnostic::Related& r : d.related) {
            std::string at = locationText(r.location, displayPath);
            out += fmt::format("  {}{}{}note:{} {}\n", at, at.empty() ? "" : ": ", color ? "\x1b[1;36m" : "",
                               color ? "\x1b[0m" : "", r.message);
        }
    }
    return out;
}

ordered_json summary(const LintReport& report) {
    Counts c = countFindings(report.findings);
    return {{"files", report.files.size()}, {"errors", c.errors}, {"warnings", c.warnings}, {"infos", c.infos}};
}

std::string json(const LintReport& report) {
    DisplayPaths displayPath;
    ordered_json root;
    root["tool"] = "mxlint";
    root["version"] = MXKIT_VERSION;
    root["files"] = report.files;
    root["diagnostics"] = ordered_json::array();
    for (const Finding& f : report.findings) {
        const Diagnostic& d = f.diagnostic;
        ordered_json item{{"rule", d.code}, {"severity", severityWord(d.severity)}, {"file", displayPath(d.location.path())},
                          {"line", d.location.line}, {"column", d.location.column}, {"message", d.message},
                          {"element", f.element}};
        // An archive's entry ("pkg.zip!/mylib/x.mtlx"): the archive and the entry apart too, so that a reader
        // need not split the spelling.
        if (std::optional<ArchiveMemberPath> member = splitArchiveMemberPath(d.location.path())) {
            item["archive"] = displayPath(member->archive.string());
            item["entry"] = member->entry;
        }
        if (!d.related.empty()) {
            item["related"] = ordered_json::array();
            for (const Diagnostic::Related& r : d.related)
                item["related"].push_back({{"message", r.message}, {"file", displayPath(r.location.path())},
                                           {"line", r.location.line}, {"column", r.location.column}});
        }
        root["diagnostics"].push_back(std::move(item));
    }
    root["summary"] = summary(report);
    return root.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

const char* sarifLevel(Severity s) {
    return s == Severity::Error ? "error" : s == Severity::Warning ? "warning" : "note";
}

// RFC 3986: every byte but the unreserved characters and '/' percent-encoded (UTF-8 bytes one by one).
std::string percentEncoded(std::string_view path) {
    std::string out;
    for (char c : path) {
        unsigned char b = static_cast<unsigned char>(c);
        if (std::isalnum(b) && b < 0x80) out += c;
        else if (c == '-' || c == '.' || c == '_' || c == '~' || c == '/') out += c;
        else out += fmt::format("%{:02X}", b);
    }
    return out;
}

}  // namespace

std::string fileUri(const std::filesystem::path& absolute) { return "file://" + percentEncoded(absolute.generic_string()); }

namespace {

constexpr const char* kRootBase = "PROJECTROOT";

// A file below the project root is named relative to it (uriBaseId PROJECTROOT, which the run maps to the
// root's file:// URI), as GitHub code scanning and other SARIF viewers expect; any other by its file:// URI.
ordered_json artifactLocation(const std::string& file, ProjectPaths& paths) {
    const std::string& key = paths(file);
    if (!key.empty() && key[0] == '/') return {{"uri", fileUri(key)}};
    return {{"uri", percentEncoded(key)}, {"uriBaseId", kRootBase}};
}

// The run's artifacts: the files linted, in order, and the archives their entries are in. An archive's
// entry ("pkg.zip!/mylib/x.mtlx", archive/file_tree.h) is a nested artifact, as SARIF has them: its uri is
// the entry's name inside the archive, its parentIndex the archive's artifact, and a location in it names it
// by that uri and its artifact's index.
class SarifArtifacts {
public:
    explicit SarifArtifacts(ProjectPaths& paths) : paths_(paths) {}
    void add(const std::string& file) { indexOf(file); }
    ordered_json location(const std::string& file) {
        std::optional<ArchiveMemberPath> member = splitArchiveMemberPath(file);
        if (!member) return artifactLocation(file, paths_);
        return {{"uri", percentEncoded(member->entry)}, {"index", indexOf(file)}};
    }
    const ordered_json& list() const { return list_; }

private:
    std::size_t indexOf(const std::string& file) {
        if (auto known = index_.find(file); known != index_.end()) return known->second;
        ordered_json artifact;
        if (std::optional<ArchiveMemberPath> member = splitArchiveMemberPath(file)) {
            std::size_t parent = indexOf(member->archive.string());
            artifact = {{"location", {{"uri", percentEncoded(member->entry)}}}, {"parentIndex", parent}};
        } else {
            artifact = {{"location", artifactLocation(file, paths_)}};
        }
        list_.push_back(std::move(artifact));
        return index_[file] = list_.size() - 1;
    }
    ProjectPaths& paths_;
    ordered_json list_ = ordered_json::array();
    std::map<std::string, std::size_t> index_;
};

std::optional<ordered_json> sarifLocation(const SourceLocation& where, SarifArtifacts& artifacts, const std::string& message = {}) {
    if (!where.file) return std::nullopt;
    // A finding about a file as a whole is shown at its first line: viewers need a region to show it at all.
    ordered_json region{{"startLine", where.known() ? where.line : 1}};
    if (where.known() && where.column) region["startColumn"] = where.column;
    ordered_json location{{"physicalLocation", {{"artifactLocation", artifacts.location(where.path())}, {"region", region}}}};
    if (!message.empty()) location["message"] = {{"text", message}};
    return location;
}

}  // namespace

// The page documenting a rule: docs/rules/<family>.md#<name>, in the docs/ folder beside the embedded
// libraries (the source tree's, or share/mxkit/docs when installed).
std::optional<std::string> ruleHelpUri(const Rule& rule) {
    static const std::optional<std::filesystem::path> docs = []() -> std::optional<std::filesystem::path> {
        std::optional<std::filesystem::path> libraries = embeddedLibraryRoot();
        if (!libraries) return std::nullopt;
        std::error_code ec;
        return std::filesystem::absolute(*libraries, ec).lexically_normal().parent_path() / "docs";
    }();
    if (!docs) return std::nullopt;
    std::string family(rule.family());
    return fileUri(*docs / "rules" / (family + ".md")) + "#" + std::string(rule.id.substr(family.size() + 1));
}

namespace {

std::string sarif(const LintReport& report) {
    std::vector<RuleDescription> rules;
    for (const Rule* rule : allRules())
        rules.push_back({std::string(rule->id), std::string(rule->summary), fmt::format("{} {}", rule->what, rule->why),
                         explainRule(*rule), rule->severity, ruleHelpUri(*rule)});
    return formatSarif("mxlint", rules, report.files, report.findings, rootOf(report));
}

// A finding's identity for the formats that track findings across runs (GitLab's fingerprint): its file,
// rule, element and message as the baseline keys it, and its rank among findings with the same key; not
// its line, so that an edit above it keeps it the same finding. FNV-1a, 64 bits, as hex.
class Fingerprints {
public:
    std::string operator()(const Finding& f, ProjectPaths& paths) {
        BaselineEntry key = baselineKey(f, paths);
        std::size_t rank = seen_[key]++;
        std::uint64_t hash = 14695981039346656037ull;
        for (const std::string* part : {&key.file, &key.rule, &key.element, &key.message}) {
            for (char c : *part) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
            hash = (hash ^ 0xffu) * 1099511628211ull;  // a separator no UTF-8 text holds
        }
        return fmt::format("{:016x}{:04x}", hash, rank & 0xffff);
    }

private:
    std::map<BaselineEntry, std::size_t> seen_;
};

// GitLab's Code Quality report (artifacts:reports:codequality): a JSON array of issues, each with a
// description, check_name, fingerprint, severity and location {path relative to the repository, lines}.
std::string gitlab(const LintReport& report) {
    ProjectPaths paths(rootOf(report));
    Fingerprints fingerprint;
    ordered_json issues = ordered_json::array();
    for (const Finding& f : report.findings) {
        const Diagnostic& d = f.diagnostic;
        const char* severity = d.severity == Severity::Error ? "major" : d.severity == Severity::Warning ? "minor" : "info";
        issues.push_back({{"type", "issue"},
                          {"description", d.message},
                          {"check_name", d.code},
                          {"fingerprint", fingerprint(f, paths)},
                          {"severity", severity},
                          {"location", {{"path", d.location.file ? paths(d.location.path()) : std::string()},
                                        {"lines", {{"begin", d.location.known() ? d.location.line : 1}}}}}});
    }
    return issues.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

// JUnit: one test case per file linted, failed when it has error-level findings (the findings in the
// failure's text); a file with only warnings or infos passes, with them in <system-out>.
std::string junit(const LintReport& report) {
    ProjectPaths paths(rootOf(report));
    DisplayPaths displayPath;
    std::map<std::string, std::vector<const Finding*>> byFile;
    for (const Finding& f : report.findings) byFile[f.diagnostic.location.file ? paths(f.diagnostic.location.path()) : std::string()].push_back(&f);
    JUnitSuite suite;
    suite.name = "mxlint";
    auto addCase = [&](const std::string& file, const std::vector<const Finding*>& findings) {
        JUnitCase c;
        c.name = file.empty() ? "(no file)" : file;
        c.classname = "mxlint";
        c.file = file;
        std::string errors, others;
        std::size_t errorCount = 0;
        const Finding* first = nullptr;
        for (const Finding* f : findings) {
            const Diagnostic& d = f->diagnostic;
            std::string where = locationText(d.location, displayPath);
            std::string line = fmt::format("{}{}{}: {} [{}]\n", where, where.empty() ? "" : ": ", severityName(d.severity), d.message, d.code);
            if (d.severity == Severity::Error) {
                if (!first) first = f;
                ++errorCount;
                errors += line;
            } else {
                others += line;
            }
        }
        if (first) {
            c.line = first->diagnostic.location.line;
            c.failure = JUnitCase::Failure{fmt::format("{} error(s); the first: {} [{}]", errorCount, first->diagnostic.message,
                                                       first->diagnostic.code),
                                           first->diagnostic.code, errors + others};
        } else {
            c.systemOut = others;
        }
        suite.cases.push_back(std::move(c));
    };
    std::set<std::string> named;
    for (const std::string& shown : report.files) {
        const std::string& file = paths(shown);
        if (!named.insert(file).second) continue;
        auto it = byFile.find(file);
        addCase(file, it == byFile.end() ? std::vector<const Finding*>{} : it->second);
    }
    // Findings in files not linted themselves (a baseline's stale entries, a package's manifest).
    for (const auto& [file, findings] : byFile)
        if (!named.count(file)) addCase(file, findings);
    return formatJUnit("mxlint", {suite});
}

// Workflow-command escaping: data escapes %, CR and LF; property values also ':' and ','.
std::string escapeData(std::string_view s, bool property) {
    std::string out;
    for (char c : s) {
        if (c == '%') out += "%25";
        else if (c == '\r') out += "%0D";
        else if (c == '\n') out += "%0A";
        else if (property && c == ':') out += "%3A";
        else if (property && c == ',') out += "%2C";
        else out += c;
    }
    return out;
}

std::string github(const LintReport& report) { return formatGithub(report.findings, rootOf(report)); }

}  // namespace

std::string formatSarif(std::string_view tool, const std::vector<RuleDescription>& rules, const std::vector<std::string>& files,
                        const std::vector<Finding>& findings, const std::filesystem::path& root) {
    ProjectPaths paths(rootOr(root));
    ordered_json ruleList = ordered_json::array();
    std::map<std::string, std::size_t> ruleIndex;
    for (const RuleDescription& rule : rules) {
        ruleIndex[rule.id] = ruleList.size();
        ordered_json item{{"id", rule.id},
                          {"name", rule.id},
                          {"shortDescription", {{"text", rule.summary}}},
                          {"fullDescription", {{"text", rule.description}}},
                          {"help", {{"text", rule.help}}}};
        if (rule.helpUri) item["helpUri"] = *rule.helpUri;
        item["defaultConfiguration"] = {{"level", sarifLevel(rule.severity)}};
        ruleList.push_back(std::move(item));
    }
    SarifArtifacts artifacts(paths);
    for (const std::string& file : files) artifacts.add(file);
    ordered_json results = ordered_json::array();
    for (const Finding& f : findings) {
        const Diagnostic& d = f.diagnostic;
        ordered_json result{{"ruleId", d.code}};
        if (auto it = ruleIndex.find(d.code); it != ruleIndex.end()) result["ruleIndex"] = it->second;
        result["level"] = sarifLevel(d.severity);
        result["message"] = {{"text", d.message}};
        ordered_json location = sarifLocation(d.location, artifacts).value_or(ordered_json::object());
        if (!f.element.empty()) location["logicalLocations"] = ordered_json::array({{{"fullyQualifiedName", f.element}}});
        result["locations"] = location.empty() ? ordered_json::array() : ordered_json::array({location});
        if (!d.related.empty()) {
            result["relatedLocations"] = ordered_json::array();
            for (const Diagnostic::Related& r : d.related)
                if (auto related = sarifLocation(r.location, artifacts, r.message)) result["relatedLocations"].push_back(*related);
        }
        results.push_back(std::move(result));
    }
    ordered_json run{{"tool", {{"driver", {{"name", tool}, {"version", MXKIT_VERSION}, {"rules", ruleList}}}}},
                     {"originalUriBaseIds", {{kRootBase, {{"uri", fileUri(paths.root()) + (paths.root() == "/" ? "" : "/")}}}}},
                     {"artifacts", artifacts.list()},
                     {"results", results}};
    ordered_json document{
        {"$schema", "https://docs.oasis-open.org/sarif/sarif/v2.1.0/errata01/os/schemas/sarif-schema-2.1.0.json"},
        {"version", "2.1.0"},
        {"runs", ordered_json::array({run})}};
    return document.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string formatGithub(const std::vector<Finding>& findings, const std::filesystem::path& root) {
    ProjectPaths paths(rootOr(root));
    std::string out;
    for (const Finding& f : findings) {
        const Diagnostic& d = f.diagnostic;
        const char* command = d.severity == Severity::Error ? "error" : d.severity == Severity::Warning ? "warning" : "notice";
        std::string properties = "file=" + escapeData(paths(d.location.path()), true);
        if (d.location.line) properties += fmt::format(",line={}", d.location.line);
        if (d.location.column) properties += fmt::format(",col={}", d.location.column);
        properties += ",title=" + escapeData(d.code, true);
        out += fmt::format("::{} {}::{}\n", command, properties, escapeData(d.message, false));
    }
    return out;
}

Counts countFindings(const std::vector<Finding>& findings) {
    Counts c;
    for (const Finding& f : findings) {
        if (f.diagnostic.severity == Severity::Error) ++c.errors;
        else if (f.diagnostic.severity == Severity::Warning) ++c.warnings;
        else ++c.infos;
    }
    return c;
}

std::string formatReport(const LintReport& report, ReportFormat format, bool color) {
    switch (format) {
        case ReportFormat::Text: return text(report, color);
        case ReportFormat::Json: return json(report);
        case ReportFormat::Sarif: return sarif(report);
        case ReportFormat::Github: return github(report);
        case ReportFormat::Gitlab: return gitlab(report);
        case ReportFormat::Junit: return junit(report);
    }
    return {};
}

std::string formatStatistics(const std::vector<Finding>& findings) {
    std::map<std::string, std::size_t> counts;
    for (const Finding& f : findings) ++counts[f.diagnostic.code];
    std::vector<std::pair<std::string, std::size_t>> sorted(counts.begin(), counts.end());
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    std::string out;
    for (const auto& [rule, count] : sorted) {
        const Rule* r = findRule(rule);
        out += fmt::format("{:>6}  {:<36} {}\n", count, rule, r ? r->summary : std::string_view());
    }
    return out;
}

}  // namespace mxkit::lint
