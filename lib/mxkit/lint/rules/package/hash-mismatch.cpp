// package/hash-mismatch: A file of a package differs from its manifest entry (size or SHA-256)
#include <fmt/core.h>

#include "mxkit/lint/context.h"
#include "mxkit/lint/package.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    if (!context.package || !context.package->tree) return;
    const PackageContext& package = *context.package;
    const FileTree& tree = *package.tree;
    for (const PackageEntry& entry : package.entries) {
        if (escapesPackage(entry.path)) continue;  // never read outside the package
        std::string file = packagePath(entry.path);
        if (!tree.isFile(file)) continue;  // package/missing-file
        std::optional<std::uint64_t> size = tree.size(file);
        if (size && entry.size && *size != *entry.size) {
            findings.addAt(entry.location, fmt::format("'{}' has {} bytes; the manifest says {}", entry.path, *size, *entry.size));
            continue;
        }
        if (!entry.sha256) continue;  // package/manifest
        std::optional<std::string> digest = tree.sha256(file);
        if (!digest)
            findings.addAt(entry.location, fmt::format("'{}' cannot be read to check its SHA-256", entry.path));
        else if (*digest != *entry.sha256)
            findings.addAt(entry.location, fmt::format("'{}' has SHA-256 {}; the manifest says {}", entry.path, *digest, *entry.sha256));
    }
}

const RuleRegistration registration{{
    "package/hash-mismatch", Severity::Error,
    "A file of a package differs from its manifest entry (size or SHA-256)",
    "Compares every file the manifest of a package lists with its entry: first the size, then the SHA-256 of its contents.",
    "The checksums are how a receiver knows the package arrived whole and unchanged; a mismatch means a truncated copy, a file edited after packaging, or a different file under the same name.",
    R"json({"path": "textures/wood.png", "size": 5120, "sha256": "9f86d0…", "source": "/show/tex/wood.png"}
(textures/wood.png was re-saved after packaging))json",
    "Re-create the package with mxflatten --package --force from the current sources, or restore the file.",
    check}};

}  // namespace
}  // namespace mxkit::lint
