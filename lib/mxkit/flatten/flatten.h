#pragma once
// mxflatten's pipeline, as one call: inline non-core XIncludes, rebase filenames (fileprefix folded, known
// tokens substituted), optionally flatten custom nodegraphs, drop unused definitions. The document that
// comes out holds absolute filenames; writeFlattened or writePackage (package.h) give them their final form.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mxkit/flatten/filenames.h"
#include "mxkit/flatten/flatten_graphs.h"
#include "mxkit/flatten/inline_includes.h"
#include "mxkit/library/library.h"
#include "mxkit/model/document.h"

namespace mxkit {

struct FlattenOptions {
    bool keepUnused = false;     // keep definitions nothing uses
    bool flattenGraphs = false;  // replace instances of custom nodegraph nodes by their graphs
    InlineOptions inlining;
    GraphFlattenOptions graphs;
};

struct FlattenResult {
    std::optional<Document> document;  // absent when errors stopped flattening
    Diagnostics diagnostics;
    std::vector<std::filesystem::path> files;  // every file read, the input first
    std::size_t graphsFlattened = 0;
    std::size_t definitionsDropped = 0;
};

FlattenResult flattenDocument(const std::filesystem::path& input, const SearchPath& searchPath,
                              const LibrarySet& libraries, const FlattenOptions& options = {});

// Writes a flattened document to `output` atomically, its filenames relative to the output's folder or
// absolute. `output` may be the input itself.
std::optional<Diagnostic> writeFlattened(Document document, const std::filesystem::path& output, PathStyle paths);

// Nothing when the folder that `output` (a file, or a package folder) would be written into exists; else the
// message. mxflatten refuses its -o and --package with it, flattenFile its output, before reading anything.
std::optional<std::string> checkOutputFolder(const std::filesystem::path& output);

}  // namespace mxkit
