// CPU kernels for the stdlib nodes of nodegroup "channel": convert, combine2/3/4 and extract.
// (separate2/3/4 are nodegraphs in the official library and need no kernel.)
//
// One kernel per node serves every type variant, read from the ports' component counts. convert to boolean
// is the one variant ports cannot tell apart (one component in, one out, like integer -> float); it alone
// maps every non-zero value to 1, so mx_convert's prepare() looks at the output type.

#include <memory>

#include "kernel_loops.h"

namespace mxkit::stdlib_cpu {
namespace {

// N components to M, as the official nodegraphs do: one component is copied to all; otherwise the first
// min(N, M) are copied and missing ones are 0, except the fourth, which is 1 (color3 -> color4 gets alpha 1,
// vector2 -> vector4 gets (x, y, 0, 1)). Booleans and integers are already floats, so boolean/integer ->
// float, integer and colorN/vectorN are the same copy.
struct ConvertState {
    bool toBoolean;
};

std::shared_ptr<const void> prepareConvert(const eval::PrepareContext& context) {
    bool toBoolean = !context.outputTypes.empty() && context.outputTypes[0] == "boolean";
    return std::make_shared<ConvertState>(ConvertState{toBoolean});
}

void convertToBoolean(const KernelCall& call) {
    perComponent1(call, [](float x) { return x != 0.0f ? 1.0f : 0.0f; });
}

void mx_convert(const KernelCall& call) {
    if (call.state && static_cast<const ConvertState*>(call.state)->toBoolean) return convertToBoolean(call);
    const InPort& in = call.in(0);
    const OutPort& out = call.out();
    for (int c = 0; c < out.components; ++c) {
        float* po = out.component(c);
        if (in.components == 1 || c < in.components) {
            const float* pi = paired(in, c);
            for (int i = 0; i < call.count; ++i) po[i] = pi[i];
        } else {
            const float fill = c == 3 ? 1.0f : 0.0f;
            for (int i = 0; i < call.count; ++i) po[i] = fill;
        }
    }
}

// combine2/3/4: the inputs' components, in input order, fill the output's components (float + float ->
// vector2, color3 + float -> color4, vector2 + vector2 -> vector4, ...).
void combine(const KernelCall& call) {
    const OutPort& out = call.out();
    int c = 0;
    for (int k = 0; k < call.inputCount && c < out.components; ++k) {
        const InPort& in = call.in(k);
        for (int j = 0; j < in.components && c < out.components; ++j, ++c) {
            const float* pi = in.component(j);
            float* po = out.component(c);
            for (int i = 0; i < call.count; ++i) po[i] = pi[i];
        }
    }
}

// extract: component `index` of a colorN/vectorN (float out), or row `index` of a matrix (vectorN out).
// The official GLSL indexes `in[index]`; GLSL's matrix indexing yields a column of its column-major mat,
// which is the row of MaterialX's row-major value. An index outside [0, N) is clamped into it.
struct ExtractState {
    int index;
};

int clampIndex(float index, int limit) {
    const int i = static_cast<int>(index);
    return i < 0 ? 0 : (i >= limit ? limit - 1 : i);
}

// `index` is uniform in the nodedef; when it is a compile-time constant it is decoded once here.
std::shared_ptr<const void> prepareExtract(const eval::PrepareContext& context) {
    const eval::PrepareContext::Input* index = context.find("index");
    if (!index && context.inputs.size() == 2) index = &context.inputs[1];
    if (!index || !index->constant || index->value.empty()) return nullptr;
    return std::make_shared<ExtractState>(ExtractState{static_cast<int>(index->value[0])});
}

void mx_extract(const KernelCall& call) {
    const InPort& in = call.in(0);
    const OutPort& out = call.out();
    // A float output takes one component; a vector3/vector4 output takes a row of a matrix33/matrix44.
    const int width = out.components;
    const int rows = in.components / width;
    if (const auto* state = static_cast<const ExtractState*>(call.state)) {
        const int row = state->index < 0 ? 0 : (state->index >= rows ? rows - 1 : state->index);
        for (int c = 0; c < width; ++c) {
            const float* pi = in.component(row * width + c);
            float* po = out.component(c);
            for (int i = 0; i < call.count; ++i) po[i] = pi[i];
        }
        return;
    }
    const float* index = call.in(1).component(0);
    for (int i = 0; i < call.count; ++i) {
        const int row = clampIndex(index[i], rows);
        for (int c = 0; c < width; ++c) out.component(c)[i] = in.at(row * width + c, i);
    }
}

const eval::KernelDefinition kKernels[] = {
    {"mx_convert", mx_convert, prepareConvert},
    {"mx_combine2", combine},
    {"mx_combine3", combine},
    {"mx_combine4", combine},
    {"mx_extract", mx_extract, prepareExtract},
};

const eval::KernelRegistration kRegistration(kKernels, sizeof(kKernels) / sizeof(kKernels[0]));

}  // namespace
}  // namespace mxkit::stdlib_cpu
