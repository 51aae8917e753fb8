#include "mxkit/library/default_libraries.h"

#include <cstdlib>
#include <system_error>

namespace mxkit {
namespace {

std::filesystem::path executablePath() {
    std::error_code ec;
    std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::path() : exe;
}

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

}  // namespace

std::optional<std::filesystem::path> embeddedLibraryRoot() {
    if (const char* over = std::getenv("MXKIT_LIBRARIES_DIR"); over && *over) {
        if (isDirectory(over)) return std::filesystem::path(over);
        return std::nullopt;
    }
    // Where the executable is does not change while it runs: worked out once (the linter asks per file, and
    // each answer cost a dozen system calls).
    static const std::optional<std::filesystem::path> besideExecutable = []() -> std::optional<std::filesystem::path> {
        std::filesystem::path exe = executablePath();
        if (exe.empty()) return std::nullopt;
        // An installed tool lives in <prefix>/bin.
        std::filesystem::path installed = exe.parent_path().parent_path() / MXKIT_INSTALL_LIBRARIES_SUBDIR;
        if (isDirectory(installed)) return installed;
        // A tool (or test) run from the build tree uses the source tree's libraries.
        if (isInside(exe, MXKIT_BUILD_DIR) && isDirectory(MXKIT_SOURCE_LIBRARIES_DIR))
            return std::filesystem::path(MXKIT_SOURCE_LIBRARIES_DIR);
        return std::nullopt;
    }();
    return besideExecutable;
}

}  // namespace mxkit
