#include "mxkit/diff.h"

#include "mxkit/diff/diff.h"

namespace mxkit {

LibraryDiff diffLibraries(const std::filesystem::path& oldVersion, const std::filesystem::path& newVersion,
                          const DiffSettings& settings) {
    LibraryDiff result;
    diff::VersionOptions versionOptions;
    versionOptions.useDefaultLibraries = settings.useDefaultLibraries;
    std::optional<diff::LibraryVersion> before = diff::loadVersion(oldVersion, oldVersion.string(), versionOptions, result.diagnostics);
    std::optional<diff::LibraryVersion> after = diff::loadVersion(newVersion, newVersion.string(), versionOptions, result.diagnostics);
    if (!before || !after) return result;
    diff::DiffOptions options;
    options.looks = settings.looks;
    options.look.seed = settings.seed;
    diff::DiffResult compared = diff::compareLibraries(*before, *after, options);
    result.diagnostics.insert(result.diagnostics.end(), compared.notes.begin(), compared.notes.end());
    for (diff::Change& c : compared.changes) {
        const ChangeImpact impact = c.impact == diff::Impact::Breaking ? ChangeImpact::Breaking
                                    : c.impact == diff::Impact::Look   ? ChangeImpact::Look
                                                                       : ChangeImpact::Compatible;
        result.changes.push_back({std::move(c.kind), impact, std::move(c.nodedef), std::move(c.element), std::move(c.oldValue),
                                  std::move(c.newValue), std::move(c.location), std::move(c.message), c.lookDelta});
    }
    const diff::Summary summary = diff::summarize(compared.changes);
    result.breaking = summary.breaking;
    result.look = summary.look;
    result.compatible = summary.compatible;
    result.evaluated = compared.evaluated;
    result.ok = true;
    return result;
}

}  // namespace mxkit
