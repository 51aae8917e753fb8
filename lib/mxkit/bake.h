#pragma once
// Baking through mxkit's public C++ API (docs/api.md), as mxbake bakes (docs/mxbake.md): `element` empty
// bakes every material of the document to images in the folder `output` with a baked document beside them;
// a node or "graph/out" bakes one image to the file `output`. Nothing is written unless everything succeeds.

#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mxkit/libraries.h"

namespace mxkit {

// mxbake's options, one for one (its flag in brackets); they are checked by the same function as mxbake's.
struct BakeSettings {
    std::string element;             // ELEMENT; empty: every material
    std::string nodeOutput;          // --node-output: the output of a multi-output node `element`
    int width = 1024, height = 1024; // --resolution, --size
    std::string format;              // --format: "png", "exr", "tif", "jpg"; empty: from the output's extension, else png
    std::string depth;               // --depth: "8", "16", "half", "float"; empty: 8, half for exr
    std::vector<int> udims;          // --udims: the tiles 1001, 1002, ...; empty: auto (docs/mxbake.md, "UDIMs")
    Geometry geometry = Geometry::BakeQuad;  // --geometry quad (default) or uv (Geometry::Plane)
    std::filesystem::path mesh;      // --mesh: bake onto this mesh's uv layout (.obj, .gltf, .glb); empty: the quad
    int uvSet = 0;                   // --uv-set
    int padding = 4;                 // --padding: texels around the mesh's uv islands
    // --transform: where the object lies in the world for world-space nodes, 16 numbers in MaterialX's
    // matrix44 order (docs/mxbake.md, "World space"); none: world space is object space.
    std::optional<std::array<double, 16>> transform;
    int samples = 1;                 // --samples: N x N per texel
    int threads = 0;                 // --threads; 0: every core
    std::string nameTemplate;        // --name: $MATERIAL $INPUT $UDIM $EXT; empty: the default
    bool foldConstants = true;       // --no-fold-constants clears it
    bool allowMissing = false;       // --allow-missing: an unreadable texture bakes its node's default (a warning)
    int shardIndex = 0, shardCount = 1;  // --shard I/N
    // Called on the baking thread after every tile written (mxbake's progress bar).
    std::function<void(std::size_t tilesDone, std::size_t tilesTotal)> progress;
};
struct BakedImage {
    std::string material;
    std::string input;  // the shader input; empty for a single bake
    std::string type;
    bool folded = false;  // folded to the constant `value` instead of an image
    std::string value;
    std::filesystem::path path;
    int width = 0, height = 0;
    int udim = 0;             // 0 when not a UDIM bake
    std::string colorspace;   // the image's: srgb_texture, a linear space, or "" for data
};
struct Baking {
    bool ok = false;
    Diagnostics diagnostics;
    std::vector<BakedImage> outputs;
    std::optional<std::filesystem::path> document;  // the baked document, for material bakes
};
MXKIT_API Baking bakeFile(const std::filesystem::path& file, const std::filesystem::path& output,
                          const BakeSettings& settings, const Libraries& libraries);

}  // namespace mxkit
