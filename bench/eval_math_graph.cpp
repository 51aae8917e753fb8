// The evaluator against hand-written C++: a graph of 40 float math nodes on the texture coordinate,
// evaluated over 1M points, single-threaded, by mxkit's compiled program and by the same arithmetic written
// by hand as a loop compiled with -O3. Prints both times and their ratio (the target is at most 1.5x).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/core.h>
#include <string>
#include <vector>

#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/eval/runtime.h"
#include "mxkit/io/reader.h"
#include "mxkit/library/library.h"
#include "math_graph.h"

using namespace mxkit;

using mathgraph::graphDocument;
using mathgraph::handWritten;
using mathgraph::kNodes;

int main(int argc, char** argv) {
    const int points = argc > 1 ? std::max(1, std::atoi(argv[1])) : 1 << 20;
    const int repeat = 5;
    ReadResult read = readDocumentFromString(graphDocument(), "bench_graph.mtlx");
    if (!read.document) {
        fmt::print(stderr, "{}\n", formatDiagnostic(read.diagnostics.at(0)));
        return 1;
    }
    LibrarySet libraries = loadLibraries(LibraryRootOptions{});
    eval::LibraryLookup lookup(*read.document, libraries);
    eval::CompileResult compiled = eval::compile(*read.document, "g/out", "", lookup);
    if (!compiled.program) {
        for (const Diagnostic& d : compiled.diagnostics) fmt::print(stderr, "{}\n", formatDiagnostic(d));
        return 1;
    }
    // The points: a square grid of uv.
    const int side = static_cast<int>(std::sqrt(static_cast<double>(points)));
    std::vector<float> us(static_cast<std::size_t>(points)), vs(static_cast<std::size_t>(points));
    for (int i = 0; i < points; ++i) {
        us[i] = (static_cast<float>(i % side) + 0.5f) / static_cast<float>(side);
        vs[i] = (static_cast<float>(i / side) + 0.5f) / static_cast<float>(side);
    }

    std::vector<float> byProgram(static_cast<std::size_t>(points)), byHand(static_cast<std::size_t>(points));
    eval::Runtime runtime(*compiled.program);
    std::vector<float> texcoord(2 * eval::kBatchSize, 0.0f);
    eval::GeometryBatch geometry;
    geometry.texcoord = texcoord.data();
    auto runProgram = [&] {
        for (int start = 0; start < points; start += eval::kBatchSize) {
            int count = std::min(eval::kBatchSize, points - start);
            std::copy_n(us.begin() + start, count, texcoord.begin());
            std::copy_n(vs.begin() + start, count, texcoord.begin() + eval::kBatchSize);
            runtime.run(geometry, count);
            std::copy_n(runtime.output(0), count, byProgram.begin() + start);
        }
    };
    auto runHand = [&] {
        for (int i = 0; i < points; ++i) byHand[i] = handWritten(us[i], vs[i]);
    };
    auto best = [&](auto&& f) {
        double bestMs = 1e30;
        for (int r = 0; r < repeat; ++r) {
            auto t0 = std::chrono::steady_clock::now();
            f();
            bestMs = std::min(bestMs, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
        return bestMs;
    };
    double programMs = best(runProgram);
    double handMs = best(runHand);
    float maxDiff = 0.0f;
    for (int i = 0; i < points; ++i) maxDiff = std::max(maxDiff, std::fabs(byProgram[i] - byHand[i]));
    fmt::print("graph: {} math nodes ({} kernel calls per batch of {}), {} points, best of {}\n", kNodes,
               compiled.program->instructions.size(), eval::kBatchSize, points, repeat);
    fmt::print("mxkit evaluator: {:.1f} ms ({:.1f} Mpoints/s)\n", programMs, points / programMs / 1e3);
    fmt::print("hand-written C++ -O3: {:.1f} ms ({:.1f} Mpoints/s)\n", handMs, points / handMs / 1e3);
    fmt::print("ratio: {:.2f}x   largest difference: {:g}\n", programMs / handMs, maxDiff);
    return maxDiff < 1e-4f ? 0 : 1;
}
