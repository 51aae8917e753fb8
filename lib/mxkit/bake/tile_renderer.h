#pragma once
// Rendering one program output over a texture image, tile by tile, on several threads.
//
// The image is cut into square tiles (64x64 by default) handed out in row-major order from a shared work
// queue; each thread owns its own eval::Runtime. Finished tiles are given to a sink in tile order, on the
// calling thread, so a writer can stream them to a file. At most `window` tiles are in flight (computed but
// not yet consumed), which bounds the memory whatever the image size.
//
// Determinism: every texel is computed from its own sample points, and the points of a tile are grouped
// into batches in a fixed order, so the values do not depend on which thread computed a tile or when.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mxkit/eval/context.h"
#include "mxkit/eval/program.h"

namespace mxkit::bake {

inline constexpr int kDefaultTileSize = 64;

struct TileGrid {
    int width = 0, height = 0;
    int tileSize = kDefaultTileSize;

    int columns() const { return (width + tileSize - 1) / tileSize; }
    int rows() const { return (height + tileSize - 1) / tileSize; }
    int count() const { return columns() * rows(); }
};

// One rendered tile: tileSize x tileSize texels, `components` interleaved floats each (texels beyond the
// image's right or bottom edge hold zeros), so tiled writers get the full tile they expect.
struct Tile {
    int index = 0;
    int x = 0, y = 0;          // top-left texel in the image; y = 0 is the top scanline
    int width = 0, height = 0;  // the part inside the image
    int components = 0;
    std::vector<float> texels;
    // The texels as an integer-depth file's codes, laid out as `texels` (ImageWriter::encode makes them on
    // the rendering thread): a byte each for 8 bits, a native-order uint16 (two bytes) for 16.
    std::vector<std::uint8_t> codes;
};

// The surface a bake samples. Both are the plane z = 0 with normal +Z, tangent +X, bitangent +Y over the
// texture's uv square; they differ in where that square lies in object space.
enum class BakeGeometry {
    Quad,  // MaterialX's TextureBaker: position (2u - 1, 2v - 1, 0), the [-1, 1] square (u, v within the tile)
    Uv,    // position (u, v, 0), the UDIM tile's offset included (mxeval's default point)
};

// A surface sampled instead of the unit plane (a mesh bake, mesh_surface.h): fills `points` with the sample
// points of texel (x, y), at most samples x samples of them, and returns how many; the texel is their mean.
// 0 when the texel shows nothing (it is not evaluated and stays zero).
using SurfacePoints = std::function<int(int x, int y, int samples, eval::EvalPoint* points)>;

struct RenderRequest {
    const eval::Program* program = nullptr;
    std::size_t output = 0;      // which program output
    TileGrid grid;
    int udimU = 0, udimV = 0;    // the UDIM tile's integer uv offset (tile 1001: 0, 0)
    BakeGeometry geometry = BakeGeometry::Quad;
    int samples = 1;             // samples x samples stratified sample points per texel, averaged
    int threads = 1;
    int window = 0;              // tiles in flight; 0: 4 per thread
    SurfacePoints surface;       // empty: the unit plane
    // Runs on the thread that rendered a tile, before the tile reaches the sink: work on a tile that needs
    // no order (a writer's encoding, ImageWriter::encode), so that it is shared by the threads rather than
    // done by the one feeding the file.
    std::function<void(Tile& tile)> finishTile;
    const eval::SpaceTransform* toWorld = nullptr;  // the object's placement (--transform); null: world = object
    // The output is a world-space normal (a shader's normal input): each sample is stored in its point's
    // tangent frame (eval::tangentSpaceLanes), what a normalmap node decodes on the same surface.
    bool tangentSpaceNormal = false;
};

// Gives `tile` (its index set) its place and size in `grid`, and `components` zero floats per texel of the
// full tile: what a tile sink expects, for writers that fill tiles themselves.
void placeTile(const TileGrid& grid, Tile& tile, int components);

// Receives tiles in index order; returns false to stop the render (a write failed).
using TileSink = std::function<bool(const Tile& tile)>;

// The uv of sample (sx, sy) of texel (x, y) for a `samples`-per-side stratification. With one sample this
// is the texel centre: u = (x + 0.5) / W, v = 1 - (y + 0.5) / H, plus the UDIM tile's offset.
void samplePoint(const RenderRequest& request, int x, int y, int sx, int sy, float& u, float& v);

// The object-space position of texture coordinate (u, v) on `geometry`, for the tile at (udimU, udimV).
std::array<float, 3> bakePosition(BakeGeometry geometry, float u, float v, int udimU, int udimV);
// How far bakePosition moves per unit of u along +X and of v along +Y (EvalPoint/GeometryBatch::dPdu, dPdv).
float bakePositionPerUv(BakeGeometry geometry);

// The evaluation point texel (x, y) of the request's grid is baked at (its centre): uv, position, the position
// step, the grid as resolution and the texel footprint. Evaluating it on its own gives the baked texel.
eval::EvalPoint texelPoint(const RenderRequest& request, int x, int y);

// Renders every tile; false when the sink stopped it.
bool renderTiles(const RenderRequest& request, const TileSink& sink);

}  // namespace mxkit::bake
