#include "mxkit/diff/report.h"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "mxkit/diff/kinds.h"
#include "mxkit/lint/report.h"
#include "mxkit/version.h"

namespace mxkit::diff {
namespace {

using ordered_json = nlohmann::ordered_json;

// Breaking changes are errors to a code-scanning view, look changes warnings, the rest notes.
Severity severityOf(Impact impact) {
    return impact == Impact::Breaking ? Severity::Error : impact == Impact::Look ? Severity::Warning : Severity::Note;
}

std::string messageOf(const Change& c) {
    if (!c.lookDelta) return c.message;
    return c.message + fmt::format(" (largest difference {:.6g})", *c.lookDelta);
}

std::string text(const DiffReport& report, bool color) {
    std::string out;
    for (const Change& c : report.changes) {
        const char* tint = c.impact == Impact::Breaking ? "\x1b[1;31m" : c.impact == Impact::Look ? "\x1b[1;35m" : "\x1b[1;36m";
        std::string where = c.location.str();
        if (color) {
            if (!where.empty()) out += fmt::format("\x1b[1m{}:\x1b[0m ", where);
            out += fmt::format("{}{}:\x1b[0m {} \x1b[2m[{}]\x1b[0m\n", tint, impactWord(c.impact), messageOf(c), c.kind);
        } else {
            if (!where.empty()) out += where + ": ";
            out += fmt::format("{}: {} [{}]\n", impactWord(c.impact), messageOf(c), c.kind);
        }
        for (const std::string& a : c.affected) out += fmt::format("  used by {}\n", a);
    }
    return out;
}

std::string json(const DiffReport& report) {
    ordered_json root;
    root["tool"] = "mxdiff";
    root["version"] = MXKIT_VERSION;
    root["old"] = report.oldLabel;
    root["new"] = report.newLabel;
    root["changes"] = ordered_json::array();
    for (const Change& c : report.changes) {
        ordered_json item{{"kind", c.kind}, {"severity", impactWord(c.impact)}, {"nodedef", c.nodedef}, {"element", c.element}};
        if (c.oldValue) item["old"] = *c.oldValue;
        if (c.newValue) item["new"] = *c.newValue;
        item["file"] = c.location.path();
        item["line"] = c.location.line;
        item["column"] = c.location.column;
        item["message"] = c.message;
        if (c.lookDelta) item["look_delta"] = *c.lookDelta;
        if (!c.affected.empty()) item["affected"] = c.affected;
        root["changes"].push_back(std::move(item));
    }
    Summary s = summarize(report.changes);
    root["summary"] = {{"breaking", s.breaking}, {"look", s.look}, {"compatible", s.compatible}};
    return root.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::vector<lint::Finding> findings(const DiffReport& report) {
    std::vector<lint::Finding> out;
    for (const Change& c : report.changes) {
        lint::Finding f;
        f.diagnostic.severity = severityOf(c.impact);
        f.diagnostic.code = c.kind;
        f.diagnostic.message = messageOf(c);
        f.diagnostic.location = c.location;
        for (const std::string& a : c.affected) f.diagnostic.message += "; used by " + a;
        f.element = c.element;
        out.push_back(std::move(f));
    }
    return out;
}

std::string sarif(const DiffReport& report) {
    std::vector<lint::RuleDescription> rules;
    for (const ChangeKind& k : allChangeKinds())
        rules.push_back({std::string(k.id), std::string(k.summary), fmt::format("{} {}", k.summary, k.impact),
                         std::string(k.impact), Severity::Warning, std::nullopt});
    return lint::formatSarif("mxdiff", rules, {report.oldLabel, report.newLabel}, findings(report));
}

}  // namespace

std::string formatReport(const DiffReport& report, ReportFormat format, bool color) {
    switch (format) {
        case ReportFormat::Text: return text(report, color);
        case ReportFormat::Json: return json(report);
        case ReportFormat::Sarif: return sarif(report);
        case ReportFormat::Github: return lint::formatGithub(findings(report));
    }
    return {};
}

}  // namespace mxkit::diff
