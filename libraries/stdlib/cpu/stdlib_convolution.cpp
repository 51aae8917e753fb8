// CPU kernels for the stdlib nodes that look at their neighbourhood: blur, heighttonormal, and bump (which
// the official library builds from heighttonormal and normalmap).
//
// The official GLSL differentiates in screen space (dFdx, dFdy). On the CPU the compiler evaluates the
// differentiated input a second and a third time, one texel further in u and in v
// (KernelDefinition::differentiatedInput), so a derivative is a forward difference per texel, as a GPU's
// is per pixel. docs/evaluator-convolution.md lists what this means for a bake.

#include <cmath>

#include "kernel_loops.h"

namespace mxkit::stdlib_cpu {
namespace {

// blur: every official implementation (genglsl, genosl, genmdl, genmsl, genslang) passes `in` through,
// whatever `size` and `filtertype` say, so a bake matches what renderers show.
void mx_blur(const KernelCall& call) {
    const InPort& in = call.in(0);
    const OutPort& out = call.out();
    for (int c = 0; c < out.components; ++c) {
        const float* pi = in.component(c);
        float* po = out.component(c);
        for (int i = 0; i < call.count; ++i) po[i] = pi[i];
    }
}

// The tangent-space normal of a height field, encoded in [0, 1], as mx_heighttonormal_vector3.glsl computes
// it: a tangent (du, 0, dH/dx) and bitangent (0, dv, dH/dy) with the height gradient scaled by 1/16 (parity
// with a Sobel filter); their cross product, made to face +z.
inline void heightToNormal(float h, float hu, float hv, float scale, float du, float dv, float n[3]) {
    const float k = scale * (1.0f / 16.0f);
    const float dhx = (hu - h) * k;
    const float dhy = (hv - h) * k;
    n[0] = -dhx * dv;
    n[1] = -du * dhy;
    n[2] = du * dv;
    const float len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (len2 < 1e-16f) {
        n[0] = 0.0f;
        n[1] = 0.0f;
        n[2] = 1.0f;
    } else if (n[2] < 0.0f) {
        for (int c = 0; c < 3; ++c) n[c] = -n[c];
    }
    const float inv = 1.0f / std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int c = 0; c < 3; ++c) n[c] = n[c] * inv * 0.5f + 0.5f;
}

// Ports: in, scale, texcoord, then `in` one texel further in u and in v.
void mx_heighttonormal(const KernelCall& call) {
    const float* h = call.in(0).component(0);
    const float* scale = call.in(1).component(0);
    const float* hu = call.in(3).component(0);
    const float* hv = call.in(4).component(0);
    const float du = call.geometry->texelSize[0], dv = call.geometry->texelSize[1];
    const OutPort& out = call.out();
    for (int i = 0; i < call.count; ++i) {
        float n[3];
        heightToNormal(h[i], hu[i], hv[i], scale[i], du, dv, n);
        for (int c = 0; c < 3; ++c) out.component(c)[i] = n[c];
    }
}

// Ports: height, scale, normal, tangent, bitangent, then `height` one texel further in u and in v.
// The official graph: heighttonormal of the height (scale 1), then normalmap with the bump's scale.
void mx_bump(const KernelCall& call) {
    const float* h = call.in(0).component(0);
    const float* scale = call.in(1).component(0);
    const InPort& N = call.in(2);
    const InPort& T = call.in(3);
    const InPort& B = call.in(4);
    const float* hu = call.in(5).component(0);
    const float* hv = call.in(6).component(0);
    const float du = call.geometry->texelSize[0], dv = call.geometry->texelSize[1];
    const OutPort& out = call.out();
    for (int i = 0; i < call.count; ++i) {
        float n[3];
        heightToNormal(h[i], hu[i], hv[i], 1.0f, du, dv, n);
        float v[3] = {n[0] * 2.0f - 1.0f, n[1] * 2.0f - 1.0f, n[2] * 2.0f - 1.0f};
        float r[3];
        for (int c = 0; c < 3; ++c)
            r[c] = T.at(c, i) * v[0] * scale[i] + B.at(c, i) * v[1] * scale[i] + N.at(c, i) * v[2];
        const float len2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
        const float inv = len2 > 0.0f ? 1.0f / std::sqrt(len2) : 0.0f;
        for (int c = 0; c < 3; ++c) out.component(c)[i] = r[c] * inv;
    }
}

const eval::KernelDefinition kKernels[] = {
    {"mx_blur", mx_blur},
    {"mx_heighttonormal", mx_heighttonormal, nullptr, false, 0},
    {"mx_bump", mx_bump, nullptr, false, 0},
};

const eval::KernelRegistration kRegistration(kKernels, sizeof(kKernels) / sizeof(kKernels[0]));

}  // namespace
}  // namespace mxkit::stdlib_cpu
