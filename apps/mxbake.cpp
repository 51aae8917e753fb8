// mxbake: bake MaterialX materials and node graphs to texture images on the CPU (docs/mxbake.md).
// Parses flags and calls mxkit::bake; everything else is in lib/mxkit/bake.

#include <unistd.h>

#include <charconv>
#include <chrono>
#include <fmt/core.h>

#include "common/cli.h"
#include "mxkit/bake/baker.h"
#include "mxkit/bake/prepare.h"
#include "mxkit/bake/progress.h"
#include "mxkit/bake/report.h"
#include "mxkit/bake/udims.h"
#include "mxkit/io/writer.h"
#include "mxkit/resolve/loader.h"

using namespace mxkit;

namespace {

int usageError(const std::string& message) {
    fmt::print(stderr, "mxbake: error: {}\nRun 'mxbake --help' for usage.\n", message);
    return cli::kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
    mxkit::cli::prepareHeap();
    CLI::App app{"Bake MaterialX materials, shader nodes, nodegraph outputs and nodes to texture images on the CPU.\n\n"
                 "  mxbake FILE [ELEMENT] -o PATH [options]\n\n"
                 "Without ELEMENT every material of FILE is baked into the folder -o, with a baked document\n"
                 "(<file>_baked.mtlx) reading the images back. A single node or graph output ('graph/out')\n"
                 "is baked to the image file -o (its format from the extension). See docs/mxbake.md.\n"
                 "Exit codes: 0 baked, 1 something could not be baked, 2 bad usage.",
                 "mxbake"};
    std::string file, element, elementOutput, output, resolution, size, format, depth, udims = "auto", samples = "1",
                                                                                     threads = "0", nameTemplate, report,
                                                                                     progress = "auto", shard,
                                                                                     geometry = "quad";
    std::string meshFile, uvSet = "0", padding = "4", preview, transformText, transformFile;
    bool coverageMask = false;
    std::vector<std::string> paths;
    bool noFold = false, allowMissing = false, quiet = false, verbose = false, noColor = false;
    app.add_option("FILE", file, "The .mtlx document")->required();
    app.add_option("ELEMENT", element, "A material, shader node, nodegraph output (graph/out) or node; default: every material");
    app.add_option("--node-output", elementOutput, "The output of a multi-output node ELEMENT to bake")->type_name("NAME");
    app.add_option("-o,--output", output, "Image file (one node or output) or folder (materials)")->type_name("PATH");
    app.add_option("--resolution", resolution, "Square image size in texels (default 1024)")->type_name("N");
    app.add_option("--size", size, "Image size, WxH")->type_name("WxH");
    app.add_option("--format", format, "png, exr, tif or jpg (default: -o's extension for one image, else png)")->type_name("FMT");
    app.add_option("--depth", depth, "8, 16, half or float (default: 8, half for exr)")->type_name("D");
    app.add_option("--udims", udims, "auto, or a list of tiles: 1001,1002,...")->type_name("LIST");
    app.add_option("--geometry", geometry, "quad: MaterialX's bake quad, position (2u-1, 2v-1, 0) (default); uv: position (u, v, 0)")
        ->type_name("quad|uv");
    app.add_option("--mesh", meshFile, "Bake onto this mesh's uv layout (.obj, .gltf, .glb) instead of a flat quad")
        ->type_name("MESH");
    app.add_option("--uv-set", uvSet, "The mesh's uv set to bake onto (default 0)")->type_name("N");
    app.add_option("--padding", padding, "Texels of edge padding around the mesh's uv islands (default 4)")->type_name("N");
    app.add_flag("--coverage-mask,--mask", coverageMask, "Also write per tile an 8-bit mask of the texels a mesh triangle covers "
                                                      "(all covered on the flat quad)");
    app.add_option("--preview", preview, "Write a PNG contact sheet of every image baked")->type_name("PNG");
    cli::addTransformOptions(app, transformText, transformFile);
    app.add_option("--samples", samples, "N x N stratified samples per texel, averaged (default 1)")->type_name("N");
    app.add_option("--threads", threads, "Threads (default: every core)")->type_name("N");
    app.add_option("--name", nameTemplate, "Image name template: $MATERIAL $INPUT $UDIM $EXT "
                                           "(default $MATERIAL_$INPUT.$EXT, with .$UDIM before .$EXT for UDIMs)")->type_name("TEMPLATE");
    app.add_flag("--no-fold-constants", noFold, "Bake uniform inputs to images too, instead of constant values");
    app.add_flag("--allow-missing", allowMissing, "Bake a texture that cannot be read as its node's default value (a warning)");
    app.add_option("--report", report, "Write a JSON report (schemas/bake-report.schema.json)")->type_name("FILE");
    app.add_option("--progress", progress, "auto (on a terminal), on or off")->type_name("WHEN");
    app.add_option("--shard", shard, "Bake only every N-th image tile starting at I (0 <= I < N)")->type_name("I/N");
    app.add_option("--path", paths, "Add a search-path directory (repeatable)")->type_name("DIR")->allow_extra_args(false);
    std::vector<std::string> libraryFolders;
    bool noDefaultLibraries = false;
    app.add_option("--library", libraryFolders, "Add a library root folder, before the embedded ones (repeatable)")
        ->type_name("DIR")
        ->allow_extra_args(false);
    app.add_flag("--no-default-libraries", noDefaultLibraries, "Do not load mxkit's embedded libraries");
    app.add_flag("-q,--quiet", quiet, "Print nothing but errors");
    app.add_flag("-v,--verbose", verbose, "Also print every image written");
    app.add_flag("--no-color", noColor, "Never colour the output (NO_COLOR does the same)");
    cli::addVersionFlag(app, "mxbake");
    if (int rc = cli::parse(app, argc, argv); rc >= 0) return rc;

    bake::BakeOptions options;
    options.element = element;
    options.elementOutput = elementOutput;
    options.output = output;
    options.foldConstants = !noFold;
    options.allowMissing = allowMissing;
    options.nameTemplate = nameTemplate;
    options.coverageMask = coverageMask;
    options.preview = preview;
    if (!preview.empty() && !report.empty() &&
        std::filesystem::absolute(preview).lexically_normal() == std::filesystem::absolute(report).lexically_normal())
        return usageError("--preview and --report name the same file '" + preview + "'");
    if (!resolution.empty() && !size.empty()) return usageError("give --resolution or --size, not both");
    if (!resolution.empty()) {
        int n = 0;
        if (!cli::parseInt(resolution, n) || n <= 0) return usageError("--resolution '" + resolution + "' is not a positive whole number");
        options.width = options.height = n;
    }
    if (!size.empty()) {
        if (!cli::parseImageSize(size, options.width, options.height))
            return usageError("--size '" + size + "' is not WxH with positive whole numbers");
    }
    if (udims != "auto") {
        std::string why;
        auto tiles = bake::parseUdimList(udims, why);
        if (!tiles) return usageError("--udims: " + why);
        options.udims.emplace();
        for (const bake::UdimTile& t : *tiles) options.udims->push_back(t.udim);
    }
    if (geometry == "uv") options.geometry = bake::BakeGeometry::Uv;
    else if (geometry != "quad") return usageError("--geometry must be quad or uv, not '" + geometry + "'");
    if (!cli::parseInt(samples, options.samples)) return usageError("--samples '" + samples + "' is not a positive whole number");
    if (!cli::parseInt(threads, options.threads)) return usageError("--threads '" + threads + "' is not a whole number >= 0");
    if (!shard.empty()) {
        std::size_t slash = shard.find('/');
        if (slash == std::string::npos || !cli::parseInt(shard.substr(0, slash), options.shardIndex) ||
            !cli::parseInt(shard.substr(slash + 1), options.shardCount))
            return usageError("--shard '" + shard + "' is not I/N with 0 <= I < N");
    }
    if (progress != "auto" && progress != "on" && progress != "off") return usageError("--progress must be auto, on or off");
    if (!cli::parseInt(padding, options.padding)) return usageError("--padding '" + padding + "' is not a whole number");
    int uvSetNumber = 0;
    if (!cli::parseInt(uvSet, uvSetNumber)) return usageError("--uv-set '" + uvSet + "' is not a whole number >= 0");
    eval::SpaceTransformResult toWorld;
    if (!cli::transformFromOptions("mxbake", transformText, transformFile, toWorld)) return cli::kExitUsage;
    std::optional<std::array<double, 16>> transform;
    if (toWorld.transform) transform = toWorld.matrix;
    // The values' ranges, the format and depth, the transform and the mesh: checked as the C++ API checks
    // them (bake/prepare.h).
    bake::PreparedBake prepared = bake::prepareBake({std::move(options), format, depth, meshFile, uvSetNumber, transform});
    if (prepared.error) return usageError(*prepared.error);
    options = std::move(prepared.options);

    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) return usageError("'" + file + "' is not a readable file");

