// The kernels that run their lane loops through eval::simd::dispatch give bit-identical results whichever
// instruction set runs them (the baseline, AVX2, AVX-512): each is run over many batches of points, awkward
// ones included (lattice points, negative and huge coordinates, NaN), once per level this processor
// supports, and the outputs are compared bit for bit, except that a NaN only has to be a NaN (which NaN an
// operation returns depends on its operands' order, which vectorising may swap). Levels the processor lacks
// are reported skipped.

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "mxkit/eval/kernel.h"
#include "mxkit/eval/simd.h"

namespace {

using mxkit::eval::kBatchSize;
namespace simd = mxkit::eval::simd;

// Restores the level in force when a test ends.
struct LevelGuard {
    simd::Level saved = simd::active();
    ~LevelGuard() { simd::setActive(saved); }
};

// Coordinates of every kind a bake meets, and a few it should survive.
float coordinate(std::mt19937& rng, int lane) {
    std::uniform_real_distribution<float> near(-8.0f, 8.0f), far(-3.0e5f, 3.0e5f);
    switch (lane % 8) {
    case 0: return std::floor(near(rng));                 // a lattice point
    case 1: return far(rng);                              // far from the origin
    case 2: return lane == 2 ? std::nanf("") : near(rng);  // one NaN per batch
    case 3: return lane == 3 ? 3.0e9f : -near(rng);        // beyond the int range of the lattice
    default: return near(rng);
    }
}

struct Port {
    std::vector<float> values;
    int components;
};

// Runs `function` over `batches` batches of random inputs (component counts in `inputs`, each input drawn by
// `draw`) and returns every output value of every batch, at the level in force.
template <class Draw>
std::vector<float> runAll(const char* function, const std::vector<int>& inputs, int outputComponents, int batches, Draw draw) {
    const mxkit::eval::KernelDefinition* kernel = mxkit::eval::findKernel(function);
    REQUIRE_MESSAGE(kernel, "no kernel " << function);
    std::mt19937 rng(1234);  // the same inputs for every level
    std::vector<float> all;
    for (int b = 0; b < batches; ++b) {
        std::vector<Port> ports;
        for (std::size_t k = 0; k < inputs.size(); ++k) {
            Port port{std::vector<float>(static_cast<std::size_t>(inputs[k] * kBatchSize)), inputs[k]};
            for (int c = 0; c < inputs[k]; ++c)
                for (int i = 0; i < kBatchSize; ++i)
                    port.values[static_cast<std::size_t>(c * kBatchSize + i)] = draw(rng, static_cast<int>(k), i);
            ports.push_back(std::move(port));
        }
        std::vector<mxkit::eval::InPort> in;
        for (const Port& p : ports) in.push_back({p.values.data(), p.components, nullptr});
        std::vector<float> out(static_cast<std::size_t>(outputComponents * kBatchSize), -1.0f);
        mxkit::eval::OutPort o{out.data(), outputComponents};
        mxkit::eval::GeometryBatch geometry;
        mxkit::eval::KernelCall call;
        call.count = b % 5 == 4 ? 37 : kBatchSize;  // a partial batch now and then
        call.inputs = in.data();
        call.inputCount = static_cast<int>(in.size());
        call.outputs = &o;
        call.outputCount = 1;
        call.geometry = &geometry;
        kernel->run(call);
        all.insert(all.end(), out.begin(), out.end());
    }
    return all;
}

// Every value's bits, one bit pattern standing for every NaN.
std::vector<std::uint32_t> bits(const std::vector<float>& values) {
    std::vector<std::uint32_t> b(values.size());
    std::memcpy(b.data(), values.data(), values.size() * sizeof(float));
    for (std::size_t i = 0; i < values.size(); ++i)
        if (std::isnan(values[i])) b[i] = 0x7fc00000u;
    return b;
}

template <class Draw>
void checkLevelsAgree(const char* function, const std::vector<int>& inputs, int outputComponents, Draw draw) {
    LevelGuard guard;
    simd::setActive(simd::Level::Baseline);
    const std::vector<std::uint32_t> baseline = bits(runAll(function, inputs, outputComponents, 40, draw));
    for (simd::Level level : {simd::Level::Avx2, simd::Level::Avx512}) {
        if (static_cast<int>(simd::supported()) < static_cast<int>(level)) {
            MESSAGE("skipped: this processor has no " << simd::name(level));
            continue;
        }
        simd::setActive(level);
        const std::vector<std::uint32_t> wide = bits(runAll(function, inputs, outputComponents, 40, draw));
        std::size_t differing = 0, first = 0;
        for (std::size_t i = 0; i < wide.size(); ++i)
            if (wide[i] != baseline[i] && differing++ == 0) first = i;
        CHECK_MESSAGE(differing == 0, std::string(function) << " with " << outputComponents << " components: " << differing
                                               << " values differ between baseline and " << simd::name(level)
                                               << " (first at " << first << ")");
    }
}

// Points anywhere; other inputs in a range a graph would give them.
auto pointsThen(std::vector<std::pair<float, float>> ranges) {
    return [ranges](std::mt19937& rng, int input, int lane) {
        if (input == static_cast<int>(ranges.size())) return coordinate(rng, lane);
        auto [low, high] = ranges[static_cast<std::size_t>(input)];
        return std::uniform_real_distribution<float>(low, high)(rng);
    };
}

}  // namespace

