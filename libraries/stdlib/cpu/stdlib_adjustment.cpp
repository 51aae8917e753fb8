// Native CPU kernels for the stdlib "adjustment" nodegroup: remap, smoothstep, luminance, rgbtohsv,
// hsvtorgb and colorcorrect.
//
// One kernel per node serves every type variant: the component count of `in` gives the value type
// (float, vector2/3/4, color3/4) and a one-component range input marks the "FA" variants (color3FA, ...),
// whose float bounds apply to every component. Numerics follow the official genglsl implementations; where
// they differ from the specification's prose, docs/evaluator-color-and-adjustment.md says how.
//
// Not here: contrast, range, hsvadjust and saturate (supplemental nodes that the official library implements
// as nodegraphs; the compiler expands them).

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "mxkit/eval/kernel.h"

namespace mxkit::eval {
namespace {

// Component c of a port that is either per-component or a single float shared by all components.
inline const float* channel(const InPort& port, int c) { return port.component(port.components == 1 ? 0 : c); }

// remap: outlow + (in - inlow) * (outhigh - outlow) / (inhigh - inlow), evaluated in that order.
void mx_remap(const KernelCall& call) {
    const OutPort& out = call.out();
    for (int c = 0; c < out.components; ++c) {
        const float* in = call.in(0).component(c);
        const float* inLow = channel(call.in(1), c);
        const float* inHigh = channel(call.in(2), c);
        const float* outLow = channel(call.in(3), c);
        const float* outHigh = channel(call.in(4), c);
        float* o = out.component(c);
        for (int i = 0; i < call.count; ++i)
            o[i] = outLow[i] + (in[i] - inLow[i]) * (outHigh[i] - outLow[i]) / (inHigh[i] - inLow[i]);
    }
}

// smoothstep: 1 at or above `high`, else 0 at or below `low`, else the Hermite curve 3t^2 - 2t^3 of
// t = (in - low) / (high - low). Testing `high` first makes low == high a step at `high`.
void mx_smoothstep(const KernelCall& call) {
    const OutPort& out = call.out();
    for (int c = 0; c < out.components; ++c) {
        const float* in = call.in(0).component(c);
        const float* low = channel(call.in(1), c);
        const float* high = channel(call.in(2), c);
        float* o = out.component(c);
        for (int i = 0; i < call.count; ++i) {
            const float x = in[i];
            if (x >= high[i]) {
                o[i] = 1.0f;
            } else if (x <= low[i]) {
                o[i] = 0.0f;
            } else {
                const float t = std::clamp((x - low[i]) / (high[i] - low[i]), 0.0f, 1.0f);
                o[i] = t * t * (3.0f - 2.0f * t);
            }
        }
    }
}

// Copies alpha through when the node is the color4 variant.
void copyAlpha(const KernelCall& call) {
    if (call.out().components == 4) std::copy_n(call.in(0).component(3), call.count, call.out().component(3));
}

// luminance: every colour channel becomes dot(rgb, lumacoeffs); alpha passes through.
void mx_luminance(const KernelCall& call) {
    const InPort& in = call.in(0);
    const InPort& k = call.in(1);
    const OutPort& out = call.out();
    float* r = out.component(0);
    for (int i = 0; i < call.count; ++i)
        r[i] = in.at(0, i) * k.at(0, i) + in.at(1, i) * k.at(1, i) + in.at(2, i) * k.at(2, i);
    std::copy_n(r, call.count, out.component(1));
    std::copy_n(r, call.count, out.component(2));
    copyAlpha(call);
}

// RGB -> HSV with H and S in [0, 1] (Foley & van Dam, as the official implementation): V is the largest
// channel, S the chroma over V (0 when V <= 0), H the sextant of the largest channel plus the signed
// distance of the other two over the chroma, divided by 6 and wrapped into [0, 1).
inline void rgbToHsv(float r, float g, float b, float& h, float& s, float& v) {
    const float lo = std::min(r, std::min(g, b));
    const float hi = std::max(r, std::max(g, b));
    const float chroma = hi - lo;
    v = hi;
    s = hi > 0.0f ? chroma / hi : 0.0f;
    if (s <= 0.0f) {
        h = 0.0f;
        return;
    }
    if (r >= hi)
        h = (g - b) / chroma;
    else if (g >= hi)
        h = 2.0f + (b - r) / chroma;
    else
        h = 4.0f + (r - g) / chroma;
    h *= 1.0f / 6.0f;
    if (h < 0.0f) h += 1.0f;
}

// HSV -> RGB, the inverse: S below 1e-4 is grey; otherwise H wraps into [0, 1), scales to six sextants, and
// the sextant index picks which of V, p = V(1-S), q = V(1-Sf), t = V(1-S(1-f)) goes to each channel.
inline void hsvToRgb(float h, float s, float v, float& r, float& g, float& b) {
    if (s < 0.0001f) {
        r = g = b = v;
        return;
    }
    h = 6.0f * (h - std::floor(h));
    const int sextant = static_cast<int>(std::trunc(h));
    const float f = h - static_cast<float>(sextant);
    const float p = v * (1.0f - s);
    const float q = v * (1.0f - s * f);
    const float t = v * (1.0f - s * (1.0f - f));
    switch (sextant) {
        case 0: r = v; g = t; b = p; break;
        case 1: r = q; g = v; b = p; break;
        case 2: r = p; g = v; b = t; break;
        case 3: r = p; g = q; b = v; break;
        case 4: r = t; g = p; b = v; break;
        default: r = v; g = p; b = q; break;
    }
}

void mx_rgbtohsv(const KernelCall& call) {
    const InPort& in = call.in(0);
    const OutPort& out = call.out();
    float* h = out.component(0);
    float* s = out.component(1);
    float* v = out.component(2);
    for (int i = 0; i < call.count; ++i) rgbToHsv(in.at(0, i), in.at(1, i), in.at(2, i), h[i], s[i], v[i]);
    copyAlpha(call);
}

void mx_hsvtorgb(const KernelCall& call) {
    const InPort& in = call.in(0);
    const OutPort& out = call.out();
    float* r = out.component(0);
    float* g = out.component(1);
    float* b = out.component(2);
    for (int i = 0; i < call.count; ++i) hsvToRgb(in.at(0, i), in.at(1, i), in.at(2, i), r[i], g[i], b[i]);
    copyAlpha(call);
}

// colorcorrect, as the official nodegraph chains it (inputs: in, hue, saturation, gamma, lift, gain,
// contrast, contrastpivot, exposure):
//   hsvadjust by (hue, 1, 1) -> saturate by `saturation` with the ACEScg luma coefficients (the saturate
//   default) -> range with only `gamma` set: sign(x) |x|^(1/gamma) -> lift: x (1 - lift) + lift -> x gain
//   -> contrast: (x - pivot) contrast + pivot -> x 2^exposure. Alpha passes through.
void mx_colorcorrect(const KernelCall& call) {
    constexpr float kLuma[3] = {0.2722287f, 0.6740818f, 0.0536895f};
    const InPort& in = call.in(0);
    const OutPort& out = call.out();
    float* rgb[3] = {out.component(0), out.component(1), out.component(2)};
    for (int i = 0; i < call.count; ++i) {
        const float hue = call.in(1).at(0, i);
        const float saturation = call.in(2).at(0, i);
        const float invGamma = 1.0f / call.in(3).at(0, i);
        const float lift = call.in(4).at(0, i);
        const float gain = call.in(5).at(0, i);
        const float contrast = call.in(6).at(0, i);
        const float pivot = call.in(7).at(0, i);
        const float exposure = std::pow(2.0f, call.in(8).at(0, i));

        float h, s, v, c[3];
        rgbToHsv(in.at(0, i), in.at(1, i), in.at(2, i), h, s, v);
        hsvToRgb(h + hue, s, v, c[0], c[1], c[2]);
        const float gray = c[0] * kLuma[0] + c[1] * kLuma[1] + c[2] * kLuma[2];
        for (int k = 0; k < 3; ++k) {
            float x = gray * (1.0f - saturation) + c[k] * saturation;
            const float sign = x > 0.0f ? 1.0f : (x < 0.0f ? -1.0f : 0.0f);
            x = std::pow(std::fabs(x), invGamma) * sign;
            x = x * (1.0f - lift) + lift;
            x = x * gain;
            x = (x - pivot) * contrast + pivot;
            rgb[k][i] = x * exposure;
        }
    }
    copyAlpha(call);
}

const KernelDefinition kAdjustmentKernels[] = {
    {"mx_remap", mx_remap},
    {"mx_smoothstep", mx_smoothstep},
    {"mx_luminance", mx_luminance},
    {"mx_rgbtohsv", mx_rgbtohsv},
    {"mx_hsvtorgb", mx_hsvtorgb},
    {"mx_colorcorrect", mx_colorcorrect},
};

const KernelRegistration kRegisterAdjustment(kAdjustmentKernels, std::size(kAdjustmentKernels));

}  // namespace
}  // namespace mxkit::eval
