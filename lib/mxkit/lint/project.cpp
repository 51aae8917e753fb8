#include "mxkit/lint/project.h"

#include <algorithm>
#include <fstream>
#include <set>

#include <unistd.h>

#include <fmt/core.h>

#include "mxkit/archive/archive.h"
#include "mxkit/archive/file_tree.h"
#include "mxkit/io/program.h"
#include "mxkit/lint/package.h"

namespace fs = std::filesystem;

namespace mxkit::lint {

namespace {

fs::path workingFolder() {
    std::error_code ec;
    fs::path cwd = fs::current_path(ec);
    return ec ? fs::path("/") : cwd.lexically_normal();
}

fs::path absoluteNormal(const fs::path& path, const fs::path& base) {
    fs::path p = path.is_absolute() ? path : base / path;
    p = p.lexically_normal();
    // "dir/" normalises to "dir/" (an empty last part); the folder is meant.
    if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
    return p;
}

// The path relative to `root` when below it, else none.
std::optional<std::string> below(const fs::path& path, const fs::path& root) {
    fs::path relative = path.lexically_relative(root);
    if (relative.empty() || *relative.begin() == "..") return std::nullopt;
    return relative.generic_string();
}

void fail(Collected& out, std::string message) {
    Diagnostic d;
    d.code = "lint/input";
    d.message = std::move(message);
    out.error = std::move(d);
}

// What git ignores below `folder` (relative to it; ignored folders with a trailing '/'), from
// `git ls-files --others --ignored --exclude-standard --directory`: untracked entries only, so that a
// tracked file is linted even when a .gitignore pattern matches it, as git itself treats it. None when git
// cannot be run or fails here (a note says so).
std::optional<std::set<std::string>> gitIgnored(const fs::path& folder, std::vector<std::string>& notes) {
    ProgramRun git = runProgram({"git", "-C", folder.string(), "ls-files", "-z", "--others", "--ignored", "--exclude-standard", "--directory"});
    if (!git.started) {
        notes.push_back(fmt::format("'{}' is in a git work tree, but git cannot be run: .gitignore is not applied "
                                    "(exclude globs still are)", folder.string()));
        return std::nullopt;
    }
    if (git.exitCode != 0) {
        notes.push_back(fmt::format("git could not list the ignored files below '{}' (is the repository owned by "
                                    "someone else? see git's safe.directory): .gitignore is not applied", folder.string()));
        return std::nullopt;
    }
    const std::string& output = git.output;
    std::set<std::string> ignored;
    for (std::size_t start = 0; start < output.size();) {
        std::size_t end = output.find('\0', start);
        if (end == std::string::npos) end = output.size();
        if (end > start) ignored.insert(output.substr(start, end - start));
        start = end + 1;
    }
    return ignored;
}

}  // namespace

std::optional<fs::path> gitTopLevel(const fs::path& folder) {
    std::error_code ec;
    for (fs::path dir = absoluteNormal(folder, workingFolder()); !dir.empty(); dir = dir.parent_path()) {
        if (fs::exists(dir / ".git", ec)) return dir;
        if (dir == dir.parent_path()) break;
    }
    return std::nullopt;
}

ProjectRoot findProjectRoot(const std::optional<fs::path>& configFile, bool useConfig, const fs::path& from) {
    fs::path cwd = from.empty() ? workingFolder() : absoluteNormal(from, workingFolder());
    if (useConfig) {
        std::optional<fs::path> config = configFile ? configFile : findConfig(cwd);
        if (config) return {absoluteNormal(*config, cwd).parent_path(), kConfigFileName};
    }
    if (auto top = gitTopLevel(cwd)) return {*top, "git"};
    return {cwd, "working folder"};
}

ProjectPaths::ProjectPaths(fs::path root) : root_(std::move(root)), workingFolder_(workingFolder()) {}

fs::path ProjectPaths::absolute(const std::string& path) const { return absoluteNormal(path, workingFolder_); }

const std::string& ProjectPaths::operator()(const std::string& path) {
    auto [it, added] = known_.try_emplace(path);
    if (!added) return it->second;
    fs::path full = absolute(path);
    std::optional<std::string> relative = below(full, root_);
    it->second = relative ? *relative : full.generic_string();
    return it->second;
}

bool excludedBy(const std::vector<std::string>& globs, const std::string& relativePath) {
    for (const std::string& glob : globs) {
        if (glob.find('/') != std::string::npos) {
            if (globMatches(glob, relativePath) || globMatches(glob, relativePath + "/")) return true;
            continue;
        }
        std::string_view rest(relativePath);
        while (!rest.empty()) {
            std::size_t slash = rest.find('/');
            if (globMatches(glob, rest.substr(0, slash))) return true;
            if (slash == std::string_view::npos) break;
            rest.remove_prefix(slash + 1);
        }
    }
    return false;
}

Collected collectFiles(const std::vector<std::string>& inputs, const CollectOptions& options) {
    Collected out;
    const fs::path cwd = workingFolder();
    auto addPackage = [&](const fs::path& folder) {
        std::error_code ec;
        fs::path key = fs::weakly_canonical(folder, ec);
        for (const fs::path& known : out.packages)
            if (fs::weakly_canonical(known, ec) == key) return;
        out.packages.push_back(folder);
    };
    // Whether a path is excluded: by --exclude (relative to the project root) or by the exclude of the
    // configuration that applies to it (relative to that file's folder). A bad configuration is an error.
    auto excluded = [&](const fs::path& path) {
        fs::path full = absoluteNormal(path, cwd);
        if (!options.exclude.empty())
            if (auto relative = below(full, options.root); relative && excludedBy(options.exclude, *relative)) return true;
        if (!options.configFor) return false;
        ConfigResult config = options.configFor(full);
        if (config.error) {
            if (!out.error) out.error = config.error;
            return false;
        }
        if (!config.config || config.config->exclude.empty()) return false;
        auto relative = below(full, absoluteNormal(config.config->file, cwd).parent_path());
        return relative && excludedBy(config.config->exclude, *relative);
    };
    for (const std::string& input : inputs) {
        std::error_code ec;
        if (fs::is_directory(input, ec)) {
            std::optional<std::set<std::string>> ignored;
            if (options.respectIgnores && gitTopLevel(input)) ignored = gitIgnored(input, out.notes);
            if (excluded(input)) continue;
            if (auto package = packageFolderOf(input)) addPackage(*package);
            std::vector<fs::path> found;
            for (auto it = fs::recursive_directory_iterator(input, fs::directory_options::skip_permission_denied, ec);
                 !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
                const fs::path& path = it->path();
                std::string name = path.filename().string();
                std::error_code entryError;  // a dangling link must not end the walk
                bool folder = it->is_directory(entryError);
                bool skip = options.respectIgnores && !name.empty() && name[0] == '.';
                if (!skip && ignored && !ignored->empty()) {
                    std::string relative = path.lexically_relative(input).generic_string();
                    skip = ignored->count(folder ? relative + "/" : relative) > 0;
                }
                bool candidate = folder || name == kManifestName || path.extension() == ".mtlx";
                if (!skip && candidate && (options.exclude.size() || options.configFor)) skip = excluded(path);
                if (out.error) return out;
                if (skip) {
                    if (folder) it.disable_recursion_pending();
                    continue;
                }
                if (folder) {
                    if (::access(path.c_str(), R_OK | X_OK) != 0) {
                        out.unseen.push_back(path);
                        it.disable_recursion_pending();
                    }
                    continue;
                }
                if (name == kManifestName) addPackage(path.parent_path());
                else if (path.extension() == ".mtlx") found.push_back(path);
            }
            if (ec) {
                fail(out, fmt::format("cannot read folder '{}': {}", input, ec.message()));
                return out;
            }
            std::sort(found.begin(), found.end());
            out.files.insert(out.files.end(), found.begin(), found.end());
        } else if (fs::exists(input, ec)) {
            if (!std::ifstream(input, std::ios::binary)) {
                fail(out, fmt::format("cannot read '{}'", input));
                return out;
            }
            bool skip = excluded(input);
            if (out.error) return out;
            if (skip) continue;
            if (auto package = packageFolderOf(input)) addPackage(*package);
            // An archive is checked as a package, and its documents are linted as a folder's are, all in
            // memory: its entries are named "pkg.zip!/entry" (archive/file_tree.h), which every reader takes.
            // A refused archive lists nothing; its package check says why.
            if (isArchivePath(input)) {
                if (std::shared_ptr<const FileTree> tree = sharedArchive(input))
                    for (const std::string& name : tree->files())
                        if (fs::path(name).extension() == ".mtlx") out.files.push_back(archiveMemberPath(input, name));
                continue;
            }
            // A manifest.json stands for its package: its documents are linted as files too.
            if (fs::path(input).filename() == kManifestName) {
                fs::path folder = fs::path(input).parent_path().empty() ? fs::path(".") : fs::path(input).parent_path();
                std::vector<fs::path> found;
                for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
                    if (std::error_code entryError; it->path().extension() == ".mtlx" && !it->is_directory(entryError))
                        found.push_back(it->path());
                std::sort(found.begin(), found.end());
                out.files.insert(out.files.end(), found.begin(), found.end());
            } else {
                out.files.emplace_back(input);
            }
        } else {
            fail(out, fmt::format("'{}' does not exist", input));
            return out;
        }
    }
    return out;
}

}  // namespace mxkit::lint
