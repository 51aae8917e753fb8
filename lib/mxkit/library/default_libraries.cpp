#include "mxkit/library/default_libraries.h"

#include "mxkit/platform/code_location.h"

#include <cstdlib>
#include <mutex>
#include <system_error>

namespace mxkit {
namespace {

bool isDirectory(const std::filesystem::path& p) {
    std::error_code ec;
    return std::filesystem::is_directory(p, ec);
}

// True when `p` lies inside `dir` (both made absolute and normal).
bool isInside(const std::filesystem::path& p, const std::filesystem::path& dir) {
    std::error_code ec;
    auto rel = std::filesystem::relative(p, dir, ec);
    return !ec && !rel.empty() && *rel.begin() != "..";
}

// Where libmxkit is does not change while the process runs: worked out once (the linter asks per file).
const LibraryRootSearch& searchBesideLibrary() {
    static const LibraryRootSearch search = [] {
        LibraryRootSearch s;
        const CodeLocation& code = codeLocation();
        if (code.file.empty()) return s;
        s.looked = libraryRootCandidates(code.file, code.program);
        for (const LibraryRootSearch::Candidate& c : s.looked)
            if (isDirectory(c.folder)) {
                s.root = c.folder;
                break;
            }
        return s;
    }();
    return search;
}

std::mutex overrideMutex;
std::optional<std::filesystem::path> apiOverride;  // guarded by overrideMutex

}  // namespace

std::vector<LibraryRootSearch::Candidate> libraryRootCandidates(const std::filesystem::path& libraryFile,
                                                                bool program) {
    std::vector<LibraryRootSearch::Candidate> candidates;
    // MXKIT_LIBDIR_TO_LIBRARIES, MXKIT_BINDIR_TO_LIBRARIES: the installed layout's paths from the library
    // and the tools' folders to the libraries, worked out by CMake from the install directories
    // ("../share/mxkit/libraries").
    if (program)
        candidates.push_back({(libraryFile.parent_path() / MXKIT_BINDIR_TO_LIBRARIES).lexically_normal(),
                              "beside " + libraryFile.filename().string()});
    else
        candidates.push_back({(libraryFile.parent_path() / MXKIT_LIBDIR_TO_LIBRARIES).lexically_normal(), "beside libmxkit"});
    if (isInside(libraryFile, MXKIT_BUILD_DIR))
        candidates.push_back({std::filesystem::path(MXKIT_SOURCE_LIBRARIES_DIR), "libmxkit's source tree"});
    return candidates;
}

// The override in force (the API's, else the environment's) and what set it; nothing without one.
static std::optional<LibraryRootSearch::Candidate> overrideRoot() {
    {
        std::lock_guard<std::mutex> lock(overrideMutex);
        if (apiOverride) return LibraryRootSearch::Candidate{*apiOverride, "setEmbeddedLibraryRoot"};
    }
    for (const char* variable : {"MXKIT_LIBRARIES", "MXKIT_LIBRARIES_DIR"})
        if (const char* over = std::getenv(variable); over && *over)
            return LibraryRootSearch::Candidate{std::filesystem::path(over), variable};
    return std::nullopt;
}

LibraryRootSearch findEmbeddedLibraryRoot() {
    // An override that names no folder is not replaced by another root: the user asked for that one.
    if (std::optional<LibraryRootSearch::Candidate> over = overrideRoot()) {
        LibraryRootSearch s;
        if (isDirectory(over->folder)) s.root = over->folder;
        s.looked.push_back(std::move(*over));
        return s;
    }
    return searchBesideLibrary();
}

std::optional<std::filesystem::path> embeddedLibraryRoot() {
    // The linter asks once per file: no copy of the search's candidates on this path.
    if (std::optional<LibraryRootSearch::Candidate> over = overrideRoot()) {
        if (isDirectory(over->folder)) return std::move(over->folder);
        return std::nullopt;
    }
    return searchBesideLibrary().root;
}

void setEmbeddedLibraryRoot(std::optional<std::filesystem::path> folder) {
    std::lock_guard<std::mutex> lock(overrideMutex);
    apiOverride = std::move(folder);
}

std::string librariesNotFoundMessage(const LibraryRootSearch& search) {
    std::string message = "libraries not found: ";
    if (search.looked.empty()) message += "the location of libmxkit could not be read";
    for (std::size_t i = 0; i < search.looked.size(); ++i) {
        if (i) message += ", ";
        message += search.looked[i].folder.string() + " (" + search.looked[i].why + ")";
    }
    return message + "; set MXKIT_LIBRARIES to the folder holding stdlib/, or pass --no-default-libraries with "
                     "--library folders";
}

}  // namespace mxkit
