// Linter::lintPackage: the package pass, run once per package folder (docs/lint.md, "Packages").
#include <algorithm>

#include "mxkit/lint/linter.h"
#include "mxkit/lint/package.h"

namespace fs = std::filesystem;

namespace mxkit::lint {

FileLint Linter::lintPackage(const fs::path& folder) {
    FileLint result;
    PackageContext package = readPackage(folder);
    // A refused archive is not looked into at all (archive.h says why one is refused).
    if (!package.tree) {
        Diagnostic why = package.refused.empty() ? Diagnostic{Severity::Error, "package/unreadable",
                                                              "'" + folder.string() + "' is neither a package folder nor an archive", {}, {}}
                                                 : package.refused.front();
        why.message = "cannot check package '" + folder.string() + "': " + why.message;
        result.fatal = why;
        return result;
    }
    // The configuration, select/ignore, per-file ignores and severities apply as for a file: the manifest.
    ConfigResult configResult = configFor(package.manifestFile);
    if (configResult.error) {
        result.fatal = configResult.error;
        return result;
    }
    const LintConfig* config = configResult.config ? &*configResult.config : nullptr;

    LintContext context;
    context.file = package.manifestFile;
    context.document = package.raw ? &*package.raw : nullptr;
    context.raw = context.document;
    context.config = config;
    context.package = &package;
    ElementPaths paths;
    if (package.raw) paths.addRoot(package.raw->root);
    context.paths = &paths;

    for (const Rule* rule : allRules()) {
        if (!rule->check || rule->family() != "package") continue;
        std::optional<Severity> severity = effectiveSeverity(*rule, options_, config, package.manifestFile);
        if (!severity) continue;
        Findings found(*rule);
        found.setPaths(&paths);
        rule->check(context, found);
        for (Finding& f : found.items()) {
            f.diagnostic.severity = *severity;
            f.diagnostic.code = std::string(rule->id);
            result.findings.push_back(std::move(f));
        }
    }
    std::stable_sort(result.findings.begin(), result.findings.end(), [](const Finding& a, const Finding& b) {
        const SourceLocation &x = a.diagnostic.location, &y = b.diagnostic.location;
        return std::make_tuple(x.path(), x.line, x.column, a.diagnostic.code) <
               std::make_tuple(y.path(), y.line, y.column, b.diagnostic.code);
    });
    return result;
}

}  // namespace mxkit::lint
