#pragma once
// Flattening through mxkit's public C++ API (docs/api.md), as mxflatten -o does it (docs/mxflatten.md):
// XIncludes inlined, filenames rebased, unused definitions dropped, custom nodegraph instances replaced by
// their graphs with `flattenGraphs`.

#include <cstddef>
#include <filesystem>
#include <vector>

#include "mxkit/libraries.h"

namespace mxkit {

struct FlattenSettings {
    bool keepUnused = false;
    bool flattenGraphs = false;
    bool absolutePaths = false;  // filenames absolute rather than relative to the output's folder
};
struct Flattening {
    bool ok = false;
    Diagnostics diagnostics;
    std::vector<std::filesystem::path> files;  // every file read
    std::size_t graphsFlattened = 0, definitionsDropped = 0;
};
// Nothing is written unless everything succeeds.
MXKIT_API Flattening flattenFile(const std::filesystem::path& input, const std::filesystem::path& output,
                                 const FlattenSettings& settings, const Libraries& libraries);

}  // namespace mxkit
