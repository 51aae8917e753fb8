#pragma once
// The baker's side of a mesh bake (docs/mxbake.md, "Baking onto a mesh"): the surface point each texel of a
// UDIM tile's image shows (mesh/uv_raster.h), as the evaluator's sample points.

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
// one point of the map when none does (a padding texel). All three must outlive the render.
SurfacePoints meshSurface(const mesh::Mesh& mesh, const mesh::TexelMap& map, const eval::SpaceTransform* toWorld = nullptr);

}  // namespace mxkit::bake
