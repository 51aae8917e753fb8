#include "mxkit/mesh/mesh.h"

#include <cmath>
#include <fmt/format.h>

#include "mxkit/mesh/readers.h"
#include "mxkit/mesh/vec.h"

namespace mxkit::mesh {

namespace {

std::string lowerExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

template <std::size_t N>
bool finite(const std::array<float, N>& v) {
    for (float x : v)
        if (!std::isfinite(x)) return false;
    return true;
}

template <std::size_t N>
std::optional<std::string> firstNonFinite(const std::vector<std::array<float, N>>& values, const char* what) {
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!finite(values[i])) return fmt::format("vertex {} has a non-finite {}", i, what);
    return std::nullopt;
}

// Twice the area of a triangle is tiny against its edges: the relative threshold catches slivers whose
// normal or uv derivatives would be noise, whatever the mesh's scale.
constexpr double kDegenerate = 1e-12;

// Structure, limits, finiteness, degeneracy and the uv range: everything that does not need normals.
std::optional<std::string> checkShape(const Mesh& mesh, const MeshReadOptions& options) {
    if (mesh.triangles.empty()) return std::string("the mesh has no triangles");
    if (mesh.triangles.size() > options.limits.maxTriangles)
        return fmt::format("the mesh has {} triangles, more than the limit of {}", mesh.triangles.size(),
                           options.limits.maxTriangles);
    const std::size_t n = mesh.positions.size();
    if (n > options.limits.maxVertices)
        return fmt::format("the mesh has {} vertices, more than the limit of {}", n, options.limits.maxVertices);
    if (mesh.uvSets.empty()) return std::string("the mesh has no texture coordinates (uv) to bake onto");
    if (mesh.uvSet < 0 || static_cast<std::size_t>(mesh.uvSet) >= mesh.uvSets.size())
        return fmt::format("uv set {} does not exist: the mesh has {} (0..{})", mesh.uvSet, mesh.uvSets.size(),
                           mesh.uvSets.size() - 1);
    for (const auto& set : mesh.uvSets)
        if (set.size() != n) return std::string("a uv set does not have one uv per vertex");
    if (!mesh.normals.empty() && mesh.normals.size() != n) return std::string("normals do not match the vertices");
    if (!mesh.tangents.empty() && mesh.tangents.size() != n) return std::string("tangents do not match the vertices");
    if (!mesh.colors.empty() && mesh.colors.size() != n) return std::string("colours do not match the vertices");
    if (auto e = firstNonFinite(mesh.positions, "position")) return e;
    if (auto e = firstNonFinite(mesh.uvs(), "uv")) return e;
    if (auto e = firstNonFinite(mesh.normals, "normal")) return e;
    if (auto e = firstNonFinite(mesh.tangents, "tangent")) return e;
    if (auto e = firstNonFinite(mesh.colors, "colour")) return e;
    const std::vector<Vec2>& uv = mesh.uvs();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        for (std::uint32_t i : tri)
            if (i >= n) return fmt::format("triangle {} refers to vertex {}, beyond the {} vertices", t, i, n);
        const Vec3 e1 = sub(mesh.positions[tri[1]], mesh.positions[tri[0]]);
        const Vec3 e2 = sub(mesh.positions[tri[2]], mesh.positions[tri[0]]);
        const double area = length(cross(e1, e2));
        if (!(area > kDegenerate * std::max(dot(e1, e1), dot(e2, e2))))
            return fmt::format("triangle {} is degenerate (zero area in object space)", t);
        const double du1 = uv[tri[1]][0] - uv[tri[0]][0], dv1 = uv[tri[1]][1] - uv[tri[0]][1];
        const double du2 = uv[tri[2]][0] - uv[tri[0]][0], dv2 = uv[tri[2]][1] - uv[tri[0]][1];
        const double uvArea = std::abs(du1 * dv2 - du2 * dv1);
        if (!(uvArea > kDegenerate * std::max(du1 * du1 + dv1 * dv1, du2 * du2 + dv2 * dv2)))
            return fmt::format("triangle {} is degenerate in uv space (zero uv area): it cannot be baked", t);
        if (!options.udims)
            for (std::uint32_t i : tri)
                if (uv[i][0] < 0.0f || uv[i][0] > 1.0f || uv[i][1] < 0.0f || uv[i][1] > 1.0f)
                    return fmt::format("triangle {} has uv ({}, {}) outside the unit square, and UDIMs are off", t,
                                       uv[i][0], uv[i][1]);
    }
    return std::nullopt;
}

}  // namespace

std::optional<std::string> validateMesh(const Mesh& mesh, const MeshReadOptions& options) {
    if (auto e = checkShape(mesh, options)) return e;
    if (mesh.normals.size() != mesh.positions.size()) return std::string("the mesh has no normals");
    if (mesh.tangents.size() != mesh.positions.size()) return std::string("the mesh has no tangents");
    return std::nullopt;
}

void generateNormals(Mesh& mesh) {
    std::vector<Vec3> sum(mesh.positions.size(), Vec3{0.0f, 0.0f, 0.0f});
    for (const auto& tri : mesh.triangles) {
        // The cross product's length is twice the area: summing it unnormalised weights by area.
        const Vec3 n = cross(sub(mesh.positions[tri[1]], mesh.positions[tri[0]]),
                             sub(mesh.positions[tri[2]], mesh.positions[tri[0]]));
        for (std::uint32_t i : tri) sum[i] = add(sum[i], n);
    }
    mesh.normals.resize(sum.size());
    for (std::size_t i = 0; i < sum.size(); ++i) mesh.normals[i] = normalizeOr(sum[i], Vec3{0.0f, 0.0f, 1.0f});
    mesh.normalsFromFile = false;
}

std::optional<std::string> finishMesh(Mesh& mesh, const MeshReadOptions& options) {
    if (mesh.uvSets.size() > 0) mesh.uvSet = options.uvSet;
    if (auto e = checkShape(mesh, options)) return e;
    if (mesh.normals.empty()) generateNormals(mesh);
    for (Vec3& n : mesh.normals) n = normalizeOr(n, Vec3{0.0f, 0.0f, 1.0f});
    // Tangents in the file belong to its first uv set (glTF's rule); another set needs its own.
    if (mesh.tangents.empty() || mesh.uvSet != 0) generateTangents(mesh);
    return validateMesh(mesh, options);
}

MeshReadResult readMesh(const std::filesystem::path& path, const MeshReadOptions& options) {
    MeshReadResult result;
    const std::string ext = lowerExtension(path);
    Mesh mesh;
    std::optional<std::string> error;
    if (ext == ".obj")
        error = detail::readObj(path, options.limits, mesh);
    else if (ext == ".gltf" || ext == ".glb")
        error = detail::readGltf(path, options.limits, mesh);
    else
        error = fmt::format("unknown mesh format '{}' (expected .obj, .gltf or .glb)", ext);
    if (!error) error = finishMesh(mesh, options);
    if (error) {
        result.error = path.string() + ": " + *error;
        return result;
    }
    result.mesh = std::move(mesh);
    return result;
}

}  // namespace mxkit::mesh
