// Baking onto a mesh: a generated latitude-longitude sphere of 100,000 triangles (250 segments, 201 rings),
// written as OBJ and read back, baked at SIZE x SIZE (default 2048) with the 40-node math graph of
// math_graph.h to a float EXR, on 1 and 2 threads (and on the flat quad for comparison); and the uv rasterisation alone (coverage plus 4 rings
// of padding), which is the mesh bake's serial share. Best of REPEAT runs (default 3).
// Usage: mxkit_bench_bake_mesh [SIZE]
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>

#include <unistd.h>

#include "../tests/unit/mesh_harness.h"
#include "best_of.h"
#include "math_graph.h"
#include "mxkit/bake/baker.h"
#include "mxkit/io/reader.h"
#include "mxkit/library/library.h"
#include "mxkit/mesh/uv_raster.h"

using namespace mxkit;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
    const int size = argc > 1 ? std::max(64, std::atoi(argv[1])) : 2048;
    const int repeat = std::getenv("REPEAT") ? std::max(1, std::atoi(std::getenv("REPEAT"))) : 3;
    const fs::path dir = fs::temp_directory_path() / fmt::format("mxkit_bench_mesh_{}", getpid());
    fs::create_directories(dir);

    meshharness::writeObj(meshharness::sphere(250, 201), dir / "sphere.obj");
    mesh::MeshReadResult read;
    const double readSeconds = bestSeconds(1, [&] {
        read = mesh::readMesh(dir / "sphere.obj");
        return read.mesh.has_value();
    });
    if (!read.mesh) {
        fmt::print(stderr, "{}\n", read.error);
        return 1;
    }
    const mesh::Mesh& m = *read.mesh;

    const double rasterSeconds = bestSeconds(repeat, [&] {
        const mesh::TexelMap map = mesh::rasterizeUv(m, {}, size, size);
        return map.count(mesh::TexelState::Empty) < map.state.size();
    });

    ReadResult doc = readDocumentFromString(mathgraph::graphDocument(), "graph.mtlx");
    const LibrarySet libraries = loadLibraries(LibraryRootOptions{});
    auto bakeWith = [&](int threads, const mesh::Mesh* onto) {
        bake::BakeOptions options;
        options.element = "g/out";
        options.output = dir / "out.exr";
        options.width = options.height = size;
        options.depth = bake::BitDepth::Float;
        options.threads = threads;
        options.mesh = onto;
        const bake::BakeResult r = bake::bake(*doc.document, libraries, options);
        for (const Diagnostic& d : r.diagnostics) fmt::print(stderr, "{}\n", formatDiagnostic(d));
        return r.status == bake::BakeResult::Status::Ok;
    };
    const double one = bestSeconds(repeat, [&] { return bakeWith(1, &m); });
    const double two = bestSeconds(repeat, [&] { return bakeWith(2, &m); });
    const double flat = bestSeconds(repeat, [&] { return bakeWith(1, nullptr); });
    fs::remove_all(dir);
    if (one < 0 || two < 0 || flat < 0) return 1;

    fmt::print("mesh: {} triangles, {} vertices, read (OBJ, tangents generated) {:.3f} s\n", m.triangles.size(),
               m.positions.size(), readSeconds);
    fmt::print("uv rasterisation {}x{} (coverage + 4 rings of padding): {:.3f} s\n", size, size, rasterSeconds);
    fmt::print("bake {}x{}, {}-node graph, 1 thread:  {:.3f} s (rasterisation {:.0f}%)\n", size, size,
               mathgraph::kNodes, one, 100.0 * rasterSeconds / one);
    fmt::print("bake {}x{}, {}-node graph, 2 threads: {:.3f} s (rasterisation {:.0f}%)\n", size, size,
               mathgraph::kNodes, two, 100.0 * rasterSeconds / two);
    fmt::print("the same bake on the flat quad (no mesh), 1 thread: {:.3f} s\n", flat);
    return 0;
}
