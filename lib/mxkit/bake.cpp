#include "mxkit/bake.h"

#include "mxkit/api_error.h"
#include "mxkit/bake/prepare.h"
#include "mxkit/resolve/loader.h"

namespace mxkit {

Baking bakeFile(const std::filesystem::path& file, const std::filesystem::path& output, const BakeSettings& settings,
                const Libraries& libraries) {
    Baking result;
    bake::BakeRequest request;
    bake::BakeOptions& options = request.options;
    options.element = settings.element;
    options.elementOutput = settings.nodeOutput;
    options.output = output;
    options.width = settings.width;
    options.height = settings.height;
    if (!settings.udims.empty()) options.udims = settings.udims;
    options.geometry = settings.geometry == Geometry::Plane ? bake::BakeGeometry::Uv : bake::BakeGeometry::Quad;
    options.padding = settings.padding;
    options.samples = settings.samples;
    options.threads = settings.threads;
    options.nameTemplate = settings.nameTemplate;
    options.foldConstants = settings.foldConstants;
    options.allowMissing = settings.allowMissing;
    options.shardIndex = settings.shardIndex;
    options.shardCount = settings.shardCount;
    options.progress = settings.progress;
    options.searchPath = &libraries.searchPath();
    request.format = settings.format;
    request.depth = settings.depth;
    request.mesh = settings.mesh;
    request.uvSet = settings.uvSet;
    request.transform = settings.transform;
    // Checked as mxbake checks its flags, with the same messages.
    bake::PreparedBake prepared = bake::prepareBake(std::move(request));
    if (prepared.error) {
        result.diagnostics.push_back(apiError("bake/options", *prepared.error));
        return result;
    }
    LoadResult loaded = loadDocument(file, libraries.searchPath());
    result.diagnostics = std::move(loaded.diagnostics);
    if (!loaded.document || hasErrors(result.diagnostics)) return result;
    bake::BakeResult baked = bake::bake(*loaded.document, libraries.set(), prepared.options);
    result.diagnostics.insert(result.diagnostics.end(), baked.diagnostics.begin(), baked.diagnostics.end());
    for (const bake::BakedOutput& o : baked.outputs)
        result.outputs.push_back({o.material, o.input, o.type, o.folded, o.value, o.path, o.width, o.height, o.udim, o.colorspace});
    result.document = baked.document;
    result.ok = baked.status == bake::BakeResult::Status::Ok;
    return result;
}

}  // namespace mxkit
