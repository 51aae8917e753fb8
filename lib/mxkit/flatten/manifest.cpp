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
    return root.dump(2) + "\n";
}

}  // namespace mxkit
