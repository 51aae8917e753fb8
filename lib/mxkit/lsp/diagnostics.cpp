#include "mxkit/lsp/diagnostics.h"

#include "mxkit/lint/report.h"
#include "mxkit/resolve/canonical_path.h"

namespace mxkit::lsp {
namespace {

// The protocol's DiagnosticSeverity: 1 error, 2 warning, 3 information.
int severityOf(Severity severity) { return severity == Severity::Error ? 1 : severity == Severity::Warning ? 2 : 3; }

}  // namespace

bool fixable(const lint::Finding& finding) {
    return !finding.renameTo.empty() || finding.diagnostic.code == "spec/legacy-version";
}

nlohmann::json diagnosticOf(const lint::Finding& finding, const std::string& path, const TextLines& lines,
                            const TextSource& texts) {
    const Diagnostic& d = finding.diagnostic;
    bool here = !d.location.file || canonicalPath(d.location.path()) == canonicalPath(path);
    nlohmann::json out{{"range", toJson(here ? rangeOf(lines, d.location) : Range{})},
                       {"severity", severityOf(d.severity)},
                       {"code", d.code},
                       {"source", "mxlint"},
                       {"message", here ? d.message : d.location.str() + ": " + d.message}};
    if (const lint::Rule* rule = lint::findRule(d.code))
        if (std::optional<std::string> help = lint::ruleHelpUri(*rule)) out["codeDescription"] = {{"href", *help}};
    nlohmann::json related = nlohmann::json::array();
    if (!here)
        if (std::optional<nlohmann::json> at = locationJson(d.location, texts)) related.push_back({{"location", *at}, {"message", d.message}});
    for (const Diagnostic::Related& r : d.related)
        if (std::optional<nlohmann::json> at = locationJson(r.location, texts)) related.push_back({{"location", *at}, {"message", r.message}});
    if (!related.empty()) out["relatedInformation"] = std::move(related);
    if (fixable(finding)) out["data"] = {{"fixable", true}};
    return out;
}

}  // namespace mxkit::lsp
