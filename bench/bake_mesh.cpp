// Baking onto a mesh: a generated latitude-longitude sphere of 100,000 triangles (250 segments, 201 rings),
// written as OBJ and read back, baked at SIZE x SIZE (default 2048) with the 40-node math graph of
// math_graph.h to a float EXR, on 1 and 2 threads (and on the flat quad for comparison); the uv
// rasterisation alone (coverage plus 4 rings of padding) on 1 and 2 threads, which runs before a tile's
// images are baked; and a material with three outputs on the same sphere laid over four UDIM tiles (uvs
// doubled), where each tile is rasterised once for its three outputs. Best of REPEAT runs (default 3),
// wall-clock and process CPU time.
// Usage: mxkit_bench_bake_mesh [SIZE]
#include <fmt/core.h>

#include <algorithm>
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

namespace {

// The math graph with two more outputs (inner nodes), all three feeding a standard_surface's float inputs.
std::string threeOutputMaterial() {
    std::string doc = mathgraph::graphDocument();
    const std::string outputs = fmt::format(
        "    <output name=\"rough\" type=\"float\" nodename=\"n35\" />\n    <output name=\"metal\" type=\"float\" nodename=\"n22\" />\n"
        "  </nodegraph>\n"
        "  <standard_surface name=\"S\" type=\"surfaceshader\">\n"
        "    <input name=\"base\" type=\"float\" nodegraph=\"g\" output=\"out\" />\n"
        "    <input name=\"specular_roughness\" type=\"float\" nodegraph=\"g\" output=\"rough\" />\n"
        "    <input name=\"metalness\" type=\"float\" nodegraph=\"g\" output=\"metal\" />\n"
        "  </standard_surface>\n"
        "  <surfacematerial name=\"M\" type=\"material\"><input name=\"surfaceshader\" type=\"surfaceshader\" nodename=\"S\" /></surfacematerial>\n");
    doc.replace(doc.find("  </nodegraph>\n"), 15, outputs);
    return doc;
}

}  // namespace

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
    mesh::Mesh tiled = m;  // the same sphere over tiles 1001, 1002, 1011, 1012
    for (mesh::Vec2& uv : tiled.uvSets[0]) uv = {2.0f * uv[0], 2.0f * uv[1]};

    auto rasterOn = [&](int threads) {
        return bestTimes(repeat, [&] {
            const mesh::TexelMap map = mesh::rasterizeUv(m, {}, size, size, mesh::kDefaultPadding, threads);
            return map.count(mesh::TexelState::Empty) < map.state.size();
        });
    };
    const BestTimes raster = rasterOn(1), raster2 = rasterOn(2);

    const LibrarySet libraries = loadLibraries(LibraryRootOptions{});
    auto bakeWith = [&](const std::string& text, const char* element, const fs::path& output, int threads, const mesh::Mesh* onto) {
        ReadResult doc = readDocumentFromString(text, "graph.mtlx");
        bake::BakeOptions options;
        options.element = element;
        options.output = output;
        options.width = options.height = size;
        options.depth = bake::BitDepth::Float;
        if (output.extension().empty()) options.format = bake::ImageFormat::Exr;
        options.threads = threads;
        options.mesh = onto;
        const bake::BakeResult r = bake::bake(*doc.document, libraries, options);
        for (const Diagnostic& d : r.diagnostics) fmt::print(stderr, "{}\n", formatDiagnostic(d));
        return r.status == bake::BakeResult::Status::Ok;
    };
    const std::string graph = mathgraph::graphDocument(), material = threeOutputMaterial();
    const BestTimes one = bestTimes(repeat, [&] { return bakeWith(graph, "g/out", dir / "out.exr", 1, &m); });
    const BestTimes two = bestTimes(repeat, [&] { return bakeWith(graph, "g/out", dir / "out.exr", 2, &m); });
    const BestTimes flat = bestTimes(repeat, [&] { return bakeWith(graph, "g/out", dir / "out.exr", 1, nullptr); });
    const BestTimes udims = bestTimes(repeat, [&] { return bakeWith(material, "", dir / "udims", 1, &tiled); });
    fs::remove_all(dir);
    if (one.wall < 0 || two.wall < 0 || flat.wall < 0 || udims.wall < 0) return 1;

    fmt::print("mesh: {} triangles, {} vertices, read (OBJ, tangents generated) {:.3f} s\n", m.triangles.size(),
               m.positions.size(), readSeconds);
    fmt::print("uv rasterisation {}x{} (coverage + 4 rings of padding): 1 thread {:.3f} s (cpu {:.3f} s), 2 threads {:.3f} s (cpu {:.3f} s)\n",
               size, size, raster.wall, raster.cpu, raster2.wall, raster2.cpu);
    fmt::print("bake {}x{}, {}-node graph, 1 thread:  {:.3f} s, cpu {:.3f} s (rasterisation {:.0f}% of the cpu time)\n", size,
               size, mathgraph::kNodes, one.wall, one.cpu, 100.0 * raster.cpu / one.cpu);
    fmt::print("bake {}x{}, {}-node graph, 2 threads: {:.3f} s, cpu {:.3f} s (rasterisation {:.0f}% of the wall time)\n", size,
               size, mathgraph::kNodes, two.wall, two.cpu, 100.0 * raster2.wall / two.wall);
    fmt::print("the same bake on the flat quad (no mesh), 1 thread: {:.3f} s, cpu {:.3f} s\n", flat.wall, flat.cpu);
    fmt::print("3 outputs x 4 UDIM tiles ({} images), 1 thread: {:.3f} s, cpu {:.3f} s\n", 12, udims.wall, udims.cpu);
    return 0;
}
