#include "mxkit/bake/udims.h"

#include <algorithm>
#include <charconv>
#include <set>

#include "mxkit/model/value.h"
#include "mxkit/resolve/filename.h"
#include "mxkit/semantics/file_reference.h"

namespace mxkit::bake {

std::optional<UdimTile> udimTile(int udim) {
    if (udim < kFirstUdim || udim > kLastUdim) return std::nullopt;  // the tiles textures are read from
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

// The tiles that the document's tiled filenames have on disk, read as every tool reads them
// (semantics/file_reference.h): the tiles a bake covers are the ones lint saw and the image kernel samples.
void collectFileTiles(const Element& element, ElementPath& path, const std::string& documentFile,
                      const SearchPath& searchPath, std::set<int>& out) {
    path.push_back(&element);
    if ((element.is("input") || element.is("token")) && element.type() == "filename") {
        FileReference ref = resolveFileReference(path, searchPath, {}, documentFile);
        for (const FileTile& tile : ref.tiles) out.insert(tile.udim);
    }
    for (const Element& child : element.children)
        if (child.isElement()) collectFileTiles(child, path, documentFile, searchPath, out);
    path.pop_back();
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

    ElementPath path;
    collectFileTiles(document.root, path, document.path(), searchPath, numbers);
    if (!numbers.empty()) return {sorted(numbers), "files on disk"};
    return {{*udimTile(1001)}, "default"};
}

}  // namespace mxkit::bake
