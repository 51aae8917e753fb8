#include "mxkit/bake/mesh_surface.h"

namespace mxkit::bake {

eval::EvalPoint evalPointOf(const mesh::SurfaceSample& sample, int width, int height) {
    eval::EvalPoint p;
    p.uv = sample.uv;
    p.position = sample.position;
    p.normal = sample.normal;
    p.tangent = sample.tangent;
    p.bitangent = sample.bitangent;
    p.geomcolor = sample.color;
    p.resolution = {width, height};
    p.footprint = true;  // texels of a grid in uv, as on the quad: texture lookups filter over one
    return p;
}

SurfacePoints meshSurface(const mesh::Mesh& mesh, const mesh::TexelMap& map) {
    return [&mesh, &map](int x, int y, eval::EvalPoint& point) {
        const std::size_t i = map.index(x, y);
        if (map.triangle[i] < 0) return false;
        point = evalPointOf(mesh::surfaceAt(mesh, static_cast<std::uint32_t>(map.triangle[i]), map.b1[i], map.b2[i]),
                            map.width, map.height);
        return true;
    };
}

}  // namespace mxkit::bake
