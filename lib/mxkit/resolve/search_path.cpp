#include "mxkit/resolve/search_path.h"

#include <algorithm>
#include <cstdlib>
#include <string_view>
#include <system_error>

#ifndef _WIN32
#include <sys/stat.h>
#endif

namespace mxkit {
namespace {

// Whether a path so spelled is lexically normal already: no empty (doubled or trailing slash), "." or ".."
// component. Most references and folders are; joining and normalizing them with std::filesystem::path is
// path arithmetic that cost more than the file check it comes before (a corpus lint tries ~4,000
// candidates for its filename inputs).
bool plainSpelling(std::string_view spelling) {
    for (std::size_t start = 0; start < spelling.size();) {
        std::size_t end = std::min(spelling.find('/', start), spelling.size());
        std::string_view part = spelling.substr(start, end - start);
        if ((part.empty() && start != 0) || part == "." || part == "..") return false;
        start = end + 1;
    }
    return !spelling.empty() && (spelling.size() == 1 || spelling.back() != '/');
}

// A file, or anything that is not a folder (a device, a link to either): one stat.
bool isFile(const std::filesystem::path& p) {
#ifndef _WIN32
    struct stat st;
    return ::stat(p.c_str(), &st) == 0 && !S_ISDIR(st.st_mode);
#else
    std::error_code ec;
    std::filesystem::file_status status = std::filesystem::status(p, ec);
    return !ec && std::filesystem::exists(status) && !std::filesystem::is_directory(status);
#endif
}

// `directory`/`reference` (relative), lexically normal, when it is a file.
std::optional<std::filesystem::path> fileIn(const std::filesystem::path& directory, const std::filesystem::path& reference) {
#ifndef _WIN32
    const std::string& folder = directory.native();
    if (plainSpelling(folder) && plainSpelling(reference.native())) {
        std::string joined;
        joined.reserve(folder.size() + 1 + reference.native().size());
        joined += folder;
        if (joined.back() != '/') joined += '/';
        joined += reference.native();
        struct stat st;
        if (::stat(joined.c_str(), &st) != 0 || S_ISDIR(st.st_mode)) return std::nullopt;
        return std::filesystem::path(std::move(joined));
    }
#endif
    std::filesystem::path candidate = (directory / reference).lexically_normal();
    if (isFile(candidate)) return candidate;
    return std::nullopt;
}

}  // namespace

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
    if (reference.empty()) return std::nullopt;
    if (reference.is_absolute()) {
        if (isFile(reference)) return reference;
        return std::nullopt;
    }
    if (relativeTo)
        if (std::optional<std::filesystem::path> found = fileIn(*relativeTo, reference)) return found;
    for (const auto* group : {&paths_, &environment_, &libraries_})
        for (const SearchPathEntry& entry : *group)
            if (std::optional<std::filesystem::path> found = fileIn(entry.directory, reference)) return found;
    return std::nullopt;
}

std::vector<std::filesystem::path> SearchPath::candidates(const std::filesystem::path& reference,
                                                         const std::filesystem::path* relativeTo) const {
    if (reference.empty()) return {};
    if (reference.is_absolute()) return {reference};
    std::vector<std::filesystem::path> all;
    if (relativeTo) all.push_back((*relativeTo / reference).lexically_normal());
    for (const auto* group : {&paths_, &environment_, &libraries_})
        for (const SearchPathEntry& entry : *group) all.push_back((entry.directory / reference).lexically_normal());
    return all;
}

}  // namespace mxkit
