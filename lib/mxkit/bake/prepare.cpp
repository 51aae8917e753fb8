#include "mxkit/bake/prepare.h"

#include <fmt/core.h>

#include "mxkit/bake/image_writer.h"
#include "mxkit/eval/transform.h"

namespace mxkit::bake {

PreparedBake prepareBake(BakeRequest request) {
    PreparedBake prepared;
    auto refuse = [&](std::string message) {
        prepared.error = std::move(message);
        return std::move(prepared);
    };
    BakeOptions& options = request.options;
    if (!request.format.empty()) {
        options.format = parseImageFormat(request.format);
        if (!options.format) return refuse(fmt::format("unknown --format '{}' (png, exr, tif, jpg)", request.format));
    }
    if (!request.depth.empty()) {
        options.depth = parseBitDepth(request.depth);
        if (!options.depth) return refuse(fmt::format("unknown --depth '{}' (8, 16, half, float)", request.depth));
    }
    if (auto problem = checkBakeOptions(options)) return refuse(*problem);
    options.toWorld = nullptr;
    if (request.transform) {
        eval::SpaceTransformResult made = eval::makeSpaceTransform(*request.transform);
        if (!made.transform) return refuse("--transform: " + made.error);
        prepared.toWorld = std::make_unique<eval::SpaceTransform>(*made.transform);
        options.toWorld = prepared.toWorld.get();
    }
    options.mesh = nullptr;
    if (!request.mesh.empty()) {
        if (request.uvSet < 0) return refuse(fmt::format("--uv-set {} is negative", request.uvSet));
        mesh::MeshReadOptions meshOptions;
        meshOptions.uvSet = request.uvSet;
        meshOptions.udims = !options.udims || options.udims->size() > 1 || options.udims->front() != 1001;
        mesh::MeshReadResult read = mesh::readMesh(request.mesh, meshOptions);
        if (!read.mesh) return refuse(read.error);
        prepared.mesh = std::make_unique<mesh::Mesh>(std::move(*read.mesh));
        options.mesh = prepared.mesh.get();
    }
    prepared.options = std::move(options);
    return prepared;
}

}  // namespace mxkit::bake
