#pragma once
// Loading a document with its XIncludes expanded.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "mxkit/io/reader.h"
#include "mxkit/model/document.h"
#include "mxkit/resolve/search_path.h"

namespace mxkit {

// An include that LoadOptions::dropInclude drops: the note that says so.
struct DroppedInclude {
    std::string code;
    std::string message;
};

struct LoadOptions {
    ReadLimits limits;
    std::size_t maxIncludeDepth = 64;
    // Asked for every include before it is read (`resolved` is where the search path found it, if it did):
    // an answer drops the include with that note instead of expanding it. mxflatten drops the includes of
    // core library files this way, since every MaterialX application loads those itself.
    std::function<std::optional<DroppedInclude>(std::string_view href,
                                                const std::optional<std::filesystem::path>& resolved)>
        dropInclude;
};

// The attributes an included document's root hands to the top-level elements it brings in, unless an
// element has its own: MaterialX's Document::importLibrary does the same, and so an included root's
// colorspace, namespace, fileprefix and geomprefix mean for its elements what they meant in their own file.
// (What an element then inherits from its ancestors is semantics/inheritance.h's to answer.)
inline constexpr const char* kIncludedRootAttributes[] = {"colorspace", "namespace", "fileprefix", "geomprefix"};

// A document after XInclude expansion. Each <xi:include> is replaced by the children of the included
// document's root, recursively; every element keeps the location (and so the file) it was read from, and
// gets the included root's kIncludedRootAttributes it lacks. A file included a second time is skipped with
// a note.
struct LoadResult {
    std::optional<Document> document;      // absent only when the top file itself could not be read
    Diagnostics diagnostics;               // every problem, including those in included files
    std::vector<std::filesystem::path> files;  // every file read, the top one first
};

LoadResult loadDocument(const std::filesystem::path& path, const SearchPath& searchPath,
                        const LoadOptions& options = {});

// Expands the XIncludes of a document already read (its path gives the directory relative references use),
// then upgrades it (io/upgrade.h) from its version: included files are upgraded from their own versions
// first, and a legacy document's steps reach what it includes, as in MaterialX. Give it the document as
// read, not upgraded.
LoadResult expandIncludes(Document document, const SearchPath& searchPath, const LoadOptions& options = {});

// The file an include's href names, as expandIncludes looks for it: beside the including document
// (`documentPath`), then along the search path; nothing when it is not found.
std::optional<std::filesystem::path> findIncludedFile(std::string_view href, const std::string& documentPath,
                                                      const SearchPath& searchPath);

// True for an include element: <xi:include>, or <P:include> where the document binds prefix P to the
// XInclude namespace (Document::xincludePrefix).
bool isIncludeElement(const Element& element, std::string_view xincludePrefix = "xi");

}  // namespace mxkit
