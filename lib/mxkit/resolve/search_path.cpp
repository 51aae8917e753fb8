#include "mxkit/resolve/search_path.h"

#include "mxkit/archive/file_tree.h"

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

// A path that may name an archive's entry ("pkg.zip!/x", archive/file_tree.h): looked for there only when
// it is not on disk, and only when it holds a '!', so that a search of folders costs what it did.
bool maybeArchiveMember(const std::string& p) { return p.find('!') != std::string::npos && isArchiveMemberFile(p); }

// A file, or anything that is not a folder (a device, a link to either): one stat; or an archive's entry.
bool isFile(const std::filesystem::path& p) {
#ifndef _WIN32
    struct stat st;
    if (::stat(p.c_str(), &st) == 0) return !S_ISDIR(st.st_mode);
    return maybeArchiveMember(p.native());
#else
    std::error_code ec;
    std::filesystem::file_status status = std::filesystem::status(p, ec);
    if (!ec && std::filesystem::exists(status)) return !std::filesystem::is_directory(status);
    return maybeArchiveMember(p.string());
#endif
}

// `reference` inside `directory` when that is an archive (a --library pkg.zip on the search path).
std::optional<std::filesystem::path> entryIn(const std::filesystem::path& directory, const std::filesystem::path& reference) {
    if (!isArchivePath(directory)) return std::nullopt;
    std::filesystem::path member = archiveMemberPath(directory, reference.lexically_normal().generic_string());
    if (isArchiveMemberFile(member)) return member;
    return std::nullopt;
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
        if (::stat(joined.c_str(), &st) == 0) {
            if (S_ISDIR(st.st_mode)) return std::nullopt;
            return std::filesystem::path(std::move(joined));
        }
        if (maybeArchiveMember(joined)) return std::filesystem::path(std::move(joined));
        return entryIn(directory, reference);
    }
#endif
    std::filesystem::path candidate = (directory / reference).lexically_normal();
    if (isFile(candidate)) return candidate;
    return entryIn(directory, reference);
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
