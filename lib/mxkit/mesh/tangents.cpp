// Tangent frames generated the MikkTSpace way: each triangle's tangent and bitangent are the object-space
// directions in which u and v grow (solved from its edges and uv deltas); every corner adds them to its
// vertex weighted by the corner's angle, so a vertex's frame does not depend on how a face was split into
// triangles; the sum is made orthogonal to the vertex normal (Gram-Schmidt) and unit, and the sign w records
// whether (normal, tangent, bitangent) is right-handed (+1) or mirrored (-1). A renderer rebuilds the
// bitangent as w * cross(normal, tangent), which is how uv_raster.cpp interpolates it.
//
// Unlike MikkTSpace this does not split a vertex whose corners disagree in handedness; the readers already
// give every distinct (position, normal, uv) its own vertex, which separates mirrored uv islands.

#include <algorithm>
#include <cmath>

#include "mxkit/mesh/mesh.h"
#include "mxkit/mesh/vec.h"

namespace mxkit::mesh {

namespace {

float cornerAngle(const Vec3& a, const Vec3& b) {
    const float la = length(a), lb = length(b);
    if (la <= 0.0f || lb <= 0.0f) return 0.0f;
    return std::acos(std::clamp(dot(a, b) / (la * lb), -1.0f, 1.0f));
}

}  // namespace

void generateTangents(Mesh& mesh) {
    const std::size_t n = mesh.positions.size();
    const std::vector<Vec2>& uv = mesh.uvs();
    std::vector<Vec3> tsum(n, Vec3{0.0f, 0.0f, 0.0f}), bsum(n, Vec3{0.0f, 0.0f, 0.0f});
    for (const auto& tri : mesh.triangles) {
        const Vec3 e1 = sub(mesh.positions[tri[1]], mesh.positions[tri[0]]);
        const Vec3 e2 = sub(mesh.positions[tri[2]], mesh.positions[tri[0]]);
        const float du1 = uv[tri[1]][0] - uv[tri[0]][0], dv1 = uv[tri[1]][1] - uv[tri[0]][1];
        const float du2 = uv[tri[2]][0] - uv[tri[0]][0], dv2 = uv[tri[2]][1] - uv[tri[0]][1];
        const float det = du1 * dv2 - du2 * dv1;
        if (det == 0.0f) continue;  // validateMesh refuses these; nothing to learn from them anyway
        const float r = 1.0f / det;
        // dP/du and dP/dv: e1 = du1 T + dv1 B, e2 = du2 T + dv2 B solved for T and B.
        const Vec3 t = scale(sub(scale(e1, dv2), scale(e2, dv1)), r);
        const Vec3 b = scale(sub(scale(e2, du1), scale(e1, du2)), r);
        const Vec3 tn = normalizeOr(t, Vec3{0.0f, 0.0f, 0.0f}), bn = normalizeOr(b, Vec3{0.0f, 0.0f, 0.0f});
        for (int c = 0; c < 3; ++c) {
            const Vec3& p = mesh.positions[tri[c]];
            const float w = cornerAngle(sub(mesh.positions[tri[(c + 1) % 3]], p),
                                        sub(mesh.positions[tri[(c + 2) % 3]], p));
            tsum[tri[c]] = add(tsum[tri[c]], scale(tn, w));
            bsum[tri[c]] = add(bsum[tri[c]], scale(bn, w));
        }
    }
    mesh.tangents.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& nrm = mesh.normals[i];
        Vec3 t = sub(tsum[i], scale(nrm, dot(nrm, tsum[i])));
        // A tangent parallel to the normal (or none at all): fall back on the bitangent's cue, then any.
        if (length(t) <= 1e-12f) t = cross(bsum[i], nrm);
        t = length(t) > 1e-12f ? normalizeOr(t, anyOrthogonal(nrm)) : anyOrthogonal(nrm);
        const float w = dot(cross(nrm, t), bsum[i]) < 0.0f ? -1.0f : 1.0f;
        mesh.tangents[i] = Vec4{t[0], t[1], t[2], w};
    }
    mesh.tangentsFromFile = false;
}

}  // namespace mxkit::mesh
