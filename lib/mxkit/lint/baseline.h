#pragma once
// Baselines: a record of accepted findings, so that CI fails only on new ones. A finding is keyed on its
// file, rule, element path and message (not its line), so that edits elsewhere in a file keep it matched.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mxkit/lint/context.h"

namespace mxkit::lint {

struct BaselineEntry {
    std::string file, rule, element, message;
    bool operator<(const BaselineEntry& other) const;
};

struct Baseline {
    std::vector<BaselineEntry> entries;  // a multiset: one entry per recorded finding
};

struct BaselineResult {
    std::optional<Baseline> baseline;
    std::optional<Diagnostic> error;
};

BaselineEntry baselineKey(const Finding& finding);
std::string formatBaseline(const std::vector<Finding>& findings);
BaselineResult parseBaseline(std::string_view text, const std::filesystem::path& file);
BaselineResult readBaseline(const std::filesystem::path& file);
// Removes the findings the baseline records (each entry hides one finding), keeping every other.
std::vector<Finding> applyBaseline(const Baseline& baseline, std::vector<Finding> findings);

}  // namespace mxkit::lint
