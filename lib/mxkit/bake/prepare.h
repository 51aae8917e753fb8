#pragma once
// A bake's options as they are given, mxbake's flags or the C++ facade's BakeSettings (mxkit/bake.h), checked
// and completed by one function: both ways in accept and refuse the same things with the same messages.

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "mxkit/bake/baker.h"
#include "mxkit/eval/kernel.h"
#include "mxkit/mesh/mesh.h"

namespace mxkit::bake {

struct BakeRequest {
    BakeOptions options;          // everything but what is named below
    std::string format, depth;    // "png", "exr", "tif", "jpg"; "8", "16", "half", "float"; empty: the defaults
    std::filesystem::path mesh;   // a mesh to bake onto (.obj, .gltf, .glb); empty: the quad
    int uvSet = 0;                // the mesh's uv set
    // --transform: where the object lies in the world, 16 numbers in MaterialX's matrix44 order
    // (eval/transform.h); none: world space is object space.
    std::optional<std::array<double, 16>> transform;
};

struct PreparedBake {
    BakeOptions options;               // checked (checkBakeOptions); options.mesh points at `mesh`
    std::unique_ptr<mesh::Mesh> mesh;  // the mesh read, when one was named
    std::unique_ptr<eval::SpaceTransform> toWorld;  // the transform made, when one was given; options.toWorld points at it
    std::optional<std::string> error;  // why the request is refused; then nothing else is set
};

// Parses the format and depth, checks the options (checkBakeOptions) and the transform, then reads the mesh, whose uvs must
// stay in tile 1001 unless the bake covers other tiles (BakeOptions::udims).
PreparedBake prepareBake(BakeRequest request);

}  // namespace mxkit::bake
