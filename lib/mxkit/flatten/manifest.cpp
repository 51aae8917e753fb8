#include "mxkit/flatten/manifest.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace mxkit {

std::string manifestToJson(const Manifest& manifest) {
    std::vector<ManifestEntry> files = manifest.files;
    std::sort(files.begin(), files.end(), [](const ManifestEntry& a, const ManifestEntry& b) { return a.path < b.path; });
    nlohmann::json list = nlohmann::json::array();
    for (const ManifestEntry& f : files)
        list.push_back({{"path", f.path}, {"size", f.size}, {"sha256", f.sha256}, {"source", f.source}});
    nlohmann::json root = {{"document", manifest.document}, {"files", std::move(list)}};
    if (manifest.library) {
        std::vector<ManifestNodeDef> nodedefs = manifest.library->nodedefs;
        std::sort(nodedefs.begin(), nodedefs.end(), [](const ManifestNodeDef& a, const ManifestNodeDef& b) { return a.name < b.name; });
        nlohmann::json defs = nlohmann::json::array();
        for (const ManifestNodeDef& d : nodedefs) defs.push_back({{"name", d.name}, {"node", d.node}, {"version", d.version}});
        std::vector<std::string> targets = manifest.library->targets;
        std::sort(targets.begin(), targets.end());
        root["library"] = {{"name", manifest.library->name}, {"nodedefs", std::move(defs)}, {"targets", targets}};
    }
    if (!manifest.tool.empty()) root["tool"] = manifest.tool;
    return root.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace mxkit
