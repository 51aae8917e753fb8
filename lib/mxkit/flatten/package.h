#pragma once
// Packages: a folder holding a flattened document, a copy of every file it references and a manifest.
//
//   DIR/<name>.mtlx        the document, its filename values relative to it ("textures/grid.<UDIM>.png")
//   DIR/textures/...       every referenced file: images with all their <UDIM>/<UVTILE> tiles, and the
//                          source files of the native implementations the document keeps
//   DIR/manifest.json      {"document", "files": [{"path", "size", "sha256", "source"}]}, the document included
//
// Safety: files are copied under names made from their base name alone (characters outside
// [A-Za-z0-9._-] replaced, a leading '.' replaced), so no reference — "../../etc/passwd", an absolute path
// — can make the package write outside DIR; a symlink is copied as the file it points to. Names that clash
// get _2, _3 ... before the extension, in sorted order of the sources, so the layout is deterministic.
// The package is assembled in a temporary folder beside DIR and renamed into place when complete.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mxkit/flatten/manifest.h"
#include "mxkit/library/library.h"
#include "mxkit/model/diagnostic.h"
#include "mxkit/model/document.h"

namespace mxkit {

struct PackageOptions {
    bool force = false;         // replace an existing non-empty DIR (it stays intact until the new one is ready)
    bool allowMissing = false;  // a missing referenced file is a warning, and its reference is kept
};

struct PackageResult {
    bool ok = false;
    // True when the package was refused before any work (DIR exists and is not empty, DIR is a file): a
    // usage problem rather than a problem of the document.
    bool refused = false;
    Diagnostics diagnostics;
    Manifest manifest;
};

// `document` holds absolute filenames (flatten.h); `input` is the document it came from (its file name
// names the package's document, and it is the manifest's source for it).
PackageResult writePackage(Document document, const std::filesystem::path& input, const std::filesystem::path& dir,
                           const PackageOptions& options = {});

struct LibraryPackageOptions {
    bool force = false;                // replace an existing OUT
    std::vector<std::string> targets;  // implementations packaged: for these targets (and those they inherit
                                       // from, and all targets); every implementation when empty
};

// A library package (docs/mxflatten.md, "Library packages"): the library folder `folder` as the library
// layout has it, OUT/<libname>/..., holding its definitions file and what it XIncludes, every other file of
// definitions, the implementation files for the chosen targets with the sources they name (file=, and the
// files those #include, found beside them, for GLSL and OSL), the textures its filename values name; plus
// OUT/manifest.json with the library's name, nodedefs and targets. Files are copied byte for byte, at their
// place in the library. A source or texture outside the folder (a package that is a library folder cannot
// point outside itself) is copied to OUT/<libname>/resources/ under a collision-free name and the value
// naming it rewritten to the copy in the packaged document's text; one whose value cannot be rewritten (a
// fileprefix or [tokens] in it, a <token>'s value, a source including files beside it) is an error,
// package/outside-library. `libraries` is the set loaded with `folder` as a root; it gives the
// files, nodedefs and target inheritance. OUT ending in .zip or .mtlz is written as one archive, the
// definitions file first. Documents that define nothing (materials, tests) are not part of the package.
PackageResult writeLibraryPackage(const LibrarySet& libraries, const std::filesystem::path& folder,
                                  const std::filesystem::path& out, const LibraryPackageOptions& options = {});

// The name a referenced file takes in a package: its base name with unsafe characters replaced.
std::string safePackageName(const std::string& baseName);

}  // namespace mxkit
