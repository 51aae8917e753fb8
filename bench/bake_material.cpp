// Bakes a procedural material at several sizes and thread counts and prints the time per megapixel:
// once rendering only (tiles computed and dropped), once the whole bake to PNG (render, sRGB encoding,
// streaming write, rename). Usage: mxkit_bench_bake [FILE.mtlx] [GRAPH/OUTPUT]
// (default: examples/materials/marble.mtlx, NG_marble/base_color). MXKIT_BENCH_THREADS=N measures N threads
// only (to compare CPU use under `time`).
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>
#include <filesystem>

#include <unistd.h>

#include "mxkit/bake/baker.h"
#include "mxkit/bake/tile_renderer.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/io/reader.h"

using namespace mxkit;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
    fs::path file = argc > 1 ? fs::path(argv[1]) : fs::path(MXKIT_SOURCE_DIR) / "examples/materials/marble.mtlx";
    std::string element = argc > 2 ? argv[2] : "NG_marble/base_color";
    ReadResult read = readDocumentFromFile(file);
    if (!read.document) {
        fmt::print(stderr, "cannot read {}\n", file.string());
        return 2;
    }
    LibrarySet libraries = loadLibraries(LibraryRootOptions{});
    eval::LibraryLookup lookup(*read.document, libraries);
    eval::CompileResult compiled = eval::compile(*read.document, element, "", lookup);
    if (!compiled.program) {
        for (const Diagnostic& d : compiled.diagnostics) fmt::print(stderr, "{}\n", formatDiagnostic(d));
        return 2;
    }
    fs::path scratch = fs::temp_directory_path() / ("mxkit_bench_bake_" + std::to_string(::getpid()));
    fs::create_directories(scratch);
    fmt::print("{} {} ({} instructions)\n", file.filename().string(), element, compiled.program->instructions.size());
    fmt::print("{:>6} {:>8} {:>12} {:>12} {:>14} {:>14}\n", "size", "threads", "render s", "render s/Mpx", "bake png s", "bake s/Mpx");
    for (int size : {1024, 2048}) {
        std::vector<int> threadCounts{1, 2};
        if (const char* only = std::getenv("MXKIT_BENCH_THREADS")) threadCounts = {std::max(1, std::atoi(only))};
        for (int threads : threadCounts) {
            const double megapixels = double(size) * size / 1e6;
            bake::RenderRequest request;
            request.program = &*compiled.program;
            request.grid = bake::TileGrid{size, size};
            request.threads = threads;
            auto t0 = std::chrono::steady_clock::now();
            bake::renderTiles(request, [](const bake::Tile&) { return true; });
            const double render = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

            bake::BakeOptions options;
            options.element = element;
            options.output = scratch / "bench.png";
            options.width = options.height = size;
            options.threads = threads;
            auto t1 = std::chrono::steady_clock::now();
            bake::BakeResult r = bake::bake(*read.document, libraries, options);
            const double whole = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
            if (r.status != bake::BakeResult::Status::Ok) {
                for (const Diagnostic& d : r.diagnostics) fmt::print(stderr, "{}\n", formatDiagnostic(d));
                return 1;
            }
            fmt::print("{:>6} {:>8} {:>12.3f} {:>12.3f} {:>14.3f} {:>14.3f}\n", size, threads, render, render / megapixels, whole,
                       whole / megapixels);
        }
    }
    fs::remove_all(scratch);
    return 0;
}
