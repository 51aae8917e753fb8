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

SurfacePoints meshSurface(const mesh::Mesh& mesh, const mesh::TexelMap& map, const eval::SpaceTransform* toWorld) {
    return [&mesh, &map, toWorld](int x, int y, int samples, eval::EvalPoint* points) {
        const std::size_t i = map.index(x, y);
        if (map.triangle[i] < 0) return 0;
        auto pointAt = [&](std::uint32_t triangle, float b1, float b2) {
            return evalPointOf(mesh::surfaceAt(mesh, triangle, b1, b2), map.width, map.height, toWorld);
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

}  // namespace mxkit::bake
