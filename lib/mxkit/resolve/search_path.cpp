#include "mxkit/resolve/search_path.h"

#include <cstdlib>
#include <system_error>

namespace mxkit {

char SearchPath::environmentSeparator() {
#ifdef _WIN32
    return ';';
#else
    return ':';
#endif
}

void SearchPath::addPath(const std::filesystem::path& directory) {
    paths_.push_back({directory, "--path"});
}

void SearchPath::addEnvironment(std::string_view value) {
    const char sep = environmentSeparator();
    std::size_t start = 0;
    while (start <= value.size()) {
        std::size_t end = value.find(sep, start);
        if (end == std::string_view::npos) end = value.size();
        std::string_view item = value.substr(start, end - start);
        if (!item.empty()) environment_.push_back({std::filesystem::path(std::string(item)), "MATERIALX_SEARCH_PATH"});
        start = end + 1;
    }
}

void SearchPath::addLibraryRoot(const std::filesystem::path& directory) {
    libraries_.push_back({directory, "library"});
}

void SearchPath::addEnvironmentFromProcess() {
    if (const char* value = std::getenv("MATERIALX_SEARCH_PATH")) addEnvironment(value);
}

std::vector<SearchPathEntry> SearchPath::entries() const {
    std::vector<SearchPathEntry> all = paths_;
    all.insert(all.end(), environment_.begin(), environment_.end());
    all.insert(all.end(), libraries_.begin(), libraries_.end());
    return all;
}

std::optional<std::filesystem::path> SearchPath::find(const std::filesystem::path& reference,
                                                      const std::filesystem::path* relativeTo) const {
    std::error_code ec;
    auto isFile = [&](const std::filesystem::path& p) {
        return std::filesystem::exists(p, ec) && !std::filesystem::is_directory(p, ec);
    };
    if (reference.empty()) return std::nullopt;
    if (reference.is_absolute()) {
        if (isFile(reference)) return reference;
        return std::nullopt;
    }
    if (relativeTo) {
        std::filesystem::path candidate = (*relativeTo / reference).lexically_normal();
        if (isFile(candidate)) return candidate;
    }
    for (const auto* group : {&paths_, &environment_, &libraries_}) {
        for (const SearchPathEntry& entry : *group) {
            std::filesystem::path candidate = (entry.directory / reference).lexically_normal();
            if (isFile(candidate)) return candidate;
        }
    }
    return std::nullopt;
}

}  // namespace mxkit
