#include "mxkit/bake/report.h"

#include <nlohmann/json.hpp>

#include "mxkit/eval/texture.h"

namespace mxkit::bake {

std::string formatBakeReport(const BakeResult& result, const ReportContext& context) {
    nlohmann::ordered_json report;
    report["tool"] = context.tool;
    report["document"] = context.document;
    report["status"] = result.status == BakeResult::Status::Ok ? "ok"
                       : result.status == BakeResult::Status::Failed ? "failed" : "usage";
    report["seconds"] = context.seconds;
    report["threads"] = context.threads;
    report["udims"] = result.udimSource;
    report["baked_document"] = result.document ? nlohmann::ordered_json(result.document->string()) : nlohmann::ordered_json();
    nlohmann::ordered_json images = nlohmann::ordered_json::array();
    for (const BakedOutput& o : result.outputs) {
        nlohmann::ordered_json entry;
        entry["material"] = o.material;
        entry["input"] = o.input;
        entry["type"] = o.type;
        entry["folded"] = o.folded;
        if (o.folded) {
            entry["value"] = o.value;
        } else {
            entry["path"] = o.path.string();
            entry["width"] = o.width;
            entry["height"] = o.height;
            entry["udim"] = o.udim == 0 ? nlohmann::ordered_json() : nlohmann::ordered_json(o.udim);
            entry["colorspace"] = o.colorspace;
            entry["seconds"] = o.seconds;
        }
        images.push_back(std::move(entry));
    }
    report["images"] = std::move(images);
    nlohmann::ordered_json diagnostics = nlohmann::ordered_json::array();
    for (const Diagnostic& d : result.diagnostics) {
        nlohmann::ordered_json entry;
        entry["severity"] = severityName(d.severity);
        entry["code"] = d.code;
        entry["message"] = d.message;
        entry["location"] = d.location.str();
        diagnostics.push_back(std::move(entry));
    }
    report["diagnostics"] = std::move(diagnostics);
    nlohmann::ordered_json missing = nlohmann::ordered_json::array();
    for (const Diagnostic& d : result.missing)
        missing.push_back({{"message", eval::missingTextureProblem(d)}, {"location", d.location.str()}});
    report["missing"] = std::move(missing);
    return report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace mxkit::bake
