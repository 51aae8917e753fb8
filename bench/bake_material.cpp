// Bakes a procedural material at several sizes and thread counts and prints the time per megapixel:
// once rendering only (tiles computed and dropped), once the whole bake to PNG (render, sRGB encoding,
// streaming write, rename), each the best of REPEAT runs (default 3), wall-clock and the process's CPU time
// (user + system, all threads: what a loaded machine still measures). Usage:
// mxkit_bench_bake [FILE.mtlx] [GRAPH/OUTPUT] (default: examples/materials/marble.mtlx, NG_marble/base_color).
// MXKIT_BENCH_THREADS=N measures N threads only; MXKIT_BENCH_SIZES=1024,... the sizes; MXKIT_SIMD=baseline
// (or avx2) the kernels' lane loops on a narrower instruction set (eval/simd.h).
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <vector>
#include <filesystem>
#include <sstream>
#include <string>

#include <unistd.h>

#include "mxkit/bake/baker.h"
#include "mxkit/bake/tile_renderer.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/eval/simd.h"
#include "mxkit/image/image_io.h"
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
    fmt::print("{} {} ({} instructions), kernels on {}\n", file.filename().string(), element, compiled.program->instructions.size(),
               eval::simd::name(eval::simd::active()));
    const int repeat = std::getenv("REPEAT") ? std::max(1, std::atoi(std::getenv("REPEAT"))) : 3;
    // The PNG plugin (libpng) is loaded before the first figure, so that no bake pays for it; OpenImageIO's is
    // not needed for PNG (lib/mxkit/image/image_io.h).
    {
        image::WriteSpec spec;
        spec.width = spec.height = spec.channels = 1;
        std::string error;
        image::openImageWriter(scratch / "warm.png", spec, error);  // abandoned: leaves no file
    }
    std::vector<int> sizes{1024, 2048};
    if (const char* only = std::getenv("MXKIT_BENCH_SIZES")) {
        sizes.clear();
        std::stringstream list(only);
        for (std::string item; std::getline(list, item, ',');) sizes.push_back(std::atoi(item.c_str()));
    }
    fmt::print("{:>6} {:>8} {:>10} {:>10} {:>12} {:>10} {:>10} {:>12}   (best of {})\n", "size", "threads", "render s", "cpu s",
               "render s/Mpx", "bake png s", "cpu s", "bake s/Mpx", repeat);
    auto cpuNow = [] {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
    };
    for (int size : sizes) {
        std::vector<int> threadCounts{1, 2};
        if (const char* only = std::getenv("MXKIT_BENCH_THREADS")) threadCounts = {std::max(1, std::atoi(only))};
        for (int threads : threadCounts) {
            const double megapixels = double(size) * size / 1e6;
            // Best wall and best CPU time of `repeat` runs of f (false: failed).
            auto best = [&](auto&& f, double& wall, double& cpu) {
                wall = cpu = 1e30;
                for (int r = 0; r < repeat; ++r) {
                    const double c0 = cpuNow();
                    auto t0 = std::chrono::steady_clock::now();
                    if (!f()) return false;
                    wall = std::min(wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
                    cpu = std::min(cpu, cpuNow() - c0);
                }
                return true;
            };
            bake::RenderRequest request;
            request.program = &*compiled.program;
            request.grid = bake::TileGrid{size, size};
            request.threads = threads;
            double render = 0, renderCpu = 0;
            best([&] { return bake::renderTiles(request, [](const bake::Tile&) { return true; }); }, render, renderCpu);

            bake::BakeOptions options;
            options.element = element;
            options.output = scratch / "bench.png";
            options.width = options.height = size;
            options.threads = threads;
            double whole = 0, wholeCpu = 0;
            const bool ok = best(
                [&] {
                    bake::BakeResult r = bake::bake(*read.document, libraries, options);
                    if (r.status == bake::BakeResult::Status::Ok) return true;
                    for (const Diagnostic& d : r.diagnostics) fmt::print(stderr, "{}\n", formatDiagnostic(d));
                    return false;
                },
                whole, wholeCpu);
            if (!ok) return 1;
            fmt::print("{:>6} {:>8} {:>10.3f} {:>10.3f} {:>12.3f} {:>10.3f} {:>10.3f} {:>12.3f}\n", size, threads, render, renderCpu,
                       render / megapixels, whole, wholeCpu, whole / megapixels);
        }
    }
    fs::remove_all(scratch);
    return 0;
}
