#pragma once
// Rasterising a mesh in uv space: which texel of a UDIM tile's image shows which point of which triangle.
//
// Coverage is by texel centre: texel (x, y) of a W x H image over tile (U, V) has its centre at
// u = U + (x + 0.5) / W, v = V + 1 - (y + 0.5) / H (tile_renderer.h's samplePoint), and belongs to the
// triangle whose uv footprint contains that centre. Vertices are snapped to 1/256 of a texel and the edge
// tests are exact integer arithmetic, so the answer never depends on rounding: a centre exactly on an edge
// shared by two triangles goes to exactly one of them (the top-left rule: it belongs to the triangle for
// which the edge is a top or a left edge), and where triangles overlap in uv (stacked or mirrored islands)
// the lowest-numbered triangle wins.
//
// Centre coverage alone leaves the texels an island's edge only grazes without a value, and a filtered or
// mip-mapped lookup would blend them in. Padding fills them: `padding` rings of texels around every island
// take the surface point nearest to their centre on a neighbouring texel's triangle (its barycentrics
// clamped onto the triangle), so each ring continues the island's edge values outwards. With padding >= 1
// every texel a triangle touches at all has a value: coverage plus padding is conservative.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mxkit/mesh/mesh.h"

namespace mxkit::mesh {

inline constexpr int kDefaultPadding = 4;

struct UdimTile {
    int u = 0, v = 0;  // the tile's integer uv offset
    int number() const { return 1001 + u + 10 * v; }
    bool operator<(const UdimTile& o) const { return number() < o.number(); }
    bool operator==(const UdimTile& o) const { return u == o.u && v == o.v; }
};

struct TileListResult {
    std::vector<UdimTile> tiles;  // ascending by UDIM number
    std::string error;            // when the uvs leave the UDIM range 1001..1100 (resolve/filename.h)
};

// The UDIM tiles the mesh's triangles cover: every unit square a triangle's uv bounds overlap with
// non-zero area (a triangle ending exactly on u = 1 does not reach tile 1002).
TileListResult meshTiles(const Mesh& mesh);

enum class TexelState : std::uint8_t { Empty = 0, Covered = 1, Padding = 2 };

// For every texel of one tile's image: its triangle (-1 when empty) and barycentric weights of the
// triangle's second and third vertex (the first weighs 1 - b1 - b2). Row-major, y = 0 the top row.
struct TexelMap {
    int width = 0, height = 0;
    UdimTile tile;
    std::vector<std::int32_t> triangle;
    std::vector<float> b1, b2;
    std::vector<TexelState> state;

    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
    std::size_t count(TexelState s) const;
    // The memory the map holds: 13 bytes a texel.
    std::size_t bytes() const;
};

// On `threads` threads, each rasterising a band of rows (the map is the same for any number).
TexelMap rasterizeUv(const Mesh& mesh, const UdimTile& tile, int width, int height, int padding = kDefaultPadding,
                     int threads = 1);

// The mesh's surface at a point of a triangle, in object space: position, unit normal, the unit tangent made
// orthogonal to that normal, the bitangent w * cross(normal, tangent), uv (of mesh.uvSet), colour, and the
// triangle's dP/du and dP/dv (uvDerivatives: constant over a triangle, as a GPU's derivatives of an
// interpolated position are).
struct SurfaceSample {
    Vec3 position, normal, tangent, bitangent;
    Vec3 dPdu, dPdv;
    Vec2 uv;
    Vec4 color;
};

SurfaceSample surfaceAt(const Mesh& mesh, std::uint32_t triangle, float b1, float b2);

// Every triangle's dP/du and dP/dv (uvDerivatives), worked out once for the many texels a triangle covers.
struct TriangleDerivatives {
    std::vector<Vec3> dPdu, dPdv;
};
TriangleDerivatives triangleDerivatives(const Mesh& mesh);

// surfaceAt with the triangle's derivatives taken from `derivatives` (of the same mesh): the same sample.
SurfaceSample surfaceAt(const Mesh& mesh, const TriangleDerivatives& derivatives, std::uint32_t triangle, float b1, float b2);

// A point of a triangle: its barycentric weights of the second and third vertex, as in a TexelMap.
struct SurfaceRef {
    std::uint32_t triangle = 0;
    float b1 = 0.0f, b2 = 0.0f;
};

// Supersampling texel (x, y) of `map`: its n x n stratified sample points (cell centres, u = U + (x + (sx +
// 0.5) / n) / W, as the flat quad's --samples) that lie on the mesh, each on the lowest-numbered triangle
// containing it among the triangles of the texel and its 8 neighbours in the map. Samples off the mesh are
// left out; `out` is cleared first. A triangle too small to reach any of those texel centres (or padding)
// is not seen.
void surfaceSamples(const Mesh& mesh, const TexelMap& map, int x, int y, int n, std::vector<SurfaceRef>& out);

}  // namespace mxkit::mesh
