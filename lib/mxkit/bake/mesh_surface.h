#pragma once
// The baker's side of a mesh bake (docs/mxbake.md, "Baking onto a mesh"): the surface point each texel of a
// UDIM tile's image shows (mesh/uv_raster.h), as the evaluator's sample points.

#include <cstddef>
#include <map>
#include <optional>

#include "mxkit/bake/tile_renderer.h"
#include "mxkit/eval/context.h"
#include "mxkit/mesh/uv_raster.h"

namespace mxkit::bake {

// The evaluation point of a surface sample in an image of width x height texels, on an object that
// `toWorld` places in the world (null: world space is object space; not owned).
eval::EvalPoint evalPointOf(const mesh::SurfaceSample& sample, int width, int height,
                            const eval::SpaceTransform* toWorld = nullptr);

// Covered and padding texels of `map` give their surface points; empty texels none. With several samples a
// texel takes those of its stratified sample points that lie on the mesh (mesh::surfaceSamples), or its
// one point of the map when none does (a padding texel). `derivatives` are the mesh's
// (mesh::triangleDerivatives). All four must outlive the render.
SurfacePoints meshSurface(const mesh::Mesh& mesh, const mesh::TriangleDerivatives& derivatives, const mesh::TexelMap& map,
                          const eval::SpaceTransform* toWorld = nullptr);

// How many bytes of texel maps a mesh bake keeps for reuse by default: 4 tiles at 2048 x 2048. Bounded well
// below the machine because a farm machine bakes several assets at once; beyond it a tile costs its
// rasterisation (~0.1 s of CPU at 2048 x 2048) once per output.
inline constexpr std::size_t kTexelMapBudget = std::size_t(256) << 20;

// What every output of a mesh bake shares: the triangles' derivatives, and each UDIM tile's texel map,
// rasterised when the tile's first output is baked and kept for its other outputs. Maps are kept while
// they fit in `budget` bytes (mesh::TexelMap::bytes); a tile that does not fit any more is rasterised again
// for each of its outputs, so memory stays bounded however many tiles the mesh covers.
class MeshBakeSurface {
public:
    // Tiles are rasterised on `threads` threads (mesh::rasterizeUv).
    MeshBakeSurface(const mesh::Mesh& mesh, int width, int height, int padding, const eval::SpaceTransform* toWorld = nullptr,
                    int threads = 1, std::size_t budget = kTexelMapBudget);

    // The tile's texel map; valid until the next call for another tile when it was not kept.
    const mesh::TexelMap& texels(const mesh::UdimTile& tile);
    // The points of the texels of `map` (a map texels() returned), valid as long as it is.
    SurfacePoints surface(const mesh::TexelMap& map) const;
    // How many times a tile was rasterised so far.
    int rasterizations() const { return rasterizations_; }

private:
    const mesh::Mesh& mesh_;
    mesh::TriangleDerivatives derivatives_;
    int width_, height_, padding_, threads_;
    const eval::SpaceTransform* toWorld_;
    std::size_t budget_, keptBytes_ = 0;
    std::map<int, mesh::TexelMap> kept_;  // by UDIM number
    std::optional<mesh::TexelMap> last_;  // the last tile that was not kept
    int rasterizations_ = 0;
};

}  // namespace mxkit::bake
