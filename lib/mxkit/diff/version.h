#pragma once
// One side of a comparison: a node library as it was (OLD) or as it is (NEW), read from a file, a library
// folder, or a folder extracted from a git revision (git.h).

#include <filesystem>
#include <optional>
#include <string>

#include "mxkit/library/library.h"
#include "mxkit/model/diagnostic.h"

namespace mxkit::diff {

struct LibraryVersion {
    // How reports name it: the path as given, or "REV:path" for a revision.
    std::string label;
    // The definitions of this version alone: what its interface is.
    LibrarySet definitions;
    // The same, then the embedded libraries (unless left out): the cpu implementations and the nodes its
    // graphs use that it does not define itself, so that its nodedefs can be evaluated. Its own
    // definitions come first and win, as a --library folder's would if it were loaded first.
    LibrarySet evaluation;
    // The embedded libraries alone (empty when left out): the nodedefs the native cpu kernels are written
    // for, whose inputs they take by position.
    LibrarySet embedded;
    // Where its files were read from, and how reports spell that folder (a revision's files are read from
    // a temporary folder but shown as "REV:path").
    std::filesystem::path readFrom;
    std::string shownAs;

    // `location` with its file as reports show it.
    SourceLocation shown(const SourceLocation& location) const;
};

struct VersionOptions {
    bool useDefaultLibraries = true;  // for `evaluation` only
    std::optional<std::filesystem::path> embeddedRoot;  // default: embeddedLibraryRoot()
};

// Reads a version from a .mtlx file or a library folder (legacy files are read upgraded to 1.39, as every
// library file is). Nothing, with an error in `diagnostics`, when `path` is neither or none of its files
// could be read; problems in single files are added to `diagnostics` as the loader reports them.
std::optional<LibraryVersion> loadVersion(const std::filesystem::path& path, std::string label,
                                          const VersionOptions& options, Diagnostics& diagnostics);

}  // namespace mxkit::diff
