#pragma once
// Triangle meshes read from OBJ (tinyobjloader) and glTF/GLB (tinygltf) for baking onto their UV layout.
//
// Every reader produces the same Mesh: one flat vertex list (a vertex is a unique combination of the file's
// position, normal, uv and colour indices) and triangles indexing it, in object space. glTF node transforms
// of the default scene are applied, so a glTF mesh is in the space of its scene's root; an OBJ has none.
// Attributes the file lacks are generated: normals (area-weighted face normals per vertex) and tangents
// (tangents.cpp, the MikkTSpace way); a mesh without texture coordinates is refused.
//
// Limits (MeshLimits) keep a hostile or mistaken file from exhausting memory: by default 16 million
// triangles and 16 million vertices, about 1.6 GB of attributes at the most.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mxkit::mesh {

using Vec2 = std::array<float, 2>;
using Vec3 = std::array<float, 3>;
using Vec4 = std::array<float, 4>;

struct Mesh {
    std::vector<Vec3> positions;
    std::vector<Vec3> normals;             // unit length, one per vertex
    std::vector<Vec4> tangents;            // xyz unit, orthogonal to the normal; w = +1 or -1 (handedness)
    std::vector<std::vector<Vec2>> uvSets;  // uvSets[set][vertex]; OBJ has one set, glTF TEXCOORD_0..n
    std::vector<Vec4> colors;              // empty when the file has none (then white)
    std::vector<std::array<std::uint32_t, 3>> triangles;
    int uvSet = 0;                          // the set texture coordinates, tangents and baking use
    bool tangentsFromFile = false;
    bool normalsFromFile = false;

    const std::vector<Vec2>& uvs() const { return uvSets[static_cast<std::size_t>(uvSet)]; }
};

inline constexpr std::size_t kMaxTriangles = std::size_t(16) << 20;
inline constexpr std::size_t kMaxVertices = std::size_t(16) << 20;

struct MeshLimits {
    std::size_t maxTriangles = kMaxTriangles;
    std::size_t maxVertices = kMaxVertices;
};

struct MeshReadOptions {
    int uvSet = 0;
    // With udims off every uv must lie in the unit square (tile 1001).
    bool udims = true;
    MeshLimits limits;
};

struct MeshReadResult {
    std::optional<Mesh> mesh;
    std::string error;  // "file: message" when mesh is empty
};

// Reads an .obj, .gltf or .glb (by extension), fills in missing normals and tangents, and validates it
// (validateMesh). Any problem is an error naming the file and, where there is one, the triangle.
MeshReadResult readMesh(const std::filesystem::path& path, const MeshReadOptions& options = {});

// The checks readMesh applies, for meshes built in memory: at least one triangle, indices in range, finite
// attributes, no triangle of zero area in object space or in uv space, the limits, and with udims off every
// uv inside the unit square. Nothing when the mesh is fine, else the message.
std::optional<std::string> validateMesh(const Mesh& mesh, const MeshReadOptions& options = {});

// Per-vertex normals from the area-weighted normals of the triangles around each vertex.
void generateNormals(Mesh& mesh);

// Per-vertex tangents with handedness from the uv set mesh.uvSet (tangents.cpp). A vertex whose triangles
// disagree in handedness (a mirrored uv island meeting its original on a shared vertex) is split first: the
// corners of the handedness fewer of them have (the negative one on a tie) get a copy of the vertex, so each
// vertex has one frame. The vertex count can grow; triangles keep their number.
void generateTangents(Mesh& mesh);

// dP/du and dP/dv of one triangle in the uv set mesh.uvSet: how far its surface moves in object space per
// unit of u and of v (not normalised). False, and both zero, for a triangle of zero uv area.
bool uvDerivatives(const Mesh& mesh, std::uint32_t triangle, Vec3& dPdu, Vec3& dPdv);

// Completes a mesh a reader built (normals, tangents when absent) and validates it: the last step of every
// reader, and what tests that build meshes in memory call.
std::optional<std::string> finishMesh(Mesh& mesh, const MeshReadOptions& options);

}  // namespace mxkit::mesh
