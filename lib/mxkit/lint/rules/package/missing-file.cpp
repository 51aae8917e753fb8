// package/missing-file: A file the package's document or manifest references is not in the package
#include <fmt/core.h>
#include <set>

#include "mxkit/lint/context.h"
#include "mxkit/lint/package.h"
#include "mxkit/resolve/filename.h"

namespace fs = std::filesystem;

namespace mxkit::lint {
namespace {

bool present(const PackageContext& package, const std::string& path) { return package.tree->isFile(path); }

// A value that names no local file the package could hold: a URI, or a name with a token that only the
// host or the geometry supplies (other than the tile tokens), or an unresolved [interfacetoken].
bool checkable(const std::string& value) {
    if (value.find("://") != std::string::npos) return false;
    if (hasHostToken(value) || hasInterfaceToken(value)) return false;
    std::string rest = value;
    for (const char* tile : {"<UDIM>", "<UVTILE>"})
        for (std::size_t at; (at = rest.find(tile)) != std::string::npos;) rest.erase(at, std::string(tile).size());
    return !hasGeometryToken(rest);
}

void check(const LintContext& context, Findings& findings) {
    if (!context.package || !context.package->tree) return;
    const PackageContext& package = *context.package;
    std::set<std::string> reported;  // each missing file once: where the document uses it, else in the manifest
    for (const PackageReference& r : package.references) {
        const std::string& base = r.base;
        if (escapesPackage(r.value, base) || !checkable(r.value)) continue;
        const Attribute* attribute = r.element->findAttribute(r.attribute);
        const SourceLocation* where = attribute ? &attribute->location : nullptr;
        std::string path = packagePath(r.value, base);
        if (!isTilePattern(path)) {
            if (!present(package, path) && reported.insert(path).second)
                findings.add(*r.element, fmt::format("'{}' is not in the package", r.value), where);
            continue;
        }
        // A tiled name: every tile the manifest lists must be there, and at least one tile must be.
        bool anyTile = false, anyListed = false;
        for (const PackageEntry& entry : package.entries) {
            std::string tile = packagePath(entry.path);
            if (!tileNamed(path, tile)) continue;
            anyListed = true;
            if (present(package, tile)) {
                anyTile = true;
            } else if (reported.insert(tile).second) {
                findings.add(*r.element, fmt::format("tile '{}' of '{}' is listed in the manifest but not in the package", tile, r.value),
                             where, {{"listed here", entry.location}});
            }
        }
        for (const std::string& file : package.tree->files())
            if (!anyTile && tileNamed(path, file)) anyTile = true;
        if (!anyTile && !anyListed && reported.insert(path).second)
            findings.add(*r.element, fmt::format("no tile of '{}' is in the package", r.value), where);
    }
    for (const PackageEntry& entry : package.entries) {
        if (escapesPackage(entry.path)) continue;
        std::string path = packagePath(entry.path);
        if (!present(package, path) && reported.insert(path).second)
            findings.addAt(entry.location, fmt::format("the manifest lists '{}', which is not in the package", entry.path));
    }
}

const RuleRegistration registration{{
    "package/missing-file", Severity::Error,
    "A file the package's document or manifest references is not in the package",
    "Resolves every filename value of a package's document (and implementation file=) relative to the document alone, with no search path, and reports one that names no file in the package; for a <UDIM> or <UVTILE> name, every tile the manifest lists must be there, and, when it lists none, at least one must be. A file the manifest lists that is not in the package is reported too. URIs and names with host tokens ({frame}) or unresolved [interfacetoken]s are not checked.",
    "A package is meant to be complete: a missing texture or tile renders as a fallback colour or fails the render on the machine the package was sent to.",
    R"xml(<image name="albedo" type="color3">
  <input name="file" type="filename" value="textures/wood.<UDIM>.png"/>
</image>
<!-- manifest.json lists textures/wood.1002.png, which was deleted -->)xml",
    "Re-create the package with mxflatten --package --force, or restore the file.",
    check}};

}  // namespace
}  // namespace mxkit::lint
