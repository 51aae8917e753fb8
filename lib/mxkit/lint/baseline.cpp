#include "mxkit/lint/baseline.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

namespace mxkit::lint {

namespace {

// The line of each object in the baseline's findings array, in order: nlohmann::json keeps no positions,
// so the objects opened two levels deep (root object, findings array) are counted in the text.
std::vector<std::uint32_t> entryLines(std::string_view text) {
    std::vector<std::uint32_t> lines;
    std::uint32_t line = 1;
    int depth = 0;
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (c == '\n') ++line;
        if (inString) {
            if (c == '\\') ++i;
            else if (c == '"') inString = false;
            continue;
        }
        if (c == '"') inString = true;
        else if (c == '{' || c == '[') {
            if (c == '{' && depth == 2) lines.push_back(line);
            ++depth;
        } else if (c == '}' || c == ']') {
            --depth;
        }
    }
    return lines;
}

}  // namespace

bool BaselineEntry::operator<(const BaselineEntry& other) const {
    return std::tie(file, rule, element, message) < std::tie(other.file, other.rule, other.element, other.message);
}

BaselineEntry baselineKey(const Finding& finding, ProjectPaths& paths) {
    return {paths(finding.diagnostic.location.path()), finding.diagnostic.code, finding.element, finding.diagnostic.message};
}

std::string formatBaseline(const std::vector<Finding>& findings, ProjectPaths& paths, const Baseline* previous,
                           const std::set<std::string>& linted) {
    std::vector<BaselineEntry> entries;
    for (const Finding& f : findings) entries.push_back(baselineKey(f, paths));
    if (previous)
        for (const BaselineEntry& e : previous->entries)
            if (!linted.count(e.file)) entries.push_back(e);
    std::sort(entries.begin(), entries.end());
    nlohmann::ordered_json root;
    root["mxlint-baseline"] = 1;
    root["findings"] = nlohmann::ordered_json::array();
    for (const BaselineEntry& e : entries)
        root["findings"].push_back({{"file", e.file}, {"rule", e.rule}, {"element", e.element}, {"message", e.message}});
    return root.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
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
    baseline.file = file;
    std::vector<std::uint32_t> lines = entryLines(text);
    for (const nlohmann::json& item : root["findings"]) {
        if (!item.is_object()) return fail("every baseline finding must be an object");
        BaselineEntry e;
        for (auto [key, field] : {std::pair{"file", &e.file}, {"rule", &e.rule}, {"element", &e.element}, {"message", &e.message}}) {
            if (!item.contains(key) || !item[key].is_string())
                return fail(fmt::format("a baseline finding lacks the string '{}'", key));
            *field = item[key].get<std::string>();
        }
        std::size_t index = baseline.entries.size();
        e.line = index < lines.size() ? lines[index] : 1;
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

BaselineMatch applyBaseline(const Baseline& baseline, std::vector<Finding> findings, ProjectPaths& paths,
                            const std::set<std::string>& linted) {
    std::map<BaselineEntry, std::size_t> remaining;
    for (const BaselineEntry& e : baseline.entries) ++remaining[e];
    BaselineMatch match;
    for (Finding& f : findings) {
        auto it = remaining.find(baselineKey(f, paths));
        if (it != remaining.end() && it->second > 0) {
            --it->second;
            ++match.hidden;
            continue;
        }
        match.kept.push_back(std::move(f));
    }
    // What is left over for a file linted now was fixed (or its element renamed): stale. In the order of
    // the baseline file, one per left-over entry.
    for (const BaselineEntry& e : baseline.entries) {
        if (!linted.count(e.file)) continue;
        auto it = remaining.find(e);
        if (it != remaining.end() && it->second > 0) {
            --it->second;
            match.stale.push_back(e);
        }
    }
    return match;
}

std::vector<Finding> staleBaselineFindings(const Baseline& baseline, const std::vector<BaselineEntry>& stale, Severity severity) {
    std::vector<Finding> out;
    auto file = std::make_shared<std::string>(baseline.file.string());
    for (const BaselineEntry& e : stale) {
        Finding f;
        f.diagnostic.severity = severity;
        f.diagnostic.code = "lint/stale-baseline";
        f.diagnostic.location.file = file;
        f.diagnostic.location.line = e.line;
        f.diagnostic.location.column = 1;
        f.diagnostic.message = fmt::format("the baseline entry for {} [{}] at '{}' matches no finding any more: run "
                                           "--write-baseline to drop it", e.file, e.rule, e.element);
        out.push_back(std::move(f));
    }
    return out;
}

}  // namespace mxkit::lint
