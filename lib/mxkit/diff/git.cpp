#include "mxkit/diff/git.h"

#include <fstream>
#include <random>
#include <vector>

#include "mxkit/io/program.h"

namespace mxkit::diff {
namespace {

// Runs git with `arguments`; false when it cannot start or exits with non-zero.
bool runGit(const std::string& git, const std::filesystem::path& repository, std::vector<std::string> arguments, std::string& output) {
    arguments.insert(arguments.begin(), {git, "-C", repository.string()});
    ProgramRun run = runProgram(arguments);
    output = std::move(run.output);
    return run.succeeded();
}

std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    return s;
}

}  // namespace

TemporaryFolder::TemporaryFolder() {
    std::random_device device;
    std::error_code ec;
    std::filesystem::path base = std::filesystem::temp_directory_path(ec);
    if (ec) base = "/tmp";
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::filesystem::path candidate = base / ("mxdiff-" + std::to_string(device()));
        if (std::filesystem::create_directory(candidate, ec)) {
            path_ = candidate;
            return;
        }
    }
}

TemporaryFolder::~TemporaryFolder() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
}

Extracted extractAtRevision(const std::string& revision, const std::filesystem::path& path, const std::filesystem::path& into,
                            const std::string& git) {
    Extracted result;
    std::error_code ec;
    std::filesystem::path absolute = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
    std::filesystem::path folder = std::filesystem::is_directory(absolute, ec) ? absolute : absolute.parent_path();
    std::string top;
    if (!runGit(git, folder, {"rev-parse", "--show-toplevel"}, top)) {
        result.error = "'" + path.string() + "' is not in a git working tree";
        return result;
    }
    std::filesystem::path repository = trimmed(top);
    std::string ignored;
    if (!runGit(git, repository, {"rev-parse", "--verify", "--quiet", "--end-of-options", revision + "^{commit}"}, ignored)) {
        result.error = "'" + revision + "' is no revision of the repository at '" + repository.string() + "'";
        return result;
    }
    std::filesystem::path relative = absolute.lexically_relative(std::filesystem::weakly_canonical(repository, ec));
    std::string inRepository = relative.generic_string();
    if (inRepository == ".") inRepository.clear();
    std::string listing;
    std::string spec = inRepository.empty() ? std::string(".") : inRepository;
    if (!runGit(git, repository, {"ls-tree", "-r", "-z", "--name-only", "--end-of-options", revision, "--", spec}, listing)) {
        result.error = "git could not list '" + spec + "' at '" + revision + "'";
        return result;
    }
    std::vector<std::string> files;
    for (std::size_t start = 0; start < listing.size();) {
        std::size_t end = listing.find('\0', start);
        if (end == std::string::npos) end = listing.size();
        if (end > start) files.push_back(listing.substr(start, end - start));
        start = end + 1;
    }
    if (files.empty()) {
        result.error = "'" + spec + "' does not exist at '" + revision + "'";
        return result;
    }
    for (const std::string& file : files) {
        std::string content;
        if (!runGit(git, repository, {"show", "--end-of-options", revision + ":" + file}, content)) {
            result.error = "git could not show '" + revision + ":" + file + "'";
            return result;
        }
        std::filesystem::path target = into / file;
        std::filesystem::create_directories(target.parent_path(), ec);
        std::ofstream out(target, std::ios::binary);
        out.write(content.data(), std::streamsize(content.size()));
        if (!out) {
            result.error = "could not write '" + target.string() + "'";
            return result;
        }
    }
    result.path = inRepository.empty() ? into : into / relative;
    result.shownAs = revision + ":" + inRepository;
    return result;
}

}  // namespace mxkit::diff
