// CPU kernels for the stdlib nodes of nodegroup "conditional": ifgreater, ifgreatereq, ifequal, switch,
// and the boolean and/or/not/xor.
//
// One kernel per node serves every type variant. The if* nodes come in two shapes that the input count
// tells apart: value1, value2, in1, in2 (any output type; value1/value2 float, integer or boolean) or just
// value1, value2 (boolean output: the comparison itself). Selections are per lane and branch-free.

#include <memory>

#include "kernel_loops.h"

namespace mxkit::stdlib_cpu {
namespace {

template <class Compare>
void chooseBy(const KernelCall& call, Compare compare) {
    const float* v1 = call.in(0).component(0);
    const float* v2 = call.in(1).component(0);
    const OutPort& out = call.out();
    if (call.inputCount == 2) {
        float* po = out.component(0);
        for (int i = 0; i < call.count; ++i) po[i] = compare(v1[i], v2[i]) ? 1.0f : 0.0f;
        return;
    }
    const InPort& in1 = call.in(2);
    const InPort& in2 = call.in(3);
    for (int c = 0; c < out.components; ++c) {
        const float* a = in1.component(c);
        const float* b = in2.component(c);
        float* po = out.component(c);
        for (int i = 0; i < call.count; ++i) {
            const float x = a[i], y = b[i];
            po[i] = compare(v1[i], v2[i]) ? x : y;
        }
    }
}

void mx_ifgreater(const KernelCall& call) { chooseBy(call, [](float a, float b) { return a > b; }); }
void mx_ifgreatereq(const KernelCall& call) { chooseBy(call, [](float a, float b) { return a >= b; }); }
void mx_ifequal(const KernelCall& call) { chooseBy(call, [](float a, float b) { return a == b; }); }

// switch: in1..in10 then `which` (float or integer). The official nodegraph is the chain
//   1 > which ? in1 : 2 > which ? in2 : ... : 10 > which ? in10 : 0
// so which < 1 (negative included) picks in1, k - 1 <= which < k picks ink, and which >= 10 (or NaN) gives 0.

// The input the chain picks for one value of `which`: 0-based, or -1 for the zero fallback.
int switchChoice(float which, int inputs) {
    for (int k = 1; k <= inputs; ++k)
        if (static_cast<float>(k) > which) return k - 1;
    return -1;
}

// `which` is most often a constant; prepare() then decides the choice once and the kernel is a copy.
struct SwitchState {
    int choice;
};

std::shared_ptr<const void> prepareSwitch(const eval::PrepareContext& context) {
    const eval::PrepareContext::Input* which = context.find("which");
    if (!which && !context.inputs.empty()) which = &context.inputs.back();
    if (!which || !which->constant || which->value.empty()) return nullptr;
    const int inputs = static_cast<int>(context.inputs.size()) - 1;
    return std::make_shared<SwitchState>(SwitchState{switchChoice(which->value[0], inputs)});
}

void mx_switch(const KernelCall& call) {
    const int inputs = call.inputCount - 1;
    const OutPort& out = call.out();
    if (const auto* state = static_cast<const SwitchState*>(call.state)) {
        for (int c = 0; c < out.components; ++c) {
            float* po = out.component(c);
            if (state->choice < 0) {
                for (int i = 0; i < call.count; ++i) po[i] = 0.0f;
            } else {
                const float* pk = call.in(state->choice).component(c);
                for (int i = 0; i < call.count; ++i) po[i] = pk[i];
            }
        }
        return;
    }
    // A varying `which`: evaluated from in10 down to in1, each step a select, exactly as the chain nests.
    const float* which = call.in(inputs).component(0);
    for (int c = 0; c < out.components; ++c) {
        float* po = out.component(c);
        for (int i = 0; i < call.count; ++i) po[i] = 0.0f;
        for (int k = inputs; k >= 1; --k) {
            const float* pk = call.in(k - 1).component(c);
            const float bound = static_cast<float>(k);
            for (int i = 0; i < call.count; ++i) {
                const float x = pk[i], y = po[i];
                po[i] = bound > which[i] ? x : y;
            }
        }
    }
}

// Booleans are 0/1 floats; any non-zero value counts as true.
inline bool truth(float x) { return x != 0.0f; }

void mx_and(const KernelCall& call) {
    perComponent2(call, [](float a, float b) { return truth(a) && truth(b) ? 1.0f : 0.0f; });
}
void mx_or(const KernelCall& call) {
    perComponent2(call, [](float a, float b) { return truth(a) || truth(b) ? 1.0f : 0.0f; });
}
void mx_xor(const KernelCall& call) {
    perComponent2(call, [](float a, float b) { return truth(a) != truth(b) ? 1.0f : 0.0f; });
}
void mx_not(const KernelCall& call) { perComponent1(call, [](float a) { return truth(a) ? 0.0f : 1.0f; }); }

const eval::KernelDefinition kKernels[] = {
    {"mx_ifgreater", mx_ifgreater},
    {"mx_ifgreatereq", mx_ifgreatereq},
    {"mx_ifequal", mx_ifequal},
    {"mx_switch", mx_switch, prepareSwitch},
    {"mx_and", mx_and},
    {"mx_or", mx_or},
    {"mx_xor", mx_xor},
    {"mx_not", mx_not},
};

const eval::KernelRegistration kRegistration(kKernels, sizeof(kKernels) / sizeof(kKernels[0]));

}  // namespace
}  // namespace mxkit::stdlib_cpu
