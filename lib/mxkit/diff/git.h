#pragma once
// A library as a git revision holds it, for `mxdiff --git REV`: its files read with `git show REV:path`
// into a temporary folder, without checking anything out.

#include <filesystem>
#include <string>

namespace mxkit::diff {

// A folder that is removed with everything in it when this goes.
class TemporaryFolder {
public:
    TemporaryFolder();  // a new, empty folder under the system's temporary folder
    ~TemporaryFolder();
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

struct Extracted {
    std::filesystem::path path;  // where `path` of the working tree is now, as of the revision
    std::string shownAs;         // "REV:path/in/repository"
    std::string error;           // empty on success
};

// Writes the file or folder `path` of a git working tree, as it is at `revision`, below `into` (each file at
// its path in the repository). `git` is the program to run.
Extracted extractAtRevision(const std::string& revision, const std::filesystem::path& path, const std::filesystem::path& into,
                            const std::string& git = "git");

}  // namespace mxkit::diff
