#pragma once
// Loop shapes shared by the stdlib CPU kernels: components outside, lanes inside, so each inner loop is a
// straight run over `count` contiguous floats that the compiler vectorises.
//
// A port with one component while the output has more is broadcast (the "FA" variants: ND_add_color3FA,
// ND_clamp_vector3FA, ...), so one kernel serves every type variant of a per-component node.

#include <cmath>

#include "mxkit/eval/kernel.h"

namespace mxkit::stdlib_cpu {

using eval::InPort;
using eval::KernelCall;
using eval::OutPort;
using eval::kBatchSize;

// The component of `port` that pairs with output component `c`: the same one, or the only one.
inline const float* paired(const InPort& port, int c) {
    return port.component(port.components == 1 ? 0 : c);
}

template <class Op>
inline void perComponent1(const KernelCall& call, Op op) {
    const OutPort& out = call.out();
    const InPort& a = call.in(0);
    const int n = call.count;
    for (int c = 0; c < out.components; ++c) {
        const float* pa = paired(a, c);
        float* po = out.component(c);
        for (int i = 0; i < n; ++i) po[i] = op(pa[i]);
    }
}

template <class Op>
inline void perComponent2(const KernelCall& call, Op op) {
    const OutPort& out = call.out();
    const InPort& a = call.in(0);
    const InPort& b = call.in(1);
    const int n = call.count;
    for (int c = 0; c < out.components; ++c) {
        const float* pa = paired(a, c);
        const float* pb = paired(b, c);
        float* po = out.component(c);
        for (int i = 0; i < n; ++i) po[i] = op(pa[i], pb[i]);
    }
}

template <class Op>
inline void perComponent3(const KernelCall& call, Op op) {
    const OutPort& out = call.out();
    const InPort& a = call.in(0);
    const InPort& b = call.in(1);
    const InPort& d = call.in(2);
    const int n = call.count;
    for (int c = 0; c < out.components; ++c) {
        const float* pa = paired(a, c);
        const float* pb = paired(b, c);
        const float* pd = paired(d, c);
        float* po = out.component(c);
        for (int i = 0; i < n; ++i) po[i] = op(pa[i], pb[i], pd[i]);
    }
}

// Copies every component of `from` to `to` for the first `count` lanes (dot, transforms in one space, ...).
inline void copyPort(const InPort& from, const OutPort& to, int count) {
    for (int c = 0; c < to.components && c < from.components; ++c) {
        const float* src = from.component(c);
        float* dst = to.component(c);
        for (int i = 0; i < count; ++i) dst[i] = src[i];
    }
}

}  // namespace mxkit::stdlib_cpu
