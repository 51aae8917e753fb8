#pragma once
// Filename values as the specification resolves them: fileprefix inheritance, [interfacetoken]s,
// geometry tokens (<UDIM>, <UVTILE>, <name>), host tokens ({frame}, {0Nframe}, {name}), and relative paths
// taken against the document that holds the value.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/model/diagnostic.h"
#include "mxkit/model/element.h"
#include "mxkit/resolve/search_path.h"

namespace mxkit {

// The chain from the document root down to an element, root first: what fileprefix and tokens inherit
// through. Elements of the model have no parent pointers, so walkers carry this.
using ElementPath = std::vector<const Element*>;

// Token values visible from the last element of `path`: <token> children of that element and of each
// ancestor, the nearest winning. Values given in `interfaceTokens` (for instance by the instance node of a
// nodegraph's nodedef) are used for names no element on the path declares.
std::map<std::string, std::string> visibleTokens(const ElementPath& path,
                                                 const std::map<std::string, std::string>& interfaceTokens = {});

// What the geometry and the host supply. Tokens with no value stay in the result as written (the
// specification asks that they be kept on export), and are listed in SubstitutionResult::unresolved.
struct SubstitutionContext {
    std::map<std::string, std::string> tokens;    // [name] -> value
    std::optional<int> udim;                       // <UDIM> -> "1001"...; see udimOfTile
    // <UVTILE> -> "u<first>_v<second>". The pair holds the Mudbox numbers themselves (1 + the integer part
    // of u and of v), so the tile at the origin is {1, 1} -> "u1_v1": the string is what the pair says,
    // with no offset hidden in the substitution.
    std::optional<std::pair<int, int>> uvTile;
    std::map<std::string, std::string> geometry;   // other <name> tokens
    std::optional<int> frame;                      // {frame}, {0Nframe}
    std::map<std::string, std::string> host;       // other {name} tokens
};

struct SubstitutionResult {
    std::string text;
    std::vector<std::string> unresolved;  // tokens left in place, as written: "[Image_Name]", "<UDIM>"
};

// The Mari UDIM number of the tile whose integer uv parts are (u, v): 1001 + u + 10 * v.
int udimOfTile(int u, int v);

// Replaces every token the context has a value for. Malformed brackets (an unclosed '[', an empty "[]")
// are text, not tokens. Each unresolved token is listed once, in order of first appearance.
SubstitutionResult substituteFilename(std::string_view filename, const SubstitutionContext& context);

// Whether a filename still holds a token of the given bracket kind.
bool hasGeometryToken(std::string_view filename);   // <...>
bool hasInterfaceToken(std::string_view filename);  // [...]
bool hasHostToken(std::string_view filename);       // {...}

// Whether a value names something other than a local file: a URI ("https://...", "cmsscheme:..."). A
// one-letter scheme is a drive letter on Windows only.
bool isUriReference(std::string_view filename);

// Whether a filename holds <UDIM> or <UVTILE>, and so names a set of tiles.
bool isTilePattern(std::string_view filename);

// The UDIM tiles mxkit reads, bakes and rasterises onto: u and v tiles 0 to 9, UDIMs 1001 to 1100. One range
// for tiled textures (existingTiles), bake tiles (bake/udims.h) and mesh tiles (mesh/uv_raster.h).
inline constexpr int kUdimTilesPerSide = 10;
inline constexpr int kFirstUdim = 1001, kLastUdim = 1000 + kUdimTilesPerSide * kUdimTilesPerSide;

// What names the tile of UDIM `udim` (1001 to 1100) in either spelling: <UDIM> as the number, <UVTILE> as
// u<u>_v<v> with the Mudbox numbers of the same tile. substituteFilename(pattern, tileSubstitution(n)) is
// the file of tile n.
SubstitutionContext tileSubstitution(int udim);

// The UDIM of the tile of `pattern` (holding <UDIM> or <UVTILE>) that `name` spells, when it spells one of
// the tiles above; nothing otherwise (another name, or a tile outside the range, such as u11_v1).
std::optional<int> tileNamed(std::string_view pattern, std::string_view name);

// One tile of a tiled filename that exists on disk.
struct FileTile {
    int udim = 1001;
    std::filesystem::path file;
};

// The tiles of a pattern with <UDIM> or <UVTILE> that exist as files, in UDIM order: UDIMs 1001 to 1100,
// u and v tiles 0 to 9, whose <UVTILE> names are u1_v1 to u10_v10 (the range the evaluator samples). The
// pattern is taken as spelled, so callers give it located (absolute): a relative one would be looked for
// in the working directory.
std::vector<FileTile> existingTiles(std::string_view pattern);

}  // namespace mxkit
