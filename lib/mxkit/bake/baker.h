#pragma once
// Baking: materials, shader nodes, nodegraph outputs and nodes of a document rendered to texture images on
// the CPU, with a baked document that reads them back (docs/mxbake.md).
//
// A bake is planned before anything is written: every program is compiled first, names are checked for
// clashes, then the images are rendered tile by tile (tile_renderer.h), streamed to temporary files
// (image_writer.h) and renamed over their destinations together only when all of them succeeded
// (io/pending_files.h). A failed bake therefore leaves existing files untouched and no partial file behind.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mxkit/bake/image_writer.h"
#include "mxkit/bake/tile_renderer.h"
#include "mxkit/library/library.h"
#include "mxkit/mesh/mesh.h"
#include "mxkit/model/diagnostic.h"
#include "mxkit/model/document.h"
#include "mxkit/resolve/search_path.h"

namespace mxkit::bake {

struct BakeOptions {
    std::string element;             // material, shader node, "graph/out", node; empty: every material
    std::string elementOutput;       // the output of a multi-output node `element` (mxbake --node-output)
    std::filesystem::path output;    // the image file (one node or output) or the folder (materials)
    int width = 1024, height = 1024;
    std::optional<ImageFormat> format;  // none: from -o's extension for one image, else png
    std::optional<BitDepth> depth;      // none: the format's default
    std::optional<std::vector<int>> udims;  // none: auto (udims.h)
    BakeGeometry geometry = BakeGeometry::Quad;  // where the baked square lies in object space
    int samples = 1;                 // N x N stratified samples per texel
    int threads = 0;                 // 0: every core
    std::string nameTemplate;        // empty: defaultNameTemplate (naming.h)
    bool foldConstants = true;
    bool allowMissing = false;       // a texture that cannot be read bakes the node's default (a warning)
    int shardIndex = 0, shardCount = 1;  // bake only the images/tiles i with i % count == index
    const SearchPath* searchPath = nullptr;
    // A mesh to bake onto (mesh/mesh.h) instead of the unit plane: its UDIM tiles replace --udims auto,
    // and `padding` rings of texels around its uv islands are filled (mesh/uv_raster.h).
    const mesh::Mesh* mesh = nullptr;
    int padding = 4;
    // Coverage masks: per UDIM tile, an 8-bit single-channel image, 1 where a texel centre is covered by a
    // triangle (before padding), 0 elsewhere; all 1 on the flat quad. Named as an output "coverage" of the
    // baked document's stem (naming.h); png and tif only (an exact 8-bit image).
    bool coverageMask = false;
    // A PNG contact sheet of every image written (preview.h); empty: none. Written with the bake, or not at all.
    std::filesystem::path preview;
    // Where the baked object (the mesh, or the quad) lies in the world, for nodes that ask for world space
    // (eval/transform.h); null: world space is object space.
    const eval::SpaceTransform* toWorld = nullptr;
    // Called on the baking thread after every tile written.
    std::function<void(std::size_t tilesDone, std::size_t tilesTotal)> progress;
};

// One output of a bake: an image written, or an input folded to a constant.
struct BakedOutput {
    std::string material;  // the material (or shader, or the node for a single bake)
    std::string input;     // the shader input; empty for a single bake
    std::string type;
    bool folded = false;
    std::string value;                 // folded: the constant, as a MaterialX value string
    std::filesystem::path path;        // written image
    int width = 0, height = 0;
    int udim = 0;                      // 0 when not a UDIM bake
    std::string colorspace;            // tag of the image: srgb_texture, a linear space, or "" for data
    double seconds = 0.0;
    double coverage = 1.0;             // the fraction of the tile's texels whose centre a triangle covers
    std::vector<std::string> sharedBy; // the other inputs of the shader that read this image (same output)
};

struct BakeResult {
    enum class Status { Ok, Failed, Usage };
    Status status = Status::Ok;
    Diagnostics diagnostics;
    std::vector<BakedOutput> outputs;
    std::optional<std::filesystem::path> document;  // the baked document, for material bakes
    std::string udimSource;                         // where the UDIM list came from
    std::vector<BakedOutput> masks;                 // coverage masks written (BakeOptions::coverageMask), by tile
    std::optional<std::filesystem::path> preview;   // the contact sheet written (BakeOptions::preview)
    bool previewLabelled = false;                   // whether its pictures are labelled (a font was found)
    // The texture files that could not be read, each once, at the node that names it: errors unless
    // BakeOptions::allowMissing, then warnings (the evaluator's, as it gave them).
    Diagnostics missing;
};

// Largest image mxbake accepts: 65536 texels a side and 16 GiB of float pixel data (4 channels).
inline constexpr int kMaxImageSide = 65536;
inline constexpr std::uint64_t kMaxImageBytes = std::uint64_t(16) << 30;
// Nothing when width x height is acceptable; else the message, with the memory the image would need.
std::optional<std::string> checkImageSize(int width, int height);

// Checks the options that do not need the document (sizes, samples, shard, format/depth, template).
std::optional<std::string> checkBakeOptions(const BakeOptions& options);

// Bakes; `libraries` are the standard libraries the baked document may rely on.
BakeResult bake(const Document& document, const LibrarySet& libraries, const BakeOptions& options);

}  // namespace mxkit::bake