TEST_CASE("simd: the level in force is one the processor supports, and names round-trip") {
    LevelGuard guard;
    CHECK(static_cast<int>(simd::active()) <= static_cast<int>(simd::supported()));
    simd::setActive(simd::Level::Avx512);
    CHECK(simd::active() == simd::supported());
    for (simd::Level l : {simd::Level::Baseline, simd::Level::Avx2, simd::Level::Avx512}) CHECK(simd::parseLevel(simd::name(l)) == l);
    CHECK_FALSE(simd::parseLevel("sse9"));
}

TEST_CASE("simd: noise2d and noise3d agree bit for bit across instruction sets, every shape") {
    for (int comps : {1, 2, 3, 4}) {
        // amplitude (per component or FA), pivot, point.
        checkLevelsAgree("mx_noise2d", {comps, 1, 2}, comps, pointsThen({{-2.0f, 2.0f}, {-1.0f, 1.0f}}));
        checkLevelsAgree("mx_noise3d", {1, 1, 3}, comps, pointsThen({{-2.0f, 2.0f}, {-1.0f, 1.0f}}));
    }
}

TEST_CASE("simd: fractal2d and fractal3d agree bit for bit across instruction sets, octaves varying per lane") {
    for (int comps : {1, 2, 3, 4}) {
        // amplitude, octaves (0..7, differing between lanes), lacunarity, diminish, point.
        checkLevelsAgree("mx_fractal2d", {comps, 1, 1, 1, 2}, comps, pointsThen({{0.5f, 2.0f}, {0.0f, 7.9f}, {1.5f, 3.0f}, {0.2f, 0.8f}}));
        checkLevelsAgree("mx_fractal3d", {1, 1, 1, 1, 3}, comps, pointsThen({{0.5f, 2.0f}, {0.0f, 7.9f}, {1.5f, 3.0f}, {0.2f, 0.8f}}));
    }
}

TEST_CASE("simd: cellnoise2d/3d and worleynoise2d/3d agree bit for bit across instruction sets") {
    checkLevelsAgree("mx_cellnoise2d", {2}, 1, pointsThen({}));
    checkLevelsAgree("mx_cellnoise3d", {3}, 1, pointsThen({}));
    for (int comps : {1, 2, 3})
        for (float style : {0.0f, 1.0f}) {
            // point, jitter, style (0 distance, 1 solid).
            auto draw = [style](std::mt19937& rng, int input, int lane) {
                if (input == 0) return coordinate(rng, lane);
                if (input == 1) return std::uniform_real_distribution<float>(0.0f, 1.0f)(rng);
                return style;
            };
            checkLevelsAgree("mx_worleynoise2d", {2, 1, 1}, comps, draw);
            checkLevelsAgree("mx_worleynoise3d", {3, 1, 1}, comps, draw);
        }
}
