// Native CPU kernels for the stdlib "compositing" nodegroup: premult and unpremult; the blend nodes plus,
// minus, difference, burn, dodge, screen and overlay; the merge nodes disjointover, in, mask, matte, out and
// over; the masking nodes inside and outside; and mix.
//
// One kernel per node serves every type variant: the component count of `fg` (or `in`) gives float, color3
// or color4 (and vectorN for mix), and mix's `mix` input is either one float for all components or one value
// per component (the mix_color3_color3, ... variants). Inputs arrive in the nodedef order: fg, bg, mix for
// blend, merge and mix nodes; in, mask for the masking nodes. Numerics follow the official genglsl
// implementations (their guards against division by zero included); docs/evaluator-color-and-adjustment.md
// lists where they differ from the specification's formulas.
//
// Not here: mix of surfaceshader, displacementshader and volumeshader (closures have no float registers).

#include <cmath>
#include <cstddef>

#include "mxkit/eval/kernel.h"

namespace mxkit::eval {
namespace {

// M_FLOAT_EPS of the official GLSL library: the burn and dodge guards against division by zero.
constexpr float kFloatEps = 1e-8f;

// ---- premult nodes (color4 only) ---------------------------------------------------------------------

void mx_premult(const KernelCall& call) {
    const InPort& in = call.in(0);
    const OutPort& out = call.out();
    const float* a = in.component(3);
    for (int c = 0; c < 3; ++c) {
        const float* x = in.component(c);
        float* o = out.component(c);
        for (int i = 0; i < call.count; ++i) o[i] = x[i] * a[i];
    }
    float* oa = out.component(3);
    for (int i = 0; i < call.count; ++i) oa[i] = a[i];
}

// rgb / a; a zero alpha gives 0, as OSL's division defines it (GLSL leaves it undefined).
void mx_unpremult(const KernelCall& call) {
    const InPort& in = call.in(0);
    const OutPort& out = call.out();
    const float* a = in.component(3);
    for (int c = 0; c < 3; ++c) {
        const float* x = in.component(c);
        float* o = out.component(c);
        for (int i = 0; i < call.count; ++i) o[i] = a[i] != 0.0f ? x[i] / a[i] : 0.0f;
    }
    float* oa = out.component(3);
    for (int i = 0; i < call.count; ++i) oa[i] = a[i];
}

// ---- blend nodes: the same operator on every channel, then mixed with bg by `mix` ----------------------

// Runs `op(fg, bg, mix)` per channel; `op` returns the already mixed value.
template <typename Op>
void blend(const KernelCall& call, Op op) {
    const float* m = call.in(2).component(0);
    const OutPort& out = call.out();
    for (int c = 0; c < out.components; ++c) {
        const float* f = call.in(0).component(c);
        const float* b = call.in(1).component(c);
        float* o = out.component(c);
        for (int i = 0; i < call.count; ++i) o[i] = op(f[i], b[i], m[i]);
    }
}

void mx_plus(const KernelCall& call) {
    blend(call, [](float f, float b, float m) { return m * (b + f) + (1.0f - m) * b; });
}

void mx_minus(const KernelCall& call) {
    blend(call, [](float f, float b, float m) { return m * (b - f) + (1.0f - m) * b; });
}

void mx_difference(const KernelCall& call) {
    blend(call, [](float f, float b, float m) { return m * std::fabs(b - f) + (1.0f - m) * b; });
}

// 1 - (1 - B) / F; an F within 1e-8 of zero gives 0 whatever `mix` is (the official guard).
void mx_burn(const KernelCall& call) {
    blend(call, [](float f, float b, float m) {
        return std::fabs(f) < kFloatEps ? 0.0f : m * (1.0f - (1.0f - b) / f) + (1.0f - m) * b;
    });
}

// B / (1 - F); an F within 1e-8 of one gives 0 whatever `mix` is (the official guard).
void mx_dodge(const KernelCall& call) {
    blend(call, [](float f, float b, float m) {
        return std::fabs(1.0f - f) < kFloatEps ? 0.0f : m * (b / (1.0f - f)) + (1.0f - m) * b;
    });
}

void mx_screen(const KernelCall& call) {
    blend(call, [](float f, float b, float m) { return m * (1.0f - (1.0f - f) * (1.0f - b)) + (1.0f - m) * b; });
}

// 2FB for B < 0.5, 1 - 2(1 - F)(1 - B) for B >= 0.5, then mix(bg, result, mix).
void mx_overlay(const KernelCall& call) {
    blend(call, [](float f, float b, float m) {
        const float r = b >= 0.5f ? 1.0f - (1.0f - b) * (1.0f - f) * 2.0f : f * b * 2.0f;
        return b * (1.0f - m) + r * m;
    });
}

// ---- merge nodes (color4): alpha-driven compositing of fg over bg, mixed with bg -----------------------

// F + B if f + b <= 1, else F + B (1 - f) / b (0 when b is within 1e-8 of zero); alpha min(f + b, 1).
void mx_disjointover(const KernelCall& call) {
    const InPort& fg = call.in(0);
    const InPort& bg = call.in(1);
    const float* m = call.in(2).component(0);
    const OutPort& out = call.out();
    const float* fa = fg.component(3);
    const float* ba = bg.component(3);
    for (int c = 0; c < 3; ++c) {
        const float* f = fg.component(c);
        const float* b = bg.component(c);
        float* o = out.component(c);
        for (int i = 0; i < call.count; ++i) {
            float r;
            if (fa[i] + ba[i] <= 1.0f)
                r = f[i] + b[i];
            else if (std::fabs(ba[i]) < kFloatEps)
                r = 0.0f;
            else
                r = f[i] + b[i] * ((1.0f - fa[i]) / ba[i]);
            o[i] = r * m[i] + (1.0f - m[i]) * b[i];
        }
    }
    float* oa = out.component(3);
    for (int i = 0; i < call.count; ++i) {
        const float sum = fa[i] + ba[i];
        oa[i] = (sum < 1.0f ? sum : 1.0f) * m[i] + (1.0f - m[i]) * ba[i];
    }
}

// All four channels of `source` scaled by a per-lane factor, then mixed with bg: (source k) mix + bg (1-mix).
template <typename Factor>
void scaledMerge(const KernelCall& call, const InPort& source, Factor factor) {
    const float* m = call.in(2).component(0);
    const OutPort& out = call.out();
    for (int c = 0; c < 4; ++c) {
        const float* s = source.component(c);
        const float* b = call.in(1).component(c);
        float* o = out.component(c);
        for (int i = 0; i < call.count; ++i) o[i] = s[i] * factor(i) * m[i] + b[i] * (1.0f - m[i]);
    }
}

// F b (alpha f b)
void mx_in(const KernelCall& call) {
    const float* ba = call.in(1).component(3);
    scaledMerge(call, call.in(0), [ba](int i) { return ba[i]; });
}

// B f (alpha b f)
void mx_mask(const KernelCall& call) {
    const float* fa = call.in(0).component(3);
    scaledMerge(call, call.in(1), [fa](int i) { return fa[i]; });
}

// F (1 - b) (alpha f (1 - b))
void mx_out(const KernelCall& call) {
    const float* ba = call.in(1).component(3);
    scaledMerge(call, call.in(0), [ba](int i) { return 1.0f - ba[i]; });
}

// F f + B (1 - f) (alpha f + b (1 - f))
void mx_matte(const KernelCall& call) {
    const InPort& fg = call.in(0);
    const InPort& bg = call.in(1);
    const float* m = call.in(2).component(0);
    const float* fa = fg.component(3);
    const OutPort& out = call.out();
    for (int c = 0; c < 4; ++c) {
        const float* f = fg.component(c);
        const float* b = bg.component(c);
        float* o = out.component(c);
        // The colour channels weight F by f; alpha adds f itself.
        const bool alpha = c == 3;
        for (int i = 0; i < call.count; ++i) {
            const float r = (alpha ? fa[i] : f[i] * fa[i]) + b[i] * (1.0f - fa[i]);
            o[i] = r * m[i] + b[i] * (1.0f - m[i]);
        }
    }
}

// F + B (1 - f) (alpha f + b (1 - f))
void mx_over(const KernelCall& call) {
    const InPort& fg = call.in(0);
    const InPort& bg = call.in(1);
    const float* m = call.in(2).component(0);
    const float* fa = fg.component(3);
    const OutPort& out = call.out();
    for (int c = 0; c < 4; ++c) {
        const float* f = fg.component(c);
        const float* b = bg.component(c);
        float* o = out.component(c);
        for (int i = 0; i < call.count; ++i) o[i] = (f[i] + b[i] * (1.0f - fa[i])) * m[i] + b[i] * (1.0f - m[i]);
    }
}

// ---- masking nodes ---------------------------------------------------------------------------------

void mx_inside(const KernelCall& call) {
    const float* mask = call.in(1).component(0);
    const OutPort& out = call.out();
    for (int c = 0; c < out.components; ++c) {
        const float* x = call.in(0).component(c);
        float* o = out.component(c);
        for (int i = 0; i < call.count; ++i) o[i] = x[i] * mask[i];
    }
}

void mx_outside(const KernelCall& call) {
    const float* mask = call.in(1).component(0);
    const OutPort& out = call.out();
    for (int c = 0; c < out.components; ++c) {
        const float* x = call.in(0).component(c);
        float* o = out.component(c);
        for (int i = 0; i < call.count; ++i) o[i] = x[i] * (1.0f - mask[i]);
    }
}

// ---- mix -----------------------------------------------------------------------------------------

// bg (1 - m) + fg m, with m one float for all components or one per component.
void mx_mix(const KernelCall& call) {
    const InPort& mix = call.in(2);
    const OutPort& out = call.out();
    for (int c = 0; c < out.components; ++c) {
        const float* f = call.in(0).component(c);
        const float* b = call.in(1).component(c);
        const float* m = mix.component(mix.components == 1 ? 0 : c);
        float* o = out.component(c);
        for (int i = 0; i < call.count; ++i) o[i] = b[i] * (1.0f - m[i]) + f[i] * m[i];
    }
}

const KernelDefinition kCompositingKernels[] = {
    {"mx_premult", mx_premult},
    {"mx_unpremult", mx_unpremult},
    {"mx_plus", mx_plus},
    {"mx_minus", mx_minus},
    {"mx_difference", mx_difference},
    {"mx_burn", mx_burn},
    {"mx_dodge", mx_dodge},
    {"mx_screen", mx_screen},
    {"mx_overlay", mx_overlay},
    {"mx_disjointover", mx_disjointover},
    {"mx_in", mx_in},
    {"mx_mask", mx_mask},
    {"mx_matte", mx_matte},
    {"mx_out", mx_out},
    {"mx_over", mx_over},
    {"mx_inside", mx_inside},
    {"mx_outside", mx_outside},
    {"mx_mix", mx_mix},
};

const KernelRegistration kRegisterCompositing(kCompositingKernels, std::size(kCompositingKernels));

}  // namespace
}  // namespace mxkit::eval
