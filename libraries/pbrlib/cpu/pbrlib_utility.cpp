// Native CPU kernels for pbrlib's data-typed utility nodes: the ones that turn artist parameters into the
// values BSDFs take (roughness pairs, complex IOR, hair absorption and roughness) and blackbody. The BSDF,
// EDF, VDF and shader nodes themselves are closures, which the cpu target does not evaluate
// (libraries/targets/targets_defs.mtlx).
//
// One kernel per node, `mx_<node>`. Each follows the official genglsl implementation; where genosl computes
// something else, the difference is named at the kernel. glossiness_anisotropy is a nodegraph
// (pbrlib_ng.mtlx).

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "mxkit/eval/kernel.h"

namespace mxkit::eval {
namespace {

// M_FLOAT_EPS of the official GLSL library: the smallest roughness a roughness node gives.
constexpr float kFloatEps = 1e-8f;

float clampRoughness(float squared) { return std::clamp(squared, kFloatEps, 1.0f); }

// Inputs: roughness, anisotropy. Squares the roughness, then stretches it along x and shrinks it along y by
// sqrt(1 - anisotropy), anisotropy clamped to [0, 0.98]; x is capped at 1. No anisotropy (<= 0) leaves x = y.
void mx_roughness_anisotropy(const KernelCall& call) {
    const OutPort& out = call.out();
    for (int i = 0; i < call.count; ++i) {
        const float roughness = call.in(0).at(0, i);
        const float anisotropy = call.in(1).at(0, i);
        const float alpha = clampRoughness(roughness * roughness);
        float x = alpha, y = alpha;
        if (anisotropy > 0.0f) {
            const float aspect = std::sqrt(1.0f - std::min(anisotropy, 0.98f));
            x = std::min(alpha / aspect, 1.0f);
            y = alpha * aspect;
        }
        out.component(0)[i] = x;
        out.component(1)[i] = y;
    }
}

// Inputs: roughness (vector2). Each component squared and clamped to [eps, 1]. (genosl gives y = x for a
// negative y; genglsl, followed here, squares it like x.)
void mx_roughness_dual(const KernelCall& call) {
    const OutPort& out = call.out();
    for (int c = 0; c < 2; ++c) {
        const float* r = call.in(0).component(c);
        float* o = out.component(c);
        for (int i = 0; i < call.count; ++i) o[i] = clampRoughness(r[i] * r[i]);
    }
}

// The chromaticity (x, y) of a blackbody at temperature t (Kelvin, within [1667, 25000]): the cubic
// approximations of the Planckian locus, in 1000/t for x and in x for y, with their breaks at 2222 K and
// 4000 K.
void planckianLocus(float t, float& x, float& y) {
    const float u = 1000.0f / t;
    const float u2 = u * u, u3 = u2 * u;
    x = t < 4000.0f ? -0.2661239f * u3 - 0.2343580f * u2 + 0.8776956f * u + 0.179910f
                    : -3.0258469f * u3 + 2.1070379f * u2 + 0.2226347f * u + 0.240390f;
    const float x2 = x * x, x3 = x2 * x;
    if (t < 2222.0f) y = -1.1063814f * x3 - 1.34811020f * x2 + 2.18555832f * x - 0.20219683f;
    else if (t < 4000.0f) y = -0.9549476f * x3 - 1.37418593f * x2 + 2.09137015f * x - 0.16748867f;
    else y = 3.0817580f * x3 - 5.87338670f * x2 + 3.75112997f * x - 0.37001483f;
}

// Inputs: temperature. The colour of the blackbody's chromaticity at luminance Y = 1, in Rec.709 primaries,
// negative components cut to 0; the temperature is clamped to the approximation's range. (genosl uses
// Planck's law itself, normalised to unit luminance, and reaches below 1667 K; genglsl, followed here, is
// the closed form.)
void mx_blackbody(const KernelCall& call) {
    // CIE XYZ to linear Rec.709, rows.
    constexpr float kXyzToRgb[3][3] = {{3.2406f, -1.5372f, -0.4986f}, {-0.9689f, 1.8758f, 0.0415f}, {0.0557f, -0.2040f, 1.0570f}};
    const OutPort& out = call.out();
    for (int i = 0; i < call.count; ++i) {
        const float t = std::clamp(call.in(0).at(0, i), 1667.0f, 25000.0f);
        float x, y;
        planckianLocus(t, x, y);
        if (y <= 0.0f) {  // no chromaticity to divide by: white, as genglsl gives
            for (int c = 0; c < 3; ++c) out.component(c)[i] = 1.0f;
            continue;
        }
        const float xyz[3] = {x / y, 1.0f, (1.0f - x - y) / y};
        for (int c = 0; c < 3; ++c) {
            const float v = kXyzToRgb[c][0] * xyz[0] + kXyzToRgb[c][1] * xyz[1] + kXyzToRgb[c][2] * xyz[2];
            out.component(c)[i] = std::max(v, 0.0f);
        }
    }
}

// Inputs: reflectivity, edge_color; outputs: ior, extinction. Gulbrandsen's artist-friendly metallic
// Fresnel, per component: with r the reflectivity clamped to [0, 0.99] and g the edge colour clamped to
// [0, 1], n = lerp((1 + sqrt r) / (1 - sqrt r), (1 - r) / (1 + r), g) and
// k = sqrt(max(((n + 1)^2 r - (n - 1)^2) / (1 - r), 0)). (genosl leaves the edge colour unclamped.)
void mx_artistic_ior(const KernelCall& call) {
    const OutPort& ior = call.out(0);
    const OutPort& extinction = call.out(1);
    for (int c = 0; c < 3; ++c) {
        const float* reflectivity = call.in(0).component(c);
        const float* edge = call.in(1).component(c);
        for (int i = 0; i < call.count; ++i) {
            const float r = std::clamp(reflectivity[i], 0.0f, 0.99f);
            const float g = std::clamp(edge[i], 0.0f, 1.0f);
            const float rootR = std::sqrt(r);
            const float nMin = (1.0f - r) / (1.0f + r);
            const float nMax = (1.0f + rootR) / (1.0f - rootR);
            const float n = nMax * (1.0f - g) + nMin * g;
            const float k2 = ((n + 1.0f) * (n + 1.0f) * r - (n - 1.0f) * (n - 1.0f)) / (1.0f - r);
            ior.component(c)[i] = n;
            extinction.component(c)[i] = std::sqrt(std::max(k2, 0.0f));
        }
    }
}

// Inputs: melanin_concentration, melanin_redness, eumelanin_color, pheomelanin_color. d'Eon's melanin
// model: the melanin amount -log(max(1 - concentration, 1e-4)) splits by redness into pheomelanin and
// eumelanin, each weighting its pigment's absorption -log(color); the sum is cut to >= 0.
void mx_deon_hair_absorption_from_melanin(const KernelCall& call) {
    const OutPort& out = call.out();
    for (int i = 0; i < call.count; ++i) {
        const float melanin = -std::log(std::max(1.0f - call.in(0).at(0, i), 0.0001f));
        const float redness = call.in(1).at(0, i);
        const float eumelanin = melanin * (1.0f - redness);
        const float pheomelanin = melanin * redness;
        for (int c = 0; c < 3; ++c) {
            const float sigma = eumelanin * -std::log(call.in(2).at(c, i)) + pheomelanin * -std::log(call.in(3).at(c, i));
            out.component(c)[i] = std::max(sigma, 0.0f);
        }
    }
}

// Inputs: color, azimuthal_roughness. Chiang et al.'s inversion of the hair colour for the absorption
// coefficient: (log(clamp(color, 0.001, 1)) / f(b))^2, with f a quintic in the azimuthal roughness b.
void mx_chiang_hair_absorption_from_color(const KernelCall& call) {
    const OutPort& out = call.out();
    for (int i = 0; i < call.count; ++i) {
        const float b = call.in(1).at(0, i);
        const float b2 = b * b, b4 = b2 * b2;
        const float f = 5.969f - 0.215f * b + 2.532f * b2 - 10.73f * b2 * b + 5.574f * b4 + 0.245f * b4 * b;
        for (int c = 0; c < 3; ++c) {
            const float sigma = std::log(std::clamp(call.in(0).at(c, i), 0.001f, 1.0f)) / f;
            out.component(c)[i] = sigma * sigma;
        }
    }
}

// Inputs: longitudinal, azimuthal, scale_TT, scale_TRT; outputs: roughness_R, roughness_TT, roughness_TRT,
// each (longitudinal variance v, azimuthal scale s). With l and a the roughnesses clamped to [0.001, 1]:
// v = (0.726 l + 0.812 l^2 + 3.7 l^20)^2 and s = 0.265 a + 1.194 a^2 + 5.372 a^22; the TT and TRT lobes
// scale v by the square of their scale input. (genosl has no implementation: it returns zeros.)
void mx_chiang_hair_roughness(const KernelCall& call) {
    for (int i = 0; i < call.count; ++i) {
        const float l = std::clamp(call.in(0).at(0, i), 0.001f, 1.0f);
        const float a = std::clamp(call.in(1).at(0, i), 0.001f, 1.0f);
        const float sqrtV = 0.726f * l + 0.812f * l * l + 3.7f * std::pow(l, 20.0f);
        const float v = sqrtV * sqrtV;
        const float s = 0.265f * a + 1.194f * a * a + 5.372f * std::pow(a, 22.0f);
        const float scaleTT = call.in(2).at(0, i);
        const float scaleTRT = call.in(3).at(0, i);
        const float lobes[3] = {v, v * scaleTT * scaleTT, v * scaleTRT * scaleTRT};
        for (int o = 0; o < 3; ++o) {
            call.out(o).component(0)[i] = lobes[o];
            call.out(o).component(1)[i] = s;
        }
    }
}

const KernelDefinition kPbrUtilityKernels[] = {
    {"mx_roughness_anisotropy", mx_roughness_anisotropy},
    {"mx_roughness_dual", mx_roughness_dual},
    {"mx_blackbody", mx_blackbody},
    {"mx_artistic_ior", mx_artistic_ior},
    {"mx_deon_hair_absorption_from_melanin", mx_deon_hair_absorption_from_melanin},
    {"mx_chiang_hair_absorption_from_color", mx_chiang_hair_absorption_from_color},
    {"mx_chiang_hair_roughness", mx_chiang_hair_roughness},
};

const KernelRegistration kRegisterPbrUtility(kPbrUtilityKernels, std::size(kPbrUtilityKernels));

}  // namespace
}  // namespace mxkit::eval
