// package/unlisted-file: A file in a package folder is not listed in its manifest
#include <algorithm>
#include <fmt/core.h>
#include <memory>
#include <set>

#include "mxkit/lint/context.h"
#include "mxkit/lint/package.h"

namespace fs = std::filesystem;

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    if (!context.package || !context.package->tree || !context.package->filesRead) return;
    const PackageContext& package = *context.package;
    std::set<std::string> listed;
    for (const PackageEntry& entry : package.entries) listed.insert(packagePath(entry.path));
    std::vector<std::string> stray;
    for (const std::string& relative : package.tree->files())
        if (relative != kManifestName && !listed.count(relative)) stray.push_back(relative);
    for (const std::string& relative : stray) {
        SourceLocation where;
        where.file = std::make_shared<const std::string>(package.tree->displayPath(relative).string());
        findings.addAt(where, fmt::format("'{}' is in the package but not in its manifest", relative), {},
                       {{"the manifest", package.manifestLocation}});
    }
}

const RuleRegistration registration{{
    "package/unlisted-file", Severity::Warning,
    "A file in a package folder is not listed in its manifest",
    "Lists every file below a package folder or in a package archive (manifest.json itself excepted) that the manifest does not list. Nothing is reported while the manifest cannot be read or has no \"files\" array (package/manifest reports that).",
    "A receiver cannot tell an unlisted file from one slipped in after packaging, and nothing checks its contents; it is usually a leftover (an editor's backup, a file copied in by hand) that makes the package bigger than it should be.",
    R"text(wood_pkg/manifest.json
wood_pkg/wood.mtlx
wood_pkg/textures/wood.png
wood_pkg/textures/wood_old.png   <- not in manifest.json)text",
    "Remove the file, or re-create the package with mxflatten --package --force if the document should use it.",
    check}};

}  // namespace
}  // namespace mxkit::lint
