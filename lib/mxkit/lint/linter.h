#pragma once
// Linting files: loading each with its library context and configuration, running the selected rules,
// applying severities, suppressions and per-file ignores. docs/lint.md.

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "mxkit/library/library.h"
#include "mxkit/lint/config.h"
#include "mxkit/lint/context.h"
#include "mxkit/resolve/search_path.h"

namespace mxkit::lint {

struct LintOptions {
    std::vector<std::filesystem::path> paths;      // --path, searched first
    std::vector<std::filesystem::path> libraries;  // --library roots
    bool useDefaultLibraries = true;
    bool environmentSearchPath = true;  // MATERIALX_SEARCH_PATH
    std::optional<std::vector<std::string>> select;  // --select; overrides the configuration's
    std::vector<std::string> ignore;                 // --ignore; added to the configuration's
    std::vector<std::string> targets;                // --target
    bool useConfig = true;                           // false: --no-config
    std::optional<std::filesystem::path> configFile;  // --config: used for every file instead of a search
    bool warningsAsErrors = false;
    LoadOptions load;
};

struct FileLint {
    std::vector<Finding> findings;      // sorted by file, line, column, rule
    std::optional<Diagnostic> fatal;    // could not lint at all (bad configuration): exit 2
};

class Linter {
public:
    explicit Linter(LintOptions options);
    ~Linter();
    Linter(const Linter&) = delete;
    Linter& operator=(const Linter&) = delete;

    FileLint lintFile(const std::filesystem::path& file);
    // Lints `text` as the contents of `file` (an editor's unsaved buffer, a string from the C++ API): the
    // configuration, library context and relative references are those of `file`, which need not exist.
    FileLint lintText(const std::filesystem::path& file, std::string_view text);
    // Lints the files on `threads` threads (0: one per core; never more than there are files) and gives the
    // results in the order of `files`, the same whatever the number of threads (a caller that stops at the
    // first fatal result, a bad configuration, stops at the same one). `progress`, when given, is called
    // after each file with the number done so far, one call at a time. lintFile is safe to call from
    // several threads at once.
    std::vector<FileLint> lintFiles(const std::vector<std::filesystem::path>& files, unsigned threads = 0,
                                    const std::function<void(std::size_t done, const std::filesystem::path& file)>& progress = {});
    // The package/ rules on a package folder (one holding manifest.json; mxkit/lint/package.h). Its
    // documents are linted as files besides; this checks the package as a whole. In package_linter.cpp.
    FileLint lintPackage(const std::filesystem::path& folder);
    // The configuration for a path (null with --no-config or none found), or the error reading it.
    ConfigResult configFor(const std::filesystem::path& path);
    // What a file is checked against, for a tool that answers questions about it as the lint sees it (the
    // language server's hover and go-to-definition): its library set and its search path. With a bad
    // configuration, `fatal` as lintFile gives it, and no set.
    struct FileSetting {
        const LibrarySet* libraries = nullptr;
        SearchPath searchPath;
        std::optional<Diagnostic> fatal;
    };
    FileSetting settingFor(const std::filesystem::path& file);

private:
    struct LibraryKey {
        std::filesystem::path folder;
        std::vector<std::filesystem::path> extra;
        bool operator<(const LibraryKey& other) const {
            return std::tie(folder, extra) < std::tie(other.folder, other.extra);
        }
    };
    // What lintFile needs of a file before reading it: its configuration, library context and set, or the
    // fatal problem (a bad configuration) that stops it.
    struct FileSetup {
        ConfigResult config;
        LibraryContext library;
        const LibrarySet* libraries = nullptr;
        std::optional<Diagnostic> fatal;
    };
    FileSetup setUp(const std::filesystem::path& file);
    FileLint lint(const std::filesystem::path& file, const std::string_view* text);
    const LibrarySet& librariesFor(const LibraryContext& library, const LintConfig* config);
    std::unique_ptr<LibrarySet> buildLibrarySet(const LibraryContext& library,
                                                const std::vector<std::filesystem::path>& extraRoots,
                                                const LintConfig* config) const;
    struct LibrarySlot {
        std::once_flag built;
        std::unique_ptr<LibrarySet> set;
    };
    SearchPath searchPathFor(const LintConfig* config) const;

    LintOptions options_;
    std::map<std::filesystem::path, ConfigResult> configs_;
    std::map<LibraryKey, std::unique_ptr<LibrarySlot>> librarySets_;
    LibraryContextCache libraryContexts_;
    // findLibraryContext's answer by the folder as a file spells it: the files of one folder, most of a
    // run, need no path arithmetic at all.
    std::unordered_map<std::string, LibraryContext> librariesBySpelling_;
    std::mutex mutex_;  // guards the caches above while lintFiles runs lintFile on several threads
};

// Whether a rule runs for a file, and at which severity: nothing when it is off.
std::optional<Severity> effectiveSeverity(const Rule& rule, const LintOptions& options, const LintConfig* config,
                                          const std::filesystem::path& file);

// The path as the user should see it: relative to the working folder when below it, else as given.
std::string displayPath(const std::string& path);

// displayPath for many paths (a report's findings): the working folder is read once, and each path's answer
// is remembered (a report names a few files many times; each answer costs path arithmetic).
class DisplayPaths {
public:
    DisplayPaths();
    const std::string& operator()(const std::string& path);

private:
    std::optional<std::filesystem::path> workingFolder_;  // none when it cannot be read
    std::unordered_map<std::string, std::string> shown_;
};

}  // namespace mxkit::lint
