#pragma once
// Comparing two versions of a node library through mxkit's public C++ API (docs/api.md), as mxdiff OLD NEW
// compares them (docs/mxdiff.md): interface changes, then look changes found by evaluation.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mxkit/libraries.h"

namespace mxkit {

struct DiffSettings {
    bool looks = true;               // evaluate what changed its implementation or defaults (--no-look clears it)
    std::uint32_t seed = 1;          // --seed: the random sample points and input values
    bool useDefaultLibraries = true; // --no-default-libraries clears it: nodes needing them are not evaluated
};
// What a change does to documents using the library.
enum class ChangeImpact {
    Compatible,  // every document resolves and renders as before
    Look,        // documents still resolve, but may render differently
    Breaking,    // a document that worked stops resolving, or a node changes type
};
struct LibraryChange {
    std::string kind;  // "input-removed", "look-changed", ... (docs/mxdiff.md lists every kind)
    ChangeImpact impact = ChangeImpact::Compatible;
    std::string nodedef;  // NEW's name, OLD's for a removal; empty for a typedef
    std::string element;  // the name path: "ND_foo_color3/scale"
    std::optional<std::string> oldValue, newValue;
    SourceLocation location;  // in NEW, or in OLD for a removal
    std::string message;
    std::optional<double> lookDelta;  // the largest difference found, on look-changed only
};
struct LibraryDiff {
    bool ok = false;  // both versions read
    Diagnostics diagnostics;            // problems reading them, and what could not be compared
    std::vector<LibraryChange> changes; // sorted by nodedef, element, kind
    std::size_t breaking = 0, look = 0, compatible = 0;
    std::size_t evaluated = 0;          // nodedefs compared by evaluation
};
// `oldVersion` and `newVersion` are two .mtlx files, two library folders or two library packages.
MXKIT_API LibraryDiff diffLibraries(const std::filesystem::path& oldVersion, const std::filesystem::path& newVersion,
                                    const DiffSettings& settings = {});

}  // namespace mxkit
