#pragma once
// Inlining XIncludes: each <xi:include> of a non-core file is replaced by the elements of that file (its
// own includes treated the same way, recursively); an include of a core library file (library/core_libraries.h) is
// dropped, since every MaterialX application loads those libraries anyway.

#include <filesystem>
#include <optional>
#include <vector>

#include "mxkit/io/reader.h"
#include "mxkit/model/document.h"
#include "mxkit/resolve/search_path.h"

namespace mxkit {

struct InlineOptions {
    ReadLimits limits;
    std::size_t maxIncludeDepth = 64;
};

struct InlineResult {
    std::optional<Document> document;          // absent when the top file could not be read
    Diagnostics diagnostics;                   // errors (missing, cyclic includes) and notes (dropped ones)
    std::vector<std::filesystem::path> files;  // every file read, the top one first
};

// Inlined elements keep their SourceLocation, and so the file they came from: filename values in them stay
// relative to that file until filenames are rebased (filenames.h). The included root's hierarchical
// attributes (colorspace, namespace, fileprefix, geomprefix) pass to its children that lack them.
InlineResult inlineIncludes(const std::filesystem::path& file, const SearchPath& searchPath,
                            const InlineOptions& options = {});

// Whether an include is of a core library: by its href as written, or by where it resolved below a
// library root of the search path.
bool isCoreInclude(std::string_view href, const std::optional<std::filesystem::path>& resolved,
                   const SearchPath& searchPath);

}  // namespace mxkit
