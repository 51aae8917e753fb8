#pragma once
// The project a lint run belongs to, and which files it lints. docs/lint.md, "Paths, project root and
// ignored files".
//
// The project root keys everything that must not depend on how a path was spelled on the command line
// (`libraries`, `./libraries`, an absolute path, one staged file from pre-commit): baseline entries, the
// URIs of SARIF, the paths of the GitLab and JUnit reports, the documents --fix updates.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "mxkit/lint/config.h"

namespace mxkit::lint {

struct ProjectRoot {
    std::filesystem::path folder;  // absolute, lexically normal
    std::string origin;            // ".mxlint.json", "git" or "working folder", for --verbose
};

// The folder of the .mxlint.json that configures the working folder (or of `configFile`, --config), else
// the top of the git work tree holding the working folder, else the working folder. Without `useConfig`
// (--no-config) configuration files are not looked for. `from`, when given, stands for the working folder
// (the language server's workspace folder).
ProjectRoot findProjectRoot(const std::optional<std::filesystem::path>& configFile, bool useConfig,
                            const std::filesystem::path& from = {});

// The top of the git work tree holding `folder` (the nearest folder above it with a .git entry), if any.
std::optional<std::filesystem::path> gitTopLevel(const std::filesystem::path& folder);

// A file's path as the project knows it: relative to the root with '/' separators when below it, else
// absolute (still with '/'). The same for every spelling of the same file. Answers are remembered.
class ProjectPaths {
public:
    explicit ProjectPaths(std::filesystem::path root);
    const std::filesystem::path& root() const { return root_; }
    const std::string& operator()(const std::string& path);
    // The absolute, lexically normal form of a path (relative ones against the working folder).
    std::filesystem::path absolute(const std::string& path) const;

private:
    std::filesystem::path root_, workingFolder_;
    std::unordered_map<std::string, std::string> known_;
};

// Which files a run lints: the .mtlx files given, and those found below the folders given, without
//  - hidden entries (a name starting with '.') below a folder given: `mxlint .` skips `.git/`, `.cache/`;
//  - what git ignores (.gitignore, .git/info/exclude, core.excludesFile) below a folder given, asked of
//    `git ls-files` when the folder is in a git work tree; unless `respectIgnores` is false (--no-ignore);
//  - what an `exclude` glob of the file's .mxlint.json (relative to its folder) or an `exclude` glob of
//    the options (--exclude, relative to the project root) matches; these apply to files given by name too.
struct CollectOptions {
    std::vector<std::string> exclude;  // --exclude globs
    bool respectIgnores = true;
    std::filesystem::path root;  // the project root, for `exclude`
    // The configuration of a path (its `exclude`), or the error reading it; null: none.
    std::function<ConfigResult(const std::filesystem::path&)> configFor;
};

struct Collected {
    std::vector<std::filesystem::path> files;     // in the order given; each folder's sorted
    std::vector<std::filesystem::path> packages;  // folders holding manifest.json, each once
    std::vector<std::filesystem::path> unseen;    // folders below those given that could not be searched
    std::vector<std::string> notes;               // what could not be applied (git missing), for stderr
    std::optional<Diagnostic> error;              // a path missing or unreadable, a bad configuration: exit 2
};

Collected collectFiles(const std::vector<std::string>& inputs, const CollectOptions& options);

// Whether a path (relative, '/'-separated) is matched by a glob list: a glob without '/' matches any path
// component (a file or folder name), one with '/' the whole path (config.h's globMatches).
bool excludedBy(const std::vector<std::string>& globs, const std::string& relativePath);

}  // namespace mxkit::lint
