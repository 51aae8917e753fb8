// Kernels of the stdlib procedural nodes: constant, ramplr/ramptb, splitlr/splittb, ramp and ramp_gradient,
// checkerboard, line, circle, cloverleaf, hexagon, grid, crosshatch, tiledcircles/cloverleafs/hexagons and
// flake2d/3d. Most of these are node graphs in the official library; each kernel computes what its graph
// computes, node for node, in float. The pattern for one point (*what*) is a small function at the top; the
// kernels below (*how*) loop over the lanes.

#include <algorithm>
#include <cmath>

#include "mxkit/eval/kernel.h"
#include "noise_functions.h"

namespace mxkit::stdlib {
namespace {

using eval::InPort;
using eval::KernelCall;
using eval::kBatchSize;
using noise::V2;
using noise::V3;

// ---- the patterns at one point ---------------------------------------------------------------------------

// GLSL's clamp(), with NaN going to `low` as on GPUs (fmin/fmax semantics).
inline float clampf(float x, float low, float high) { return std::fmin(std::fmax(x, low), high); }
// GLSL's mod(): x - y * floor(x / y).
inline float glslMod(float x, float y) { return x - y * std::floor(x / y); }
// GLSL's mix(): a (1 - t) + b t.
inline float mixf(float a, float b, float t) { return a * (1.0f - t) + b * t; }

// <smoothstep> as the stdlib implements it: 0 at or below low, 1 at or above high, Hermite in between.
inline float smoothstepNode(float x, float low, float high) {
    if (x >= high) return 1.0f;
    if (x <= low) return 0.0f;
    float t = clampf((x - low) / (high - low), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// The split matte's mx_aastep(center, value): a smoothstep across the screen-space filter width. Kernels have
// no derivatives, so the width is 0 and the matte is a step, 1 from the centre on.
inline float splitStep(float center, float value) { return value >= center ? 1.0f : 0.0f; }

// <circle>: 1 inside or on the circle, else 0.
inline float circle(V2 uv, V2 center, float radius) {
    float dx = uv.x - center.x, dy = uv.y - center.y;
    return (dx * dx + dy * dy) > radius * radius ? 0.0f : 1.0f;
}

// <line>: 1 within `radius` of the segment point1..point2 (both shifted by `center`), else 0.
inline float line(V2 uv, V2 center, float radius, V2 p1, V2 p2) {
    V2 pa{uv.x - center.x - p1.x, uv.y - center.y - p1.y};
    V2 ba{p2.x - p1.x, p2.y - p1.y};
    float h = clampf((pa.x * ba.x + pa.y * ba.y) / (ba.x * ba.x + ba.y * ba.y), 0.0f, 1.0f);
    float dx = pa.x - ba.x * h, dy = pa.y - ba.y * h;
    return std::sqrt(dx * dx + dy * dy) > radius ? 0.0f : 1.0f;
}

// <cloverleaf>: four circles of `radius` around the doubled centre, sampled at the doubled point shifted by
// +-radius along each axis.
inline float cloverleaf(V2 uv, V2 center, float radius) {
    V2 s{uv.x + uv.x, uv.y + uv.y};
    V2 c{center.x + center.x, center.y + center.y};
    float a = std::max(circle({s.x + radius, s.y}, c, radius), circle({s.x - radius, s.y}, c, radius));
    float b = std::max(circle({s.x, s.y - radius}, c, radius), circle({s.x, s.y + radius}, c, radius));
    return std::max(a, b);
}

// <hexagon> as its graph computes it: fold |delta| (axes swapped) by two mirror lines, clamp along the edge,
// and report 1 where the folded point's x + y is not positive.
inline float hexagon(V2 uv, V2 center, float radius) {
    const float kx = -0.866025f, ky = 0.5f, kz = 0.57735f;
    V2 p{std::fabs(uv.y - center.y), std::fabs(uv.x - center.x)};
    float m1 = std::min(kx * p.x + ky * p.y, 0.0f);
    V2 p1{p.x - kx * m1 * 2.0f, p.y - ky * m1 * 2.0f};
    float m2 = std::min(-kx * p1.x + ky * p1.y, 0.0f);
    V2 p2{p1.x - -kx * m2 * 2.0f, p1.y - ky * m2 * 2.0f};
    float edge = clampf(p2.x, -kz * radius, kz * radius);
    V2 p3{p2.x - edge, p2.y - radius};
    return std::sqrt(p3.x * 1.0f + p3.y * 1.0f) > 0.0f ? 0.0f : 1.0f;
}

// The shared front of the tiled patterns: texcoord * uvtiling - uvoffset.
inline V2 tiled(V2 uv, V2 tiling, V2 offset) { return {uv.x * tiling.x - offset.x, uv.y * tiling.y - offset.y}; }

// <grid>: white lines of `thickness` at the tile edges; staggered rows shift by half a tile on odd rows.
inline float grid(V2 t, float thickness, bool staggered) {
    float modY = glslMod(t.y, 1.0f);
    float shift = glslMod(t.y, 2.0f) > 1.0f ? 0.5f : 0.0f;
    float modX = glslMod(staggered ? t.x + shift : t.x, 1.0f);
    float size = 1.0f - thickness;
    float xIn = std::fabs(modX * 2.0f - 1.0f) > size ? 0.0f : 1.0f;
    float yIn = std::fabs(modY * 2.0f - 1.0f) > size ? 0.0f : 1.0f;
    return 1.0f - std::min(xIn, yIn);
}

// <crosshatch>: both diagonals of each tile, as lines of radius `thickness` in the tile's [-1, 1] square.
inline float crosshatch(V2 t, float thickness, bool staggered) {
    float modY = glslMod(t.y, 1.0f);
    float shift = glslMod(t.y, 2.0f) > 1.0f ? 0.5f : 0.0f;
    float modX = glslMod(staggered ? t.x + shift : t.x, 1.0f);
    V2 s{modX * 2.0f - 1.0f, modY * 2.0f - 1.0f};
    const V2 origin{0.0f, 0.0f};
    float d1 = line(s, origin, thickness, {1.0f, 1.0f}, {-1.0f, -1.0f});
    float d2 = line(s, origin, thickness, {-1.0f, 1.0f}, {1.0f, -1.0f});
    return std::max(d1, d2);
}

// The row periods the official graphs use: sqrt(3) / 2 (written 0.866025, period 1.73205) for circles and
// hexagons, 0.5 (period 1) for cloverleafs.
constexpr float kTriangleRow = 0.866025f;
constexpr float kTriangleRowPeriod = 1.73205f;
constexpr float kSquareRow = 0.5f;

// The tiled shapes: the regular tiling places one shape of radius `size` in each tile's [-1, 1] square; the
// staggered tiling samples three shapes of radius size / 2 in rows of height `row`, alternate rows shifted by
// half a tile. (The graphs write the row and its period as separate constants; both are reproduced.)
template <float (*Shape)(V2, V2, float), bool Triangle>
inline float tiledShape(V2 t, float size, bool staggered) {
    const V2 origin{0.0f, 0.0f};
    if (!staggered) return Shape({glslMod(t.x, 1.0f) * 2.0f - 1.0f, glslMod(t.y, 1.0f) * 2.0f - 1.0f}, origin, size);
    const float row = Triangle ? kTriangleRow : kSquareRow;
    const float period = Triangle ? kTriangleRowPeriod : 1.0f;
    float shift = glslMod(t.y, period) > row ? 0.5f : 0.0f;
    float mx = glslMod(t.x + shift, 1.0f);
    float my = glslMod(t.y, row);
    float half = size / 2.0f;
    float a = std::max(Shape({mx, my}, origin, half), Shape({1.0f - mx, my}, origin, half));
    return std::max(a, Shape({mx - 0.5f, row - my}, origin, half));
}

// <ramp_gradient>: one interval of a multi-interval ramp. Returns prev where x is at or before interval1 or
// the interval is beyond num_intervals; inside, blends color1 -> color2 by `interpolation` (0 linear, 1
// smooth, 2 step at interval2; anything else gives 0 as an unconnected <switch> input).
struct Color4 {
    float c[4];
};

inline float switchIndex(float which) {
    // <switch> picks in1 for which < 1, in2 for which < 2, ...: the 0-based input index, as a float.
    return std::floor(std::max(which, 0.0f));
}

inline Color4 rampGradient(float x, float i1, float i2, const Color4& c1, const Color4& c2, float interpolation,
                           const Color4& prev, float intervalNum, float numIntervals) {
    if (intervalNum > numIntervals) return prev;
    if (!(x > i1)) return prev;
    Color4 r{};
    float sel = switchIndex(interpolation);
    if (sel <= 1.0f) {
        float t = sel == 0.0f ? (clampf(x, i1, i2) - i1) * (1.0f - 0.0f) / (i2 - i1) + 0.0f : smoothstepNode(x, i1, i2);
        for (int k = 0; k < 4; ++k) r.c[k] = mixf(c1.c[k], c2.c[k], t);
    } else if (sel == 2.0f) {
        r = i2 > x ? c1 : c2;
    }
    return r;
}

// The coordinate a <ramp> of `type` reads: 0 u, 1 angle around the centre, 2 distance from the centre, 3
// box distance; anything else 0.
inline float rampCoordinate(V2 uv, float type) {
    float which = switchIndex(type);
    V2 d{uv.x - 0.5f, uv.y - 0.5f};
    if (which == 0.0f) return uv.x;
    if (which == 1.0f) return std::atan2(d.x, d.y) / 6.28319f + 0.5f;
    if (which == 2.0f) {
        float x = d.x * 1.414f, y = d.y * 1.414f;
        return std::sqrt(x * x + y * y);
    }
    if (which == 3.0f) {
        float ax = std::fabs(d.x), ay = std::fabs(d.y);
        return ax > ay ? ax * 2.0f : ay * 2.0f;
    }
    return 0.0f;
}

// ---- flakes ----------------------------------------------------------------------------------------------

struct Flake {
    float id = 0.0f, rand = 0.0f, presence = 0.0f;
    V3 normal{0.0f, 0.0f, 0.0f};
};

// A random rotation from three uniform numbers (Arvo, "Fast Random Rotation Matrices", Graphics Gems III),
// applied to p.
inline V3 rotateFlake(V3 p, V3 i) {
    const float twoPi = 6.28318530717958647692f;
    float theta = twoPi * i.x, phi = twoPi * i.y, z = i.z * 2.0f;
    float r = std::sqrt(z);
    float vx = std::sin(phi) * r, vy = std::cos(phi) * r, vz = std::sqrt(2.0f - z);
    float st = std::sin(theta), ct = std::cos(theta);
    float sx = vx * ct - vy * st, sy = vx * st + vy * ct;
    // Rows of the matrix the shader builds column by column.
    return {(vx * sx - ct) * p.x + (vy * sx + st) * p.y + (vz * sx) * p.z,
            (vx * sy - st) * p.x + (vy * sy - ct) * p.y + (vz * sy) * p.z,
            (vx * vz) * p.x + (vy * vz) * p.y + (1.0f - z) * p.z};
}

// The flake probability giving an observed coverage density x: a fitted rational curve.
inline float flakeProbability(float x) {
    float xx = x * x;
    return (-26.19771808f * xx + 26.39663835f * x) /
           (85.53857017f * xx * x + -102.35069432f * xx + -101.42634862f * x + 118.45082288f);
}

inline Flake flake(float size, float roughness, float coverage, V3 position, V3 n, V3 t, V3 b) {
    using namespace noise;
    const float probability = flakeProbability(clampf(coverage, 0.0f, 1.0f));
    const float diameter = 1.5f / std::sqrt(3.0f);
    V3 P{position.x / size, position.y / size, position.z / size};
    V3 base{std::floor(P.x), std::floor(P.y), std::floor(P.z)};
    float bestPriority = 0.0f;
    V3 bestCell{0.0f, 0.0f, 0.0f};
    for (int i = -1; i < 2; ++i)
        for (int j = -1; j < 2; ++j)
            for (int k = -1; k < 2; ++k) {
                V3 cellPos{base.x + static_cast<float>(i), base.y + static_cast<float>(j), base.z + static_cast<float>(k)};
                V3 pp{P.x - cellPos.x - 0.5f, P.y - cellPos.y - 0.5f, P.z - cellPos.z - 0.5f};
                if (pp.x * pp.x + pp.y * pp.y + pp.z * pp.z >= diameter * diameter * 3.0f) continue;
                if (cell(cellPos) > probability) continue;
                float priority = cell(cellPos, 3.0f);
                if (priority < bestPriority) continue;
                pp = rotateFlake(pp, cell3(cellPos));
                if (std::fabs(pp.x) <= diameter && std::fabs(pp.y) <= diameter && std::fabs(pp.z) <= diameter) {
                    bestPriority = priority;
                    bestCell = cellPos;
                }
            }
    Flake f;
    if (bestPriority <= 0.0f) {
        f.normal = n;
        return f;
    }
    V3 rnd = cell3(bestCell, 2.0f);
    f.rand = rnd.z;
    f.id = static_cast<float>(static_cast<int>(rnd.z * 16777215.0f));
    f.presence = bestPriority;
    const float phi = 6.28318530717958647692f * rnd.x;
    float tanTheta = roughness * roughness * std::sqrt(rnd.y) / std::sqrt(1.0f - rnd.y);  // GGX
    float sinTheta = tanTheta / std::sqrt(1.0f + tanTheta * tanTheta);
    float cosTheta = std::sqrt(1.0f - sinTheta * sinTheta);
    float ct = std::cos(phi) * sinTheta, st = std::sin(phi) * sinTheta;
    V3 m{t.x * ct + b.x * st + n.x * cosTheta, t.y * ct + b.y * st + n.y * cosTheta, t.z * ct + b.z * st + n.z * cosTheta};
    float len = std::sqrt(m.x * m.x + m.y * m.y + m.z * m.z);
    f.normal = {m.x / len, m.y / len, m.z / len};
    return f;
}

// ---- kernels ---------------------------------------------------------------------------------------------

inline V2 point2(const InPort& p, int lane) { return {p.at(0, lane), p.at(1, lane)}; }
inline V3 point3(const InPort& p, int lane) { return {p.at(0, lane), p.at(1, lane), p.at(2, lane)}; }

// ramplr / ramptb: inputs (first, second, texcoord); the blend is the clamped u (lr) or v (tb), from the
// second value to the first for tb (valuet at v = 1).
template <int Axis>
void runRamp(const KernelCall& call) {
    const InPort& a = call.in(0);
    const InPort& b = call.in(1);
    const float* coord = call.in(2).component(Axis);
    const eval::OutPort& out = call.out();
    for (int c = 0; c < out.components; ++c) {
        const float* va = a.component(c);
        const float* vb = b.component(c);
        float* o = out.component(c);
        if (Axis == 0)
            for (int i = 0; i < call.count; ++i) o[i] = mixf(va[i], vb[i], clampf(coord[i], 0.0f, 1.0f));
        else
            for (int i = 0; i < call.count; ++i) o[i] = mixf(vb[i], va[i], clampf(coord[i], 0.0f, 1.0f));
    }
}

// splitlr / splittb: inputs (first, second, center, texcoord).
template <int Axis>
void runSplit(const KernelCall& call) {
    const InPort& a = call.in(0);
    const InPort& b = call.in(1);
    const float* center = call.in(2).component(0);
    const float* coord = call.in(3).component(Axis);
    const eval::OutPort& out = call.out();
    for (int c = 0; c < out.components; ++c) {
        const float* va = a.component(c);
        const float* vb = b.component(c);
        float* o = out.component(c);
        if (Axis == 0)
            for (int i = 0; i < call.count; ++i) o[i] = mixf(va[i], vb[i], splitStep(center[i], coord[i]));
        else
            for (int i = 0; i < call.count; ++i) o[i] = mixf(vb[i], va[i], splitStep(center[i], coord[i]));
    }
}

void ramplr(const KernelCall& call) { runRamp<0>(call); }
void ramptb(const KernelCall& call) { runRamp<1>(call); }
void splitlr(const KernelCall& call) { runSplit<0>(call); }
void splittb(const KernelCall& call) { runSplit<1>(call); }

inline Color4 color4(const InPort& p, int lane) { return {{p.at(0, lane), p.at(1, lane), p.at(2, lane), p.at(3, lane)}}; }

inline void writeColor4(const eval::OutPort& out, int lane, const Color4& c) {
    for (int k = 0; k < 4; ++k) out.data[k * kBatchSize + lane] = c.c[k];
}

// Inputs: x, interval1, interval2, color1, color2, interpolation, prev_color, interval_num, num_intervals.
void rampGradientKernel(const KernelCall& call) {
    for (int i = 0; i < call.count; ++i) {
        Color4 r = rampGradient(call.in(0).at(0, i), call.in(1).at(0, i), call.in(2).at(0, i), color4(call.in(3), i),
                                color4(call.in(4), i), call.in(5).at(0, i), color4(call.in(6), i), call.in(7).at(0, i),
                                call.in(8).at(0, i));
        writeColor4(call.out(), i, r);
    }
}

// Inputs: texcoord, type, interpolation, num_intervals, then (interval_k, color_k) for k = 1..10.
// The graph chains nine ramp_gradients, interval k running from interval_k to interval_k+1, the first
// starting from color1.
void ramp(const KernelCall& call) {
    constexpr int kIntervals = 10;
    for (int i = 0; i < call.count; ++i) {
        float x = rampCoordinate(point2(call.in(0), i), call.in(1).at(0, i));
        float interpolation = call.in(2).at(0, i);
        float numIntervals = call.in(3).at(0, i);
        Color4 result = color4(call.in(5), i);
        for (int k = 1; k < kIntervals; ++k) {
            const int at = 4 + 2 * (k - 1);
            result = rampGradient(x, call.in(at).at(0, i), call.in(at + 2).at(0, i), color4(call.in(at + 1), i),
                                  color4(call.in(at + 3), i), interpolation, result, static_cast<float>(k), numIntervals);
        }
        writeColor4(call.out(), i, result);
    }
}

// Inputs: color1, color2, uvtiling, uvoffset, texcoord. color1 on cells whose floor(u) + floor(v) is odd.
void checkerboard(const KernelCall& call) {
    const eval::OutPort& out = call.out();
    for (int i = 0; i < call.count; ++i) {
        V2 t = tiled(point2(call.in(4), i), point2(call.in(2), i), point2(call.in(3), i));
        float m = glslMod(std::floor(t.x) * 1.0f + std::floor(t.y) * 1.0f, 2.0f);
        for (int c = 0; c < 3; ++c) out.data[c * kBatchSize + i] = mixf(call.in(1).at(c, i), call.in(0).at(c, i), m);
    }
}

// Inputs: texcoord, center, radius, point1, point2.
void lineKernel(const KernelCall& call) {
    float* out = call.out().data;
    for (int i = 0; i < call.count; ++i)
        out[i] = line(point2(call.in(0), i), point2(call.in(1), i), call.in(2).at(0, i), point2(call.in(3), i),
                      point2(call.in(4), i));
}

// Inputs: texcoord, center, radius.
template <float (*Shape)(V2, V2, float)>
void runShape(const KernelCall& call) {
    float* out = call.out().data;
    for (int i = 0; i < call.count; ++i) out[i] = Shape(point2(call.in(0), i), point2(call.in(1), i), call.in(2).at(0, i));
}

void writeGrey(const eval::OutPort& out, int lane, float v) {
    for (int c = 0; c < 3; ++c) out.data[c * kBatchSize + lane] = v;
}

// Inputs: texcoord, uvtiling, uvoffset, thickness|size, staggered.
template <float (*Pattern)(V2, float, bool)>
void runTiled(const KernelCall& call) {
    for (int i = 0; i < call.count; ++i) {
        V2 t = tiled(point2(call.in(0), i), point2(call.in(1), i), point2(call.in(2), i));
        writeGrey(call.out(), i, Pattern(t, call.in(3).at(0, i), call.in(4).at(0, i) != 0.0f));
    }
}

// Inputs: size, roughness, coverage, texcoord|position, normal, tangent, bitangent.
// Outputs: id (integer), rand, presence, flakenormal.
template <bool Is2d>
void runFlake(const KernelCall& call) {
    for (int i = 0; i < call.count; ++i) {
        V3 p = Is2d ? V3{call.in(3).at(0, i), call.in(3).at(1, i), 0.0f} : point3(call.in(3), i);
        Flake f = flake(call.in(0).at(0, i), call.in(1).at(0, i), call.in(2).at(0, i), p, point3(call.in(4), i),
                        point3(call.in(5), i), point3(call.in(6), i));
        call.out(0).data[i] = f.id;
        call.out(1).data[i] = f.rand;
        call.out(2).data[i] = f.presence;
        float* n = call.out(3).data;
        n[i] = f.normal.x;
        n[kBatchSize + i] = f.normal.y;
        n[2 * kBatchSize + i] = f.normal.z;
    }
}

// <constant>: the value, whatever its numeric type (a string or filename is passed on by the compiler:
// passedInput).
void constant(const KernelCall& call) {
    const InPort& value = call.in(0);
    const eval::OutPort& out = call.out();
    for (int c = 0; c < out.components && c < value.components; ++c) {
        const float* v = value.component(c);
        float* o = out.component(c);
        for (int i = 0; i < call.count; ++i) o[i] = v[i];
    }
}

const eval::KernelDefinition kKernels[] = {
    {"mx_constant", constant, nullptr, false, -1, 0},
    {"mx_ramplr", ramplr},
    {"mx_ramptb", ramptb},
    {"mx_splitlr", splitlr},
    {"mx_splittb", splittb},
    {"mx_ramp", ramp},
    {"mx_ramp_gradient", rampGradientKernel},
    {"mx_checkerboard", checkerboard},
    {"mx_line", lineKernel},
    {"mx_circle", runShape<circle>},
    {"mx_cloverleaf", runShape<cloverleaf>},
    {"mx_hexagon", runShape<hexagon>},
    {"mx_grid", runTiled<grid>},
    {"mx_crosshatch", runTiled<crosshatch>},
    {"mx_tiledcircles", runTiled<tiledShape<circle, true>>},
    {"mx_tiledcloverleafs", runTiled<tiledShape<cloverleaf, false>>},
    {"mx_tiledhexagons", runTiled<tiledShape<hexagon, true>>},
    {"mx_flake2d", runFlake<true>},
    {"mx_flake3d", runFlake<false>},
};

const eval::KernelRegistration kRegistration(kKernels, sizeof(kKernels) / sizeof(kKernels[0]));

}  // namespace
}  // namespace mxkit::stdlib
