#pragma once
// Which UDIM tiles a bake covers.
//
// UDIM tile 1001 + i + 10 j covers u in [i, i+1), v in [j, j+1) (i in 0..9). `--udims auto` takes, in order:
// the document's udimset (a <geomprop name="udimset" type="stringarray"> inside a <geominfo>, the name the
// specification reserves for it; the union over every geominfo), else the tiles that the document's
// <UDIM> and <UVTILE> filenames have on disk (semantics/file_reference.h), else 1001 alone.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/model/document.h"
#include "mxkit/resolve/search_path.h"

namespace mxkit::bake {

struct UdimTile {
    int udim = 1001;
    int u = 0, v = 0;  // integer uv offset of the tile
};

// The tile of a UDIM number; nothing for numbers outside 1001..1100 (kFirstUdim..kLastUdim).
std::optional<UdimTile> udimTile(int udim);

// "1001,1002, 1011" -> tiles, sorted and without duplicates; nothing (and `error` set) on a bad entry.
std::optional<std::vector<UdimTile>> parseUdimList(std::string_view text, std::string& error);

struct UdimPlan {
    std::vector<UdimTile> tiles;
    std::string source;  // "udimset", "files on disk", "default" or "--udims"
    bool tiled() const { return source != "default"; }
};

// The tiles `--udims auto` takes for a document.
UdimPlan autoUdims(const Document& document, const SearchPath& searchPath);

}  // namespace mxkit::bake
