// Tangent frames generated the MikkTSpace way: each triangle's tangent and bitangent are the object-space
// directions in which u and v grow (solved from its edges and uv deltas); every corner adds them to its
// vertex weighted by the corner's angle, so a vertex's frame does not depend on how a face was split into
// triangles; the sum is made orthogonal to the vertex normal (Gram-Schmidt) and unit, and the sign w records
// whether (normal, tangent, bitangent) is right-handed (+1) or mirrored (-1). A renderer rebuilds the
// bitangent as w * cross(normal, tangent), which is how uv_raster.cpp interpolates it.
//
// Like MikkTSpace, a vertex whose corners disagree in handedness is split first (splitMirroredCorners), so a
// mirrored uv island sharing a vertex with its original gets its own mirrored frame instead of an average
// of the two, which would be degenerate. The readers already give every distinct (position, normal, uv) its
// own vertex; this catches the shared vertices where the uvs meet on the mirror line.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "mxkit/mesh/mesh.h"
#include "mxkit/mesh/vec.h"

namespace mxkit::mesh {

namespace {

float cornerAngle(const Vec3& a, const Vec3& b) {
    const float la = length(a), lb = length(b);
    if (la <= 0.0f || lb <= 0.0f) return 0.0f;
    return std::acos(std::clamp(dot(a, b) / (la * lb), -1.0f, 1.0f));
}

// Whether a triangle with derivatives (t, b) is mirrored at its corner on `vertex`: (N, T, B) left-handed.
bool mirroredAt(const Mesh& mesh, std::uint32_t vertex, const Vec3& t, const Vec3& b) {
    return dot(cross(mesh.normals[vertex], t), b) < 0.0f;
}

// Appends a copy of vertex `from`, every attribute.
void copyVertex(Mesh& mesh, std::uint32_t from) {
    auto append = [from](auto& values) {
        if (values.empty()) return;
        const auto value = values[from];  // a copy: push_back may reallocate
        values.push_back(value);
    };
    append(mesh.positions);
    append(mesh.normals);
    for (auto& set : mesh.uvSets) append(set);
    append(mesh.colors);
    append(mesh.tangents);
}

void splitMirroredCorners(Mesh& mesh) {
    const std::size_t n = mesh.positions.size();
    // Corners per vertex of each handedness, then which handedness moves to a copy.
    std::vector<std::uint32_t> plain(n, 0), mirrored(n, 0);
    std::vector<std::uint8_t> cornerMirrored(mesh.triangles.size() * 3, 0);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        Vec3 du, dv;
        if (!uvDerivatives(mesh, static_cast<std::uint32_t>(t), du, dv)) continue;
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t v = mesh.triangles[t][c];
            const bool m = mirroredAt(mesh, v, du, dv);
            cornerMirrored[t * 3 + c] = m;
            ++(m ? mirrored : plain)[v];
        }
    }
    std::vector<std::uint32_t> copyOf(n, UINT32_MAX);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t v = mesh.triangles[t][c];
            if (plain[v] == 0 || mirrored[v] == 0) continue;
            const bool movesMirrored = mirrored[v] <= plain[v];
            if (static_cast<bool>(cornerMirrored[t * 3 + c]) != movesMirrored) continue;
            if (copyOf[v] == UINT32_MAX) {
                copyOf[v] = static_cast<std::uint32_t>(mesh.positions.size());
                copyVertex(mesh, v);
            }
            mesh.triangles[t][c] = copyOf[v];
        }
}

}  // namespace

bool uvDerivatives(const Mesh& mesh, std::uint32_t triangle, Vec3& dPdu, Vec3& dPdv) {
    const auto& tri = mesh.triangles[triangle];
    const std::vector<Vec2>& uv = mesh.uvs();
    const Vec3 e1 = sub(mesh.positions[tri[1]], mesh.positions[tri[0]]);
    const Vec3 e2 = sub(mesh.positions[tri[2]], mesh.positions[tri[0]]);
    const float du1 = uv[tri[1]][0] - uv[tri[0]][0], dv1 = uv[tri[1]][1] - uv[tri[0]][1];
    const float du2 = uv[tri[2]][0] - uv[tri[0]][0], dv2 = uv[tri[2]][1] - uv[tri[0]][1];
    const float det = du1 * dv2 - du2 * dv1;
    if (det == 0.0f) {  // validateMesh refuses these; nothing to learn from them anyway
        dPdu = dPdv = Vec3{0.0f, 0.0f, 0.0f};
        return false;
    }
    const float r = 1.0f / det;
    // e1 = du1 T + dv1 B, e2 = du2 T + dv2 B solved for T = dP/du and B = dP/dv.
    dPdu = scale(sub(scale(e1, dv2), scale(e2, dv1)), r);
    dPdv = scale(sub(scale(e2, du1), scale(e1, du2)), r);
    return true;
}

void generateTangents(Mesh& mesh) {
    splitMirroredCorners(mesh);
    const std::size_t n = mesh.positions.size();
    std::vector<Vec3> tsum(n, Vec3{0.0f, 0.0f, 0.0f}), bsum(n, Vec3{0.0f, 0.0f, 0.0f});
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
        const auto& tri = mesh.triangles[k];
        Vec3 t, b;
        if (!uvDerivatives(mesh, static_cast<std::uint32_t>(k), t, b)) continue;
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
