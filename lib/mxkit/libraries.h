#pragma once
// mxkit's public C++ API, the part every capability shares (docs/api.md): versions, the node libraries a
// call reads documents against, the nodedefs they define, and reading a document. The capabilities are
// one header each, mxkit/lint.h, eval.h, flatten.h, bake.h and diff.h; mxkit/mxkit.h includes them all.
//
// Everything here is a value: results carry their diagnostics (file:line:col, severity, message, code)
// instead of throwing, as the rest of mxkit does. Besides these headers a consumer needs only
// mxkit/model/diagnostic.h and mxkit/model/source_location.h (included here) and mxkit/version.h.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/export.h"
#include "mxkit/model/diagnostic.h"

namespace mxkit {

class LibrarySet;
class SearchPath;

// "0.1.0": the version of libmxkit the program runs with (not the one it was compiled against).
MXKIT_API std::string version();
// "1.39": the MaterialX version mxkit reads and writes.
MXKIT_API std::string materialxVersion();

// The folder of the embedded standard libraries (stdlib, pbrlib, bxdf, ...) this process uses: an override
// (setLibrariesFolder, else MXKIT_LIBRARIES), else share/mxkit/libraries beside libmxkit, else the source
// tree's libraries/ for a libmxkit in a build tree. Nothing when none is there.
MXKIT_API std::optional<std::filesystem::path> librariesFolder();
// Uses `folder` as the embedded libraries' folder from now on (nothing: back to the search). Call it before
// loading Libraries.
MXKIT_API void setLibrariesFolder(std::optional<std::filesystem::path> folder);

// What to load: the embedded libraries unless `useDefaultLibraries` is false, then each of `folders` (a
// studio's library roots, mxlint's --library), with `searchPaths` (--path) and MATERIALX_SEARCH_PATH for
// the files documents refer to.
struct LibrarySettings {
    bool useDefaultLibraries = true;
    std::vector<std::filesystem::path> folders;
    std::vector<std::filesystem::path> searchPaths;
    bool environmentSearchPath = true;
};

// Loaded node libraries and the search path that goes with them; what every call below reads documents
// against. Loading never throws: problems (the embedded libraries missing, a folder that is not one, a bad
// library file) are in diagnostics().
class Libraries {
public:
    MXKIT_API explicit Libraries(const LibrarySettings& settings = {});
    // Only the library folder `folder`, without the embedded ones.
    MXKIT_API static Libraries fromFolder(const std::filesystem::path& folder);
    MXKIT_API ~Libraries();
    MXKIT_API Libraries(Libraries&&) noexcept;
    MXKIT_API Libraries& operator=(Libraries&&) noexcept;

    MXKIT_API const Diagnostics& diagnostics() const;
    // True when nothing at error level happened while loading.
    MXKIT_API bool ok() const;
    // The library roots loaded, in order.
    MXKIT_API std::vector<std::filesystem::path> roots() const;
    MXKIT_API const LibrarySettings& settings() const;

    // The internal objects, for code built with mxkit's own headers (the tools, which have the internals
    // compiled in); not exported by libmxkit, whose installed headers do not declare their types.
    const LibrarySet& set() const;
    const SearchPath& searchPath() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// A nodedef as the libraries define it: its own ports and those it inherits.
struct Port {
    std::string name;
    std::string type;
    std::string value;  // the default, as written; empty when none
};
struct NodeDefInfo {
    std::string name;      // "ND_image_color3"
    std::string node;      // the category it defines, "image"
    std::string type;      // the output type, or "multioutput"
    std::string version;   // empty when unversioned
    std::vector<Port> inputs;
    std::vector<Port> outputs;
    SourceLocation location;
};
// The nodedef named `name`, or nothing.
MXKIT_API std::optional<NodeDefInfo> findNodeDef(const Libraries& libraries, std::string_view name);
// The nodedef the node at `elementPath` ("n1", "graph1/n1") of `file` resolves to, as every mxkit tool
// resolves it; nothing with the reason in `diagnostics` when it resolves to none.
MXKIT_API std::optional<NodeDefInfo> resolveNodeDef(const std::filesystem::path& file, std::string_view elementPath,
                                          const Libraries& libraries, Diagnostics& diagnostics);

// A document read with its XIncludes expanded: what is in it at the top level, and every problem reading
// it (XML syntax, includes, version upgrade notes).
struct TopLevelElement {
    std::string category;  // "nodedef", "nodegraph", "surfacematerial", ...
    std::string name;
    std::string type;      // empty when it has none
    SourceLocation location;
};
struct DocumentInfo {
    bool ok = false;  // read, with no error
    Diagnostics diagnostics;
    std::string version;                        // the MaterialX version the file declares
    std::vector<TopLevelElement> elements;
    std::vector<std::filesystem::path> files;  // every file read, the top one first
};
MXKIT_API DocumentInfo readDocument(const std::filesystem::path& file, const Libraries& libraries);

// Where the point a call evaluates or bakes lies: the plane (u, v, 0), or MaterialX's bake quad
// (2u - 1, 2v - 1, 0), whose position also moves twice as far per texel for derivative nodes (docs/mxbake.md,
// "Sampling"). mxeval's and mxbake's --geometry uv and quad.
enum class Geometry { Plane, BakeQuad };

}  // namespace mxkit
