#pragma once
// The one search path that serves XIncludes, filename inputs and implementation source files.
//
// Order (docs/search-path.md): the directory of the document that holds the reference, then every --path
// directory in the order given, then the entries of MATERIALX_SEARCH_PATH, then the library roots.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mxkit {

struct SearchPathEntry {
    std::filesystem::path directory;
    std::string origin;  // "--path", "MATERIALX_SEARCH_PATH", "library"
};

class SearchPath {
public:
    void addPath(const std::filesystem::path& directory);             // a --path directory
    void addEnvironment(std::string_view value);                     // MATERIALX_SEARCH_PATH's value
    void addLibraryRoot(const std::filesystem::path& directory);     // a folder holding libraries
    // Reads MATERIALX_SEARCH_PATH from the process environment (nothing when unset or empty).
    void addEnvironmentFromProcess();

    // Entries in search order (document-relative lookup comes before all of them).
    std::vector<SearchPathEntry> entries() const;

    // Resolves a reference: absolute paths stand as they are; relative ones are tried against `relativeTo`
    // (the referencing document's directory, when given) and then each entry. Returns the first that exists.
    std::optional<std::filesystem::path> find(const std::filesystem::path& reference,
                                              const std::filesystem::path* relativeTo = nullptr) const;

    // The places find() tries for `reference`, in its order: the reference itself when it is absolute, else
    // beside `relativeTo` (when given), then below each entry. For callers that look for something other
    // than one file there (the folder holding a UDIM set's tiles).
    std::vector<std::filesystem::path> candidates(const std::filesystem::path& reference,
                                                  const std::filesystem::path* relativeTo = nullptr) const;

    // The separator of MATERIALX_SEARCH_PATH on this platform: ':' on POSIX, ';' on Windows.
    static char environmentSeparator();

private:
    std::vector<SearchPathEntry> paths_, environment_, libraries_;
};

}  // namespace mxkit
