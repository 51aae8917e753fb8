#include "mxkit/resolve/canonical_path.h"

#include <mutex>
#include <string>
#include <system_error>
#include <unordered_map>

namespace mxkit {

std::filesystem::path canonicalPath(const std::filesystem::path& path) {
    static std::mutex mutex;
    static std::unordered_map<std::string, std::filesystem::path> known;
    // An absolute path asked about again is found by its spelling, before the work of normalising it.
    if (path.is_absolute()) {
        std::lock_guard<std::mutex> lock(mutex);
        auto found = known.find(path.native());
        if (found != known.end()) return found->second;
    }
    std::error_code ec;
    std::filesystem::path absolute = path.is_absolute() ? path : std::filesystem::absolute(path, ec);
    if (ec) absolute = path;
    std::string key = absolute.lexically_normal().string();
    std::filesystem::path canonical;
    bool resolved = false;
    {
        std::lock_guard<std::mutex> lock(mutex);
        auto found = known.find(key);
        if (found != known.end()) {
            canonical = found->second;
            resolved = true;
        }
    }
    if (!resolved) {
        canonical = std::filesystem::weakly_canonical(absolute, ec);
        if (ec) canonical = absolute.lexically_normal();
    }
    std::lock_guard<std::mutex> lock(mutex);
    if (path.is_absolute()) known.emplace(path.native(), canonical);
    return known.emplace(std::move(key), std::move(canonical)).first->second;
}

}  // namespace mxkit
