// mxbake against hand-written C++: the 40-node math graph of math_graph.h baked at 1024x1024 to a tiled
// float EXR, once by the bake library (compile, render, stream tiles through the image plugin, rename), once
// by a program that does the same arithmetic by hand (-O3) into a buffer and writes the same file (tiled
// 64x64, float, one channel) with OpenImageIO. Timed inside the process (OpenImageIO's start-up is not
// counted), best of REPEAT runs, one thread and every thread. The target is at most 1.5x. Then the bake of
// an example material at 2048x2048.
// Usage: mxkit_bench_bake_graph [SIZE] [MATERIAL.mtlx]   (REPEAT=N, default 3)
#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <vector>

#include <unistd.h>

#include "best_of.h"
#include "math_graph.h"
#include "mxkit/bake/baker.h"
#include "mxkit/image/image_io.h"
#include "mxkit/io/reader.h"
#include "mxkit/library/library.h"

using namespace mxkit;
namespace fs = std::filesystem;

namespace {

constexpr int kTile = 64;

// The hand-written twin: every texel of the graph, rows split over `threads`, then one tiled float EXR.
bool handWrittenBake(const fs::path& file, int size, int threads) {
    std::vector<float> pixels(static_cast<std::size_t>(size) * size);
    auto rows = [&](int first, int last) {
        for (int y = first; y < last; ++y) {
            const float v = 1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(size);
            float* row = pixels.data() + static_cast<std::size_t>(y) * size;
            for (int x = 0; x < size; ++x) row[x] = mathgraph::handWritten((static_cast<float>(x) + 0.5f) / static_cast<float>(size), v);
        }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(rows, size * t / threads, size * (t + 1) / threads);
    for (std::thread& t : pool) t.join();

    auto out = OIIO::ImageOutput::create(file.string());
    if (!out) return false;
    OIIO::ImageSpec spec(size, size, 1, OIIO::TypeDesc::FLOAT);
    spec.tile_width = spec.tile_height = kTile;
    if (!out->open(file.string(), spec)) return false;
    return out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) && out->close();
}

bool report(const bake::BakeResult& r) {
    if (r.status == bake::BakeResult::Status::Ok) return true;
    for (const Diagnostic& d : r.diagnostics) fmt::print(stderr, "{}\n", formatDiagnostic(d));
    return false;
}

}  // namespace

int main(int argc, char** argv) {
    const int size = argc > 1 ? std::max(64, std::atoi(argv[1])) : 1024;
    const fs::path material =
        argc > 2 ? fs::path(argv[2]) : fs::path(MXKIT_SOURCE_DIR) / "examples/materials/marble.mtlx";
    const int repeat = std::getenv("REPEAT") ? std::max(1, std::atoi(std::getenv("REPEAT"))) : 3;
    const int allThreads = std::max(1u, std::thread::hardware_concurrency());

    ReadResult read = readDocumentFromString(mathgraph::graphDocument(), "bench_graph.mtlx");
    if (!read.document) return 2;
    LibrarySet libraries = loadLibraries(LibraryRootOptions{});
    const fs::path scratch = fs::temp_directory_path() / ("mxkit_bench_bake_graph_" + std::to_string(::getpid()));
    fs::create_directories(scratch);

    fmt::print("{} math nodes baked at {}x{} to a tiled float EXR, best of {}\n", mathgraph::kNodes, size, size, repeat);
    fmt::print("{:>8} {:>12} {:>15} {:>7} {:>16}\n", "threads", "mxbake s", "hand-written s", "ratio", "largest diff");
    int status = 0;
    for (int threads : {1, allThreads}) {
        bake::BakeOptions options;
        options.element = "g/out";
        options.output = scratch / "mxbake.exr";
        options.width = options.height = size;
        options.format = bake::ImageFormat::Exr;
        options.depth = bake::BitDepth::Float;
        options.threads = threads;
        const double baked = bestSeconds(repeat, [&] { return report(bake::bake(*read.document, libraries, options)); });
        const double hand = bestSeconds(repeat, [&] { return handWrittenBake(scratch / "hand.exr", size, threads); });
        if (baked < 0 || hand < 0) {
            fmt::print(stderr, "a bake failed: {}\n", OIIO::geterror());
            return 1;
        }
        // Both files must hold the same pixels, or the comparison means nothing.
        image::ReadResult a = image::readImage(scratch / "mxbake.exr"), b = image::readImage(scratch / "hand.exr");
        if (!a.image || !b.image || a.image->pixels.size() != b.image->pixels.size()) {
            fmt::print(stderr, "cannot compare the two files\n");
            return 1;
        }
        float diff = 0.0f;
        for (std::size_t i = 0; i < a.image->pixels.size(); ++i)
            diff = std::max(diff, std::fabs(a.image->pixels[i] - b.image->pixels[i]));
        if (diff > 1e-4f) status = 1;
        fmt::print("{:>8} {:>12.3f} {:>15.3f} {:>6.2f}x {:>16g}\n", threads, baked, hand, baked / hand, diff);
    }

    ReadResult mat = readDocumentFromFile(material);
    if (!mat.document) {
        fmt::print(stderr, "cannot read {}\n", material.string());
        return 2;
    }
    fmt::print("\n{} (every material, PNG 8-bit) at 2048x2048, best of {}\n", material.filename().string(), repeat);
    fmt::print("{:>8} {:>12}\n", "threads", "bake s");
    for (int threads : {1, allThreads}) {
        bake::BakeOptions options;
        options.output = scratch / "material";
        options.width = options.height = 2048;
        options.threads = threads;
        const double seconds = bestSeconds(repeat, [&] { return report(bake::bake(*mat.document, libraries, options)); });
        if (seconds < 0) return 1;
        fmt::print("{:>8} {:>12.3f}\n", threads, seconds);
    }
    fs::remove_all(scratch);
    return status;
}
