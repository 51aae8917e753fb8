#pragma once
// The file readers behind readMesh: each fills positions, triangles, uv sets and whatever normals, tangents
// and colours the file has, and leaves completion and validation to finishMesh.

#include <filesystem>
#include <optional>
#include <string>

#include "mxkit/mesh/mesh.h"

namespace mxkit::mesh::detail {

// Nothing on success, else the message (without the file name, which readMesh adds).
std::optional<std::string> readObj(const std::filesystem::path& path, const MeshLimits& limits, Mesh& mesh);
std::optional<std::string> readGltf(const std::filesystem::path& path, const MeshLimits& limits, Mesh& mesh);

}  // namespace mxkit::mesh::detail
