#pragma once
// Where the embedded libraries (the project's libraries/ folder) are on this machine.
//
// They are found from libmxkit itself, not from the program that loaded it, so that a studio's own tool
// linking the library sees the same definitions as mxlint (whose copy of the code is compiled in, and
// looks from the tool's folder the same way): beside an installed libmxkit,
// <prefix>/share/mxkit/libraries; for a libmxkit in the build tree, the source tree's libraries/. An
// override comes first: setEmbeddedLibraryRoot (the C++ API), else MXKIT_LIBRARIES in the environment
// (MXKIT_LIBRARIES_DIR, its older spelling, still counts).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mxkit {

// The outcome of looking for the embedded libraries: the root found, and every place looked at in order
// (with what made it a candidate), so that "not found" can say where.
struct LibraryRootSearch {
    std::optional<std::filesystem::path> root;
    struct Candidate {
        std::filesystem::path folder;
        std::string why;  // "MXKIT_LIBRARIES", "beside libmxkit", ...
    };
    std::vector<Candidate> looked;
};

// The embedded library root, or nothing when none of the candidates exists.
std::optional<std::filesystem::path> embeddedLibraryRoot();
// The same search, with where it looked.
LibraryRootSearch findEmbeddedLibraryRoot();

// Uses `folder` as the embedded root from now on, ahead of the environment and libmxkit's location; nothing
// goes back to the search. Meant to be called before any library is loaded.
void setEmbeddedLibraryRoot(std::optional<std::filesystem::path> folder);

// Where the embedded root is for a libmxkit at `libraryFile`, or for a `program` with mxkit compiled in (a
// tool, platform/code_location.h): <libdir>/../share/mxkit/libraries (<bindir>/../share/...) when it is
// installed, the source tree's libraries/ when it lies in the build tree. In the order looked at.
std::vector<LibraryRootSearch::Candidate> libraryRootCandidates(const std::filesystem::path& libraryFile,
                                                                bool program = false);

// "libraries not found: looked in A (beside libmxkit), B (...)", with how to point mxkit at them: what
// every tool prints (and exits 2) when the embedded libraries are missing.
std::string librariesNotFoundMessage(const LibraryRootSearch& search);

}  // namespace mxkit
