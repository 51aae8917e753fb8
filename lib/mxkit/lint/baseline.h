#pragma once
// Baselines: a record of accepted findings, so that CI fails only on new ones. A finding is keyed on its
// file (its path relative to the project root, project.h, however it was spelled on the command line),
// rule, element path and message (not its line), so that edits elsewhere in a file keep it matched.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mxkit/lint/context.h"
#include "mxkit/lint/project.h"

namespace mxkit::lint {

struct BaselineEntry {
    std::string file, rule, element, message;
    std::uint32_t line = 0;  // where the entry is in the baseline file (not part of the key)
    bool operator<(const BaselineEntry& other) const;
};

struct Baseline {
    std::filesystem::path file;
    std::vector<BaselineEntry> entries;  // a multiset: one entry per recorded finding
};

struct BaselineResult {
    std::optional<Baseline> baseline;
    std::optional<Diagnostic> error;
};

BaselineEntry baselineKey(const Finding& finding, ProjectPaths& paths);
// The baseline recording `findings`; with `previous`, also its entries for files not in `linted` (project
// paths), so that a run on a few files (pre-commit's) keeps the record of the others. Entries for linted
// files that match nothing now are dropped: --write-baseline prunes stale entries.
std::string formatBaseline(const std::vector<Finding>& findings, ProjectPaths& paths, const Baseline* previous = nullptr,
                           const std::set<std::string>& linted = {});
BaselineResult parseBaseline(std::string_view text, const std::filesystem::path& file);
BaselineResult readBaseline(const std::filesystem::path& file);

struct BaselineMatch {
    std::vector<Finding> kept;          // the findings the baseline does not record
    std::size_t hidden = 0;
    std::vector<BaselineEntry> stale;   // entries for a linted file (in `linted`) that matched no finding
};
// Removes the findings the baseline records (each entry hides one finding), keeping every other.
BaselineMatch applyBaseline(const Baseline& baseline, std::vector<Finding> findings, ProjectPaths& paths,
                            const std::set<std::string>& linted);
// A lint/stale-baseline finding, at the entry in the baseline file, for each stale entry.
std::vector<Finding> staleBaselineFindings(const Baseline& baseline, const std::vector<BaselineEntry>& stale, Severity severity);

}  // namespace mxkit::lint
