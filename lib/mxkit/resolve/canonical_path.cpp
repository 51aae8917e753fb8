#include "mxkit/resolve/canonical_path.h"

#include <mutex>
#include <optional>
#include <string>
#include <system_error>
#include <unordered_map>

namespace mxkit {
namespace {

std::mutex& knownMutex() {
    static std::mutex mutex;
    return mutex;
}

// Answers so far, by the spelling asked and by the absolute, lexically normal path.
std::unordered_map<std::string, std::filesystem::path>& known() {
    static std::unordered_map<std::string, std::filesystem::path> answers;
    return answers;
}

std::optional<std::filesystem::path> remembered(const std::string& key) {
    std::lock_guard<std::mutex> lock(knownMutex());
    auto found = known().find(key);
    if (found == known().end()) return std::nullopt;
    return found->second;
}

// The canonical form of an absolute path without "." or ".." parts. Its folder is resolved (and
// remembered) first, so that each new file costs one lstat rather than a readlink per component: the
// files of a corpus share a few folders. A link, or a path that cannot be looked at, is resolved whole.
std::filesystem::path resolve(const std::filesystem::path& normal) {
    if (auto answer = remembered(normal.native())) return *answer;
    std::filesystem::path canonical;
    std::error_code ec;
    std::filesystem::path parent = normal.parent_path();
    std::filesystem::file_status status = std::filesystem::symlink_status(normal, ec);
    if (parent != normal && !parent.empty() && !std::filesystem::is_symlink(status) &&
        (!ec || status.type() == std::filesystem::file_type::not_found)) {
        canonical = resolve(parent) / normal.filename();
    } else {
        canonical = std::filesystem::weakly_canonical(normal, ec);
        if (ec) canonical = normal;
    }
    std::lock_guard<std::mutex> lock(knownMutex());
    return known().emplace(normal.native(), std::move(canonical)).first->second;
}

}  // namespace

std::filesystem::path canonicalPath(const std::filesystem::path& path) {
    // An absolute path asked about again is found by its spelling, before the work of normalising it.
    if (path.is_absolute())
        if (auto answer = remembered(path.native())) return *answer;
    std::error_code ec;
    std::filesystem::path absolute = path.is_absolute() ? path : std::filesystem::absolute(path, ec);
    if (ec) absolute = path;
    std::filesystem::path normal = absolute.lexically_normal();
    std::filesystem::path canonical;
    if (normal == absolute && normal.is_absolute()) {
        canonical = resolve(normal);
    } else {
        // "." or ".." in the path: resolved whole, since ".." after a link means the link's parent.
        canonical = std::filesystem::weakly_canonical(absolute, ec);
        if (ec) canonical = normal;
    }
    if (path.is_absolute()) {
        std::lock_guard<std::mutex> lock(knownMutex());
        known().emplace(path.native(), canonical);
    }
    return canonical;
}

}  // namespace mxkit
