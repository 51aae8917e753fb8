#include "mxkit/bake/udims.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <set>

#include "mxkit/model/value.h"
#include "mxkit/resolve/filename.h"

namespace mxkit::bake {

std::optional<UdimTile> udimTile(int udim) {
    if (udim < 1001 || udim > 9999) return std::nullopt;
    UdimTile t;
    t.udim = udim;
    t.u = (udim - 1001) % 10;
    t.v = (udim - 1001) / 10;
    return t;
}

namespace {

std::string trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return std::string(s);
}

std::vector<UdimTile> sorted(std::set<int> numbers) {
    std::vector<UdimTile> tiles;
    for (int n : numbers) tiles.push_back(*udimTile(n));
    return tiles;
}

void collectUdimSets(const Element& element, std::set<int>& out) {
    for (const Element* info : element.childElements("geominfo"))
        for (const Element* prop : info->childElements("geomprop"))
            if (prop->name() == "udimset")
                for (const std::string& entry : splitStringArray(prop->attribute("value")))
                    if (int n = 0; std::from_chars(entry.data(), entry.data() + entry.size(), n).ec == std::errc() && udimTile(n))
                        out.insert(n);
}

// Every filename value holding <UDIM>, with the path of elements it inherits fileprefix through.
void collectUdimFiles(const Element& element, ElementPath& path, std::vector<std::string>& out) {
    path.push_back(&element);
    if ((element.is("input") || element.is("token")) && element.type() == "filename") {
        SubstitutionResult r = resolveFilenameValue(path);
        if (r.text.find("<UDIM>") != std::string::npos) out.push_back(r.text);
    }
    for (const Element& child : element.children)
        if (child.isElement()) collectUdimFiles(child, path, out);
    path.pop_back();
}

// A folder found as filenames are (absolute, else beside the document, else through the search path).
std::optional<std::filesystem::path> locateFolder(const std::filesystem::path& folder, const std::string& documentFile,
                                                  const SearchPath& searchPath) {
    std::error_code ec;
    if (folder.is_absolute()) return std::filesystem::is_directory(folder, ec) ? std::optional(folder) : std::nullopt;
    std::vector<std::filesystem::path> candidates{std::filesystem::path(documentFile).parent_path() / folder};
    for (const SearchPathEntry& e : searchPath.entries()) candidates.push_back(e.directory / folder);
    for (const std::filesystem::path& c : candidates)
        if (std::filesystem::is_directory(c.empty() ? "." : c, ec)) return c.empty() ? std::filesystem::path(".") : c;
    return std::nullopt;
}

}  // namespace

std::optional<std::vector<UdimTile>> parseUdimList(std::string_view text, std::string& error) {
    std::set<int> numbers;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t comma = text.find(',', start);
        std::string entry = trim(text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
        int n = 0;
        auto [end, ec] = std::from_chars(entry.data(), entry.data() + entry.size(), n);
        if (entry.empty() || ec != std::errc() || end != entry.data() + entry.size() || !udimTile(n)) {
            error = "'" + entry + "' is not a UDIM tile number (1001..9999)";
            return std::nullopt;
        }
        numbers.insert(n);
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return sorted(numbers);
}

UdimPlan autoUdims(const Document& document, const SearchPath& searchPath) {
    std::set<int> numbers;
    collectUdimSets(document.root, numbers);
    if (!numbers.empty()) return {sorted(numbers), "udimset"};

    std::vector<std::string> files;
    ElementPath path;
    collectUdimFiles(document.root, path, files);
    for (const std::string& file : files) {
        // The folder the <UDIM> file lives in: located like any file, with the token's folder part.
        std::filesystem::path pattern(file);
        std::string name = pattern.filename().string();
        std::size_t at = name.find("<UDIM>");
        if (at == std::string::npos) continue;  // <UDIM> in a folder name: not scanned
        std::string before = name.substr(0, at), after = name.substr(at + 6);
        std::filesystem::path folder = pattern.parent_path();
        std::optional<std::filesystem::path> located = locateFolder(folder, document.path(), searchPath);
        if (!located) continue;
        std::error_code ec;
        for (const auto& entry : std::filesystem::directory_iterator(*located, ec)) {
            std::string candidate = entry.path().filename().string();
            if (candidate.size() != before.size() + 4 + after.size()) continue;
            if (candidate.compare(0, before.size(), before) != 0 ||
                candidate.compare(before.size() + 4, after.size(), after) != 0)
                continue;
            std::string digits = candidate.substr(before.size(), 4);
            int n = 0;
            if (std::from_chars(digits.data(), digits.data() + 4, n).ec == std::errc() && udimTile(n)) numbers.insert(n);
        }
    }
    if (!numbers.empty()) return {sorted(numbers), "files on disk"};
    return {{*udimTile(1001)}, "default"};
}

}  // namespace mxkit::bake
