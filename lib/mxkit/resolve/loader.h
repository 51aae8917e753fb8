#pragma once
// Loading a document with its XIncludes expanded.

#include <filesystem>
#include <optional>

#include "mxkit/io/reader.h"
#include "mxkit/model/document.h"
#include "mxkit/resolve/search_path.h"

namespace mxkit {

struct LoadOptions {
    ReadLimits limits;
    std::size_t maxIncludeDepth = 64;
};

// A document after XInclude expansion. Each <xi:include> is replaced by the children of the included
// document's root, recursively; every element keeps the location (and so the file) it was read from, and
// the included root's hierarchical attributes (colorspace, namespace) are given to its children that lack
// them, as the specification asks. A file included a second time is skipped with a note.
struct LoadResult {
    std::optional<Document> document;      // absent only when the top file itself could not be read
    Diagnostics diagnostics;               // every problem, including those in included files
    std::vector<std::filesystem::path> files;  // every file read, the top one first
};

LoadResult loadDocument(const std::filesystem::path& path, const SearchPath& searchPath,
                        const LoadOptions& options = {});

// Expands the XIncludes of a document already read (its path gives the directory relative references use).
LoadResult expandIncludes(Document document, const SearchPath& searchPath, const LoadOptions& options = {});

// True for an include element: <xi:include>, or <P:include> where the document binds prefix P to the
// XInclude namespace (Document::xincludePrefix).
bool isIncludeElement(const Element& element, std::string_view xincludePrefix = "xi");

}  // namespace mxkit
