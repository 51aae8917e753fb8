#pragma once
// Calls one kernel on a few lanes with given input values, for kernel unit tests. Expected values in the
// tests are computed by hand from the specification's or the official implementations' formulas.

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "mxkit/eval/kernel.h"

namespace kernel_test {

using mxkit::eval::kBatchSize;

// One input: numeric components per lane (all lanes the same when one lane is given), or a string.
struct Input {
    std::vector<std::vector<float>> lanes;  // lanes[lane][component]
    std::string text;
    bool isText = false;

    Input(std::initializer_list<float> oneLane) : lanes{std::vector<float>(oneLane)} {}
    Input(std::vector<std::vector<float>> perLane) : lanes(std::move(perLane)) {}
    static Input string(std::string s) {
        Input i{std::vector<std::vector<float>>{}};
        i.text = std::move(s);
        i.isText = true;
        return i;
    }
};

// One lane holding the components `v`.
inline Input vec(std::vector<float> v) { return Input(std::vector<std::vector<float>>{std::move(v)}); }
// One single-component value per lane (lane i gets values[i]).
inline Input scalars(std::vector<float> values) {
    std::vector<std::vector<float>> lanes;
    for (float v : values) lanes.push_back({v});
    return Input(lanes);
}

struct Result {
    std::vector<std::vector<std::vector<float>>> outputs;  // outputs[output][lane][component]
    mxkit::Diagnostics diagnostics;                          // what prepare() reported
    const std::vector<float>& lane(int l, int output = 0) const { return outputs[output][l]; }
};

// Runs the kernel registered under `function` over `count` lanes. `outputComponents` gives each output's
// component count. `prepareInputs` (names and types) are passed to prepare() when the kernel has one; by
// default every numeric input is treated as varying and strings as constants.
inline Result run(const char* function, std::vector<Input> inputs, std::vector<int> outputComponents, int count = 1,
                  const mxkit::eval::GeometryBatch* geometry = nullptr,
                  std::vector<mxkit::eval::PrepareContext::Input> prepareInputs = {},
                  std::vector<std::string> outputTypes = {}, std::string workingColorspace = {}) {
    const mxkit::eval::KernelDefinition* k = mxkit::eval::findKernel(function);
    REQUIRE_MESSAGE(k, "no kernel registered as " << function);
    std::vector<std::vector<float>> storage(inputs.size());
    std::vector<mxkit::eval::InPort> ins(inputs.size());
    for (size_t i = 0; i < inputs.size(); ++i) {
        if (inputs[i].isText) {
            ins[i].text = &inputs[i].text;
            continue;
        }
        int comps = static_cast<int>(inputs[i].lanes.at(0).size());
        storage[i].assign(static_cast<size_t>(comps * kBatchSize), 0.0f);
        for (int lane = 0; lane < kBatchSize; ++lane) {
            const auto& v = inputs[i].lanes[inputs[i].lanes.size() == 1 ? 0 : std::min<size_t>(lane, inputs[i].lanes.size() - 1)];
            for (int c = 0; c < comps; ++c) storage[i][static_cast<size_t>(c * kBatchSize + lane)] = v[static_cast<size_t>(c)];
        }
        ins[i].data = storage[i].data();
        ins[i].components = comps;
    }
    std::vector<std::vector<float>> outStorage(outputComponents.size());
    std::vector<mxkit::eval::OutPort> outs(outputComponents.size());
    for (size_t o = 0; o < outputComponents.size(); ++o) {
        outStorage[o].assign(static_cast<size_t>(outputComponents[o] * kBatchSize), -12345.0f);
        outs[o] = {outStorage[o].data(), outputComponents[o]};
    }
    std::shared_ptr<const void> state;
    mxkit::Diagnostics diagnostics;
    if (k->prepare) {
        mxkit::eval::PrepareContext ctx;
        if (prepareInputs.empty()) {
            for (size_t i = 0; i < inputs.size(); ++i) {
                mxkit::eval::PrepareContext::Input pi;
                pi.constant = inputs[i].isText;
                pi.text = inputs[i].text;
                prepareInputs.push_back(pi);
            }
        }
        ctx.inputs = prepareInputs;
        ctx.outputTypes = outputTypes;
        ctx.workingColorspace = workingColorspace;
        ctx.diagnostics = &diagnostics;
        state = k->prepare(ctx);
    }
    mxkit::eval::GeometryBatch defaultGeometry;
    mxkit::eval::KernelCall call;
    call.count = count;
    call.inputs = ins.data();
    call.inputCount = static_cast<int>(ins.size());
    call.outputs = outs.data();
    call.outputCount = static_cast<int>(outs.size());
    call.state = state.get();
    call.geometry = geometry ? geometry : &defaultGeometry;
    k->run(call);
    Result r;
    r.diagnostics = std::move(diagnostics);
    r.outputs.resize(outputComponents.size());
    for (size_t o = 0; o < outputComponents.size(); ++o) {
        for (int lane = 0; lane < count; ++lane) {
            std::vector<float> v;
            for (int c = 0; c < outputComponents[o]; ++c) v.push_back(outStorage[o][static_cast<size_t>(c * kBatchSize + lane)]);
            r.outputs[o].push_back(v);
        }
    }
    return r;
}

// CHECKs each component against the expected value within tolerance.
inline void checkNear(const std::vector<float>& got, const std::vector<float>& expected, float tolerance = 1e-5f) {
    REQUIRE(got.size() == expected.size());
    for (size_t c = 0; c < got.size(); ++c) CHECK_MESSAGE(got[c] == doctest::Approx(expected[c]).epsilon(tolerance).scale(1.0), "component " << c);
}

}  // namespace kernel_test
