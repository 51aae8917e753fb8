#include "mxkit/resolve/canonical_path.h"

#include <algorithm>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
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

// The canonical form of an absolute path that lexically_normal would change: "." or ".." parts,
// doubled slashes. The part up to the last "." or ".." is resolved whole, since ".." after a link means the
// link's parent, and remembered by its spelling (the files below a folder given as "../libs" share it);
// the plain rest is resolved folder by folder, as resolve does. (Resolving each such file whole was a
// readlink per component: ~2,300 of them for a corpus given that way.)
std::filesystem::path resolveSpelled(const std::filesystem::path& absolute) {
    auto whole = [&](const std::filesystem::path& p) {
        std::error_code ec;
        std::filesystem::path canonical = std::filesystem::weakly_canonical(p, ec);
        return ec ? p.lexically_normal() : canonical;
    };
    const std::string& spelled = absolute.native();
    std::size_t cut = 0;
    for (std::size_t start = 0; start < spelled.size();) {
        std::size_t end = std::min(spelled.find('/', start), spelled.size());
        std::string_view part(spelled.data() + start, end - start);
        if (part == "." || part == "..") cut = end;
        start = end + 1;
    }
    if (cut == 0 || !absolute.is_absolute()) return whole(absolute);  // a doubled slash only; or no working folder
    std::string head = spelled.substr(0, cut);
    std::filesystem::path headCanonical;
    if (auto answer = remembered(head)) {
        headCanonical = *answer;
    } else {
        headCanonical = whole(head);
        std::lock_guard<std::mutex> lock(knownMutex());
        known().emplace(head, headCanonical);
    }
    // (The rest without its leading slashes: a doubled one would make it an absolute path of its own.)
    std::size_t rest = std::min(spelled.find_first_not_of('/', cut), spelled.size());
    std::filesystem::path joined = rest < spelled.size() ? headCanonical / spelled.substr(rest) : headCanonical;
    if (joined.is_absolute() && joined.lexically_normal() == joined) return resolve(joined);
    return whole(absolute);
}

}  // namespace

std::filesystem::path canonicalPath(const std::filesystem::path& path) {
    // An absolute path asked about again is found by its spelling, before the work of normalising it.
    if (path.is_absolute())
        if (auto answer = remembered(path.native())) return *answer;
    std::error_code ec;
    std::filesystem::path absolute = path.is_absolute() ? path : std::filesystem::absolute(path, ec);
    if (ec) absolute = path;
    // A relative path is remembered by its absolute spelling (the working folder's and its own): asked
    // again while the working folder stays, it needs no more than that.
    const std::string asked = absolute.native();
    if (!path.is_absolute() && absolute.is_absolute())
        if (auto answer = remembered(asked)) return *answer;
    // A folder named with a trailing slash ("libs/") is the folder: one name either way.
    if (std::string spelled = absolute.native(); spelled.size() > 1 && spelled.back() == '/') {
        while (spelled.size() > 1 && spelled.back() == '/') spelled.pop_back();
        absolute = spelled;
    }
    std::filesystem::path normal = absolute.lexically_normal();
    std::filesystem::path canonical = normal == absolute && normal.is_absolute() ? resolve(normal) : resolveSpelled(absolute);
    if (absolute.is_absolute()) {
        std::lock_guard<std::mutex> lock(knownMutex());
        known().emplace(asked, canonical);
    }
    return canonical;
}

std::filesystem::path absoluteNormal(const std::filesystem::path& path) {
    std::error_code ec;
    std::filesystem::path absolute = std::filesystem::absolute(path, ec);
    return (ec ? path : absolute).lexically_normal();
}

}  // namespace mxkit
