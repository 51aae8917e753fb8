#include "mxkit/lint/baseline.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "mxkit/lint/linter.h"

namespace mxkit::lint {

bool BaselineEntry::operator<(const BaselineEntry& other) const {
    return std::tie(file, rule, element, message) < std::tie(other.file, other.rule, other.element, other.message);
}

BaselineEntry baselineKey(const Finding& finding) {
    std::string file = finding.diagnostic.location.path();
    return {std::filesystem::path(displayPath(file)).generic_string(), finding.diagnostic.code, finding.element,
            finding.diagnostic.message};
}

std::string formatBaseline(const std::vector<Finding>& findings) {
    std::vector<BaselineEntry> entries;
    for (const Finding& f : findings) entries.push_back(baselineKey(f));
    std::sort(entries.begin(), entries.end());
    nlohmann::ordered_json root;
    root["mxlint-baseline"] = 1;
    root["findings"] = nlohmann::ordered_json::array();
    for (const BaselineEntry& e : entries)
        root["findings"].push_back({{"file", e.file}, {"rule", e.rule}, {"element", e.element}, {"message", e.message}});
    return root.dump(2) + "\n";
}

BaselineResult parseBaseline(std::string_view text, const std::filesystem::path& file) {
    BaselineResult result;
    auto fail = [&](std::string message) {
        Diagnostic d;
        d.code = "baseline/invalid";
        d.message = std::move(message);
        d.location.file = std::make_shared<std::string>(file.string());
        result.error = std::move(d);
        return result;
    };
    nlohmann::json root;
    try {
        root = nlohmann::json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::parse_error& e) {
        return fail(fmt::format("the baseline is not valid JSON: {}", e.what()));
    }
    if (!root.is_object() || !root.contains("findings") || !root["findings"].is_array() ||
        root.value("mxlint-baseline", 0) != 1)
        return fail("not an mxlint baseline (expected {\"mxlint-baseline\": 1, \"findings\": [...]}, as --write-baseline writes)");
    Baseline baseline;
    for (const nlohmann::json& item : root["findings"]) {
        if (!item.is_object()) return fail("every baseline finding must be an object");
        BaselineEntry e;
        for (auto [key, field] : {std::pair{"file", &e.file}, {"rule", &e.rule}, {"element", &e.element}, {"message", &e.message}}) {
            if (!item.contains(key) || !item[key].is_string())
                return fail(fmt::format("a baseline finding lacks the string '{}'", key));
            *field = item[key].get<std::string>();
        }
        baseline.entries.push_back(std::move(e));
    }
    result.baseline = std::move(baseline);
    return result;
}

BaselineResult readBaseline(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        BaselineResult result;
        Diagnostic d;
        d.code = "baseline/unreadable";
        d.message = fmt::format("cannot read baseline file '{}'", file.string());
        result.error = std::move(d);
        return result;
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    return parseBaseline(buffer.str(), file);
}

std::vector<Finding> applyBaseline(const Baseline& baseline, std::vector<Finding> findings) {
    std::map<BaselineEntry, std::size_t> remaining;
    for (const BaselineEntry& e : baseline.entries) ++remaining[e];
    std::vector<Finding> kept;
    for (Finding& f : findings) {
        auto it = remaining.find(baselineKey(f));
        if (it != remaining.end() && it->second > 0) {
            --it->second;
            continue;
        }
        kept.push_back(std::move(f));
    }
    return kept;
}

}  // namespace mxkit::lint
