#include "mxkit/bake/mesh_surface.h"

#include <vector>

namespace mxkit::bake {

eval::EvalPoint evalPointOf(const mesh::SurfaceSample& sample, int width, int height, const eval::SpaceTransform* toWorld) {
    eval::EvalPoint p;
    p.uv = sample.uv;
    p.position = sample.position;
    p.normal = sample.normal;
    p.tangent = sample.tangent;
    p.bitangent = sample.bitangent;
    p.dPdu = sample.dPdu;
    p.dPdv = sample.dPdv;
    p.geomcolor = sample.color;
    p.resolution = {width, height};
    p.footprint = true;  // texels of a grid in uv, as on the quad: texture lookups filter over one
    p.toWorld = toWorld;
    return p;
}

SurfacePoints meshSurface(const mesh::Mesh& mesh, const mesh::TriangleDerivatives& derivatives, const mesh::TexelMap& map,
                          const eval::SpaceTransform* toWorld) {
    return [&mesh, &derivatives, &map, toWorld](int x, int y, int samples, eval::EvalPoint* points) {
        const std::size_t i = map.index(x, y);
        if (map.triangle[i] < 0) return 0;
        auto pointAt = [&](std::uint32_t triangle, float b1, float b2) {
            return evalPointOf(mesh::surfaceAt(mesh, derivatives, triangle, b1, b2), map.width, map.height, toWorld);
        };
        if (samples > 1) {
            thread_local std::vector<mesh::SurfaceRef> refs;
            mesh::surfaceSamples(mesh, map, x, y, samples, refs);
            for (std::size_t k = 0; k < refs.size(); ++k) {
                points[k] = pointAt(refs[k].triangle, refs[k].b1, refs[k].b2);
                // As on the quad: a sample stands for its cell, a texel of a grid `samples` times as fine.
                points[k].resolution = {map.width * samples, map.height * samples};
            }
            if (!refs.empty()) return static_cast<int>(refs.size());
        }
        points[0] = pointAt(static_cast<std::uint32_t>(map.triangle[i]), map.b1[i], map.b2[i]);
        return 1;
    };
}

MeshBakeSurface::MeshBakeSurface(const mesh::Mesh& mesh, int width, int height, int padding, const eval::SpaceTransform* toWorld,
                                 int threads, std::size_t budget)
    : mesh_(mesh), derivatives_(mesh::triangleDerivatives(mesh)), width_(width), height_(height), padding_(padding),
      threads_(threads), toWorld_(toWorld), budget_(budget) {}

const mesh::TexelMap& MeshBakeSurface::texels(const mesh::UdimTile& tile) {
    if (auto it = kept_.find(tile.number()); it != kept_.end()) return it->second;
    if (last_ && last_->tile == tile) return *last_;
    last_.reset();  // before the new map is made: one map beyond the kept ones at a time
    mesh::TexelMap map = mesh::rasterizeUv(mesh_, tile, width_, height_, padding_, threads_);
    ++rasterizations_;
    if (keptBytes_ + map.bytes() <= budget_) {
        keptBytes_ += map.bytes();
        return kept_.emplace(tile.number(), std::move(map)).first->second;
    }
    // Kept maps stay (with outputs baked tile after tile of each output, the first tiles keep hitting);
    // this one lives until the next tile that is not kept.
    last_ = std::move(map);
    return *last_;
}

SurfacePoints MeshBakeSurface::surface(const mesh::TexelMap& map) const { return meshSurface(mesh_, derivatives_, map, toWorld_); }

}  // namespace mxkit::bake
