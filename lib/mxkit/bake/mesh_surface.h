#pragma once
// The baker's side of a mesh bake (docs/mxbake.md, "Baking onto a mesh"): the surface point each texel of a
// UDIM tile's image shows (mesh/uv_raster.h), as the evaluator's sample points.

#include "mxkit/bake/tile_renderer.h"
#include "mxkit/eval/context.h"
#include "mxkit/mesh/uv_raster.h"

namespace mxkit::bake {

// The evaluation point of a surface sample in an image of width x height texels.
eval::EvalPoint evalPointOf(const mesh::SurfaceSample& sample, int width, int height);

// Covered and padding texels of `map` give their surface points; empty texels none. Both must outlive the
// render.
SurfacePoints meshSurface(const mesh::Mesh& mesh, const mesh::TexelMap& map);

}  // namespace mxkit::bake
