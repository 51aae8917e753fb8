#include "mxkit/bake/report.h"

#include <nlohmann/json.hpp>

#include <map>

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
            entry["coverage"] = o.coverage;
            entry["shared_by"] = o.sharedBy;
        }
        images.push_back(std::move(entry));
    }
    report["images"] = std::move(images);
    // The same images grouped by output: its tiles, each with its coverage, and the time of them all.
    nlohmann::ordered_json outputs = nlohmann::ordered_json::array();
    std::map<std::pair<std::string, std::string>, std::size_t> at;
    for (const BakedOutput& o : result.outputs) {
        auto [it, fresh] = at.try_emplace({o.material, o.input}, outputs.size());
        if (fresh) {
            nlohmann::ordered_json entry;
            entry["material"] = o.material;
            entry["input"] = o.input;
            entry["type"] = o.type;
            entry["folded"] = o.folded;
            if (o.folded) entry["value"] = o.value;
            else entry["shared_by"] = o.sharedBy;
            entry["tiles"] = nlohmann::ordered_json::array();
            entry["seconds"] = 0.0;
            outputs.push_back(std::move(entry));
        }
        if (o.folded) continue;
        nlohmann::ordered_json& entry = outputs[it->second];
        entry["tiles"].push_back({{"udim", o.udim == 0 ? nlohmann::ordered_json() : nlohmann::ordered_json(o.udim)},
                                  {"path", o.path.string()},
                                  {"coverage", o.coverage},
                                  {"seconds", o.seconds}});
        entry["seconds"] = entry["seconds"].get<double>() + o.seconds;
    }
    report["outputs"] = std::move(outputs);
    nlohmann::ordered_json masks = nlohmann::ordered_json::array();
    for (const BakedOutput& m : result.masks)
        masks.push_back({{"udim", m.udim == 0 ? nlohmann::ordered_json() : nlohmann::ordered_json(m.udim)},
                         {"path", m.path.string()},
                         {"coverage", m.coverage},
                         {"seconds", m.seconds}});
    report["coverage_masks"] = std::move(masks);
    report["preview"] = result.preview ? nlohmann::ordered_json(result.preview->string()) : nlohmann::ordered_json();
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
