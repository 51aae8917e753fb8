#pragma once
// Inlining XIncludes for mxflatten: the loader's expansion (resolve/loader.h: the same search, the same
// checks, the same attributes handed down from an included root), except that an include of a core
// library file (library/core_libraries.h) is dropped, since every MaterialX application loads those
// libraries anyway.

#include <filesystem>
#include <optional>
#include <vector>

#include "mxkit/resolve/loader.h"

namespace mxkit {

using InlineOptions = LoadOptions;  // dropInclude is set by inlineIncludes
using InlineResult = LoadResult;

// Inlined elements keep their SourceLocation, and so the file they came from: filename values in them stay
// relative to that file until filenames are rebased (filenames.h).
InlineResult inlineIncludes(const std::filesystem::path& file, const SearchPath& searchPath,
                            const InlineOptions& options = {});

// Whether an include is of a core library: by its href as written, or by where it resolved below a
// library root of the search path.
bool isCoreInclude(std::string_view href, const std::optional<std::filesystem::path>& resolved,
                   const SearchPath& searchPath);

}  // namespace mxkit
