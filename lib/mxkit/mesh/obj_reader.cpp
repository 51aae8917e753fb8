// OBJ through tinyobjloader: polygons triangulated, one vertex per distinct (v, vt, vn) corner. OBJ's uv has
// v growing upwards, as MaterialX's texcoord does, so it is taken as it is.

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include <fstream>
#include <sstream>
#include <unordered_map>

#include "mxkit/mesh/readers.h"

namespace mxkit::mesh::detail {

namespace {

struct CornerKey {
    int v, vt, vn;
    bool operator==(const CornerKey& o) const { return v == o.v && vt == o.vt && vn == o.vn; }
};
struct CornerHash {
    std::size_t operator()(const CornerKey& k) const {
        std::size_t h = std::hash<int>()(k.v);
        h = h * 1000003u ^ std::hash<int>()(k.vt);
        return h * 1000003u ^ std::hash<int>()(k.vn);
    }
};

std::string oneLine(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    for (char& c : text)
        if (c == '\n') c = ';';
    return text;
}

}  // namespace

std::optional<std::string> readObj(const std::filesystem::path& path, const MeshLimits& limits, Mesh& mesh) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = true;
    // Parsed from memory with no material text: an `mtllib` line opens nothing (materials are the document's
    // business, not the mesh's; ParseFromFile would read the .mtl files beside the mesh).
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::string("cannot read OBJ: the file cannot be opened");
    std::ostringstream text;
    text << in.rdbuf();
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(text.str(), std::string(), config))
        return fmt::format("cannot read OBJ: {}", oneLine(reader.Error().empty() ? "unknown error" : reader.Error()));
    const tinyobj::attrib_t& attrib = reader.GetAttrib();

    std::size_t corners = 0;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) corners += shape.mesh.indices.size();
    if (corners / 3 > limits.maxTriangles)
        return fmt::format("the mesh has {} triangles, more than the limit of {}", corners / 3, limits.maxTriangles);
    if (attrib.texcoords.empty()) return std::string("the mesh has no texture coordinates (uv) to bake onto");

    bool fileNormals = !attrib.normals.empty();
    for (const tinyobj::shape_t& shape : reader.GetShapes())
        for (const tinyobj::index_t& index : shape.mesh.indices) {
            if (index.texcoord_index < 0)
                return fmt::format("shape '{}' has a face corner without texture coordinates", shape.name);
            if (index.normal_index < 0) fileNormals = false;
        }
    const bool colors = attrib.colors.size() == attrib.vertices.size() && !attrib.colors.empty();

    std::unordered_map<CornerKey, std::uint32_t, CornerHash> vertexOf;
    mesh.uvSets.assign(1, {});
    std::vector<Vec2>& uv = mesh.uvSets[0];
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const std::vector<tinyobj::index_t>& idx = shape.mesh.indices;
        for (std::size_t f = 0; f + 2 < idx.size(); f += 3) {
            std::array<std::uint32_t, 3> tri{};
            for (int c = 0; c < 3; ++c) {
                const tinyobj::index_t& i = idx[f + c];
                const CornerKey key{i.vertex_index, i.texcoord_index, fileNormals ? i.normal_index : -1};
                auto [it, fresh] = vertexOf.emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
                if (fresh) {
                    if (mesh.positions.size() >= limits.maxVertices)
                        return fmt::format("the mesh has more vertices than the limit of {}", limits.maxVertices);
                    // tinyobjloader only warns about a face index past the end of its list: check each.
                    if (key.v < 0 || static_cast<std::size_t>(key.v) >= attrib.vertices.size() / 3 || key.vt < 0 ||
                        static_cast<std::size_t>(key.vt) >= attrib.texcoords.size() / 2 ||
                        (fileNormals && (key.vn < 0 || static_cast<std::size_t>(key.vn) >= attrib.normals.size() / 3)) ||
                        (colors && static_cast<std::size_t>(key.v) >= attrib.colors.size() / 3))
                        return fmt::format("face {} names a vertex, uv or normal that the file does not have",
                                           mesh.triangles.size() + 1);
                    const std::size_t v = static_cast<std::size_t>(key.v), t = static_cast<std::size_t>(key.vt);
                    mesh.positions.push_back(
                        {attrib.vertices[3 * v], attrib.vertices[3 * v + 1], attrib.vertices[3 * v + 2]});
                    uv.push_back({attrib.texcoords[2 * t], attrib.texcoords[2 * t + 1]});
                    if (fileNormals) {
                        const std::size_t n = static_cast<std::size_t>(key.vn);
                        mesh.normals.push_back(
                            {attrib.normals[3 * n], attrib.normals[3 * n + 1], attrib.normals[3 * n + 2]});
                    }
                    if (colors)
                        mesh.colors.push_back(
                            {attrib.colors[3 * v], attrib.colors[3 * v + 1], attrib.colors[3 * v + 2], 1.0f});
                }
                tri[c] = it->second;
            }
            mesh.triangles.push_back(tri);
        }
    }
    mesh.normalsFromFile = fileNormals;
    return std::nullopt;
}

}  // namespace mxkit::mesh::detail
