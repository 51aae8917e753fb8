// package/hash-mismatch: A file of a package differs from its manifest entry (size or SHA-256)
#include <fmt/core.h>

#include "mxkit/flatten/sha256.h"
#include "mxkit/lint/context.h"
#include "mxkit/lint/package.h"

namespace fs = std::filesystem;

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    if (!context.package) return;
    const PackageContext& package = *context.package;
    for (const PackageEntry& entry : package.entries) {
        if (escapesPackage(entry.path)) continue;  // never read outside the package
        fs::path file = package.folder / packagePath(entry.path);
        std::error_code ec;
        if (!fs::is_regular_file(file, ec)) continue;  // package/missing-file
        std::uintmax_t size = fs::file_size(file, ec);
        if (!ec && entry.size && size != *entry.size) {
            findings.addAt(entry.location, fmt::format("'{}' has {} bytes; the manifest says {}", entry.path, size, *entry.size));
            continue;
        }
        if (!entry.sha256) continue;  // package/manifest
        std::optional<std::string> digest = sha256HexOfFile(file);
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
