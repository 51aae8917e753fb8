#include "mxkit/lint/report.h"

#include <algorithm>
#include <map>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "mxkit/lint/linter.h"
#include "mxkit/version.h"

namespace mxkit::lint {
namespace {

using ordered_json = nlohmann::ordered_json;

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
        if (!d.related.empty()) {
            item["related"] = ordered_json::array();
            for (const Diagnostic::Related& r : d.related)
                item["related"].push_back({{"message", r.message}, {"file", displayPath(r.location.path())},
                                           {"line", r.location.line}, {"column", r.location.column}});
        }
        root["diagnostics"].push_back(std::move(item));
    }
    root["summary"] = summary(report);
    return root.dump(2) + "\n";
}

const char* sarifLevel(Severity s) {
    return s == Severity::Error ? "error" : s == Severity::Warning ? "warning" : "note";
}

ordered_json sarifLocation(const SourceLocation& where, DisplayPaths& displayPath, const std::string& message = {}) {
    ordered_json physical{{"artifactLocation", {{"uri", std::filesystem::path(displayPath(where.path())).generic_string()}}}};
    if (where.known()) {
        ordered_json region{{"startLine", where.line}};
        if (where.column) region["startColumn"] = where.column;
        physical["region"] = region;
    }
    ordered_json location{{"physicalLocation", physical}};
    if (!message.empty()) location["message"] = {{"text", message}};
    return location;
}

std::string sarif(const LintReport& report) {
    std::vector<RuleDescription> rules;
    for (const Rule* rule : allRules())
        rules.push_back({std::string(rule->id), std::string(rule->summary), fmt::format("{} {}", rule->what, rule->why),
                         explainRule(*rule), rule->severity});
    return formatSarif("mxlint", rules, report.files, report.findings);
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

std::string github(const LintReport& report) { return formatGithub(report.findings); }

}  // namespace

std::string formatSarif(std::string_view tool, const std::vector<RuleDescription>& rules,
                        const std::vector<std::string>& files, const std::vector<Finding>& findings) {
    DisplayPaths displayPath;
    ordered_json ruleList = ordered_json::array();
    std::map<std::string, std::size_t> ruleIndex;
    for (const RuleDescription& rule : rules) {
        ruleIndex[rule.id] = ruleList.size();
        ruleList.push_back({{"id", rule.id},
                            {"name", rule.id},
                            {"shortDescription", {{"text", rule.summary}}},
                            {"fullDescription", {{"text", rule.description}}},
                            {"help", {{"text", rule.help}}},
                            {"defaultConfiguration", {{"level", sarifLevel(rule.severity)}}}});
    }
    ordered_json results = ordered_json::array();
    for (const Finding& f : findings) {
        const Diagnostic& d = f.diagnostic;
        ordered_json result{{"ruleId", d.code}};
        if (auto it = ruleIndex.find(d.code); it != ruleIndex.end()) result["ruleIndex"] = it->second;
        result["level"] = sarifLevel(d.severity);
        result["message"] = {{"text", d.message}};
        result["locations"] = ordered_json::array({sarifLocation(d.location, displayPath)});
        if (!f.element.empty())
            result["locations"][0]["logicalLocations"] = ordered_json::array({{{"fullyQualifiedName", f.element}}});
        if (!d.related.empty()) {
            result["relatedLocations"] = ordered_json::array();
            for (const Diagnostic::Related& r : d.related) result["relatedLocations"].push_back(sarifLocation(r.location, displayPath, r.message));
        }
        results.push_back(std::move(result));
    }
    ordered_json artifacts = ordered_json::array();
    for (const std::string& file : files)
        artifacts.push_back({{"location", {{"uri", std::filesystem::path(file).generic_string()}}}});
    ordered_json root{
        {"$schema", "https://docs.oasis-open.org/sarif/sarif/v2.1.0/errata01/os/schemas/sarif-schema-2.1.0.json"},
        {"version", "2.1.0"},
        {"runs", ordered_json::array({{{"tool", {{"driver", {{"name", tool}, {"version", MXKIT_VERSION},
                                                            {"rules", ruleList}}}}},
                                       {"artifacts", artifacts},
                                       {"results", results}}})}};
    return root.dump(2) + "\n";
}

std::string formatGithub(const std::vector<Finding>& findings) {
    DisplayPaths displayPath;
    std::string out;
    for (const Finding& f : findings) {
        const Diagnostic& d = f.diagnostic;
        const char* command = d.severity == Severity::Error ? "error" : d.severity == Severity::Warning ? "warning" : "notice";
        std::string properties = "file=" + escapeData(std::filesystem::path(displayPath(d.location.path())).generic_string(), true);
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