    SearchPath searchPath;
    for (const std::string& p : paths) searchPath.addPath(p);
    searchPath.addEnvironmentFromProcess();
    LibraryRootOptions rootOptions;
    rootOptions.useDefaultLibraries = !noDefaultLibraries;
    for (const std::string& l : libraryFolders) {
        if (!isLibraryRoot(l)) return usageError("--library '" + l + "' is not a folder or an archive");
        rootOptions.extraRoots.emplace_back(l);
    }
    if (!cli::librariesFound("mxbake", !noDefaultLibraries)) return cli::kExitUsage;
    for (const auto& root : libraryRoots(rootOptions)) searchPath.addLibraryRoot(root);
    options.searchPath = &searchPath;

    const bool color = cli::useColor(stderr, noColor);
    LoadResult loaded = loadDocument(file, searchPath);
    for (const Diagnostic& d : loaded.diagnostics)
        if (d.severity == Severity::Error || verbose) cli::printDiagnostic(stderr, d, color);
    if (!loaded.document || hasErrors(loaded.diagnostics)) return cli::kExitFindings;
    LibraryOptions libraryOptions;
    libraryOptions.searchPath = searchPath;
    LibrarySet libraries = loadLibraries(rootOptions, libraryOptions);

    const bool showProgress = progress == "on" || (progress == "auto" && ::isatty(::fileno(stderr)) == 1 && !quiet);
    bake::ProgressBar bar(stderr);
    if (showProgress) options.progress = [&](std::size_t done, std::size_t total) { bar.update(done, total); };
    auto start = std::chrono::steady_clock::now();
    bake::BakeResult result = bake::bake(*loaded.document, libraries, options);
    bar.finish();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    for (const Diagnostic& d : result.diagnostics)
        if (d.severity != Severity::Note || verbose) cli::printDiagnostic(stderr, d, color);
    if (!quiet && result.status == bake::BakeResult::Status::Ok) {
        std::size_t images = 0, folded = 0;
        for (const bake::BakedOutput& o : result.outputs) {
            (o.folded ? folded : images)++;
            if (verbose && !o.folded) fmt::print("{}\n", o.path.string());
            if (verbose && o.folded) fmt::print("{}.{} = {}\n", o.material, o.input, o.value);
        }
        for (const bake::BakedOutput& m : result.masks)
            if (verbose) fmt::print("{}\n", m.path.string());
        if (result.preview && verbose) fmt::print("{}{}\n", result.preview->string(), result.previewLabelled ? "" : " (unlabelled: no font)");
        fmt::print("mxbake: {} image{} written, {} input{} folded to constants{} ({:.2f}s)\n", images, images == 1 ? "" : "s", folded,
                   folded == 1 ? "" : "s", result.document ? ", document " + result.document->string() : std::string(), seconds);
    }
    if (!report.empty()) {
        bake::ReportContext context{file, cli::versionText("mxbake"), seconds, options.threads};
        if (auto problem = writeFileAtomically(report, bake::formatBakeReport(result, context))) {
            cli::printDiagnostic(stderr, *problem, color);
            return cli::kExitUsage;
        }
    }
    switch (result.status) {
    case bake::BakeResult::Status::Ok: return cli::kExitOk;
    case bake::BakeResult::Status::Failed: return cli::kExitFindings;
    case bake::BakeResult::Status::Usage: return cli::kExitUsage;
    }
    return cli::kExitUsage;
}
