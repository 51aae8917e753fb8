// Kernels of the stdlib noise nodes: noise2d/3d, fractal2d/3d, cellnoise2d/3d, worleynoise2d/3d,
// unifiednoise2d/3d, randomfloat and randomcolor. Each kernel serves every type variant of its node by the
// output's component count; a float amplitude (the "FA" variants) applies to every component. The noise
// itself is in noise_functions.h; this file only moves it across the lanes of a batch.

#include <algorithm>
#include <cmath>
#include <memory>
#include <type_traits>

#include "mxkit/eval/kernel.h"
#include "mxkit/eval/simd.h"
#include "noise_functions.h"

namespace mxkit::stdlib {
namespace {

using eval::InPort;
using eval::KernelCall;
using eval::kBatchSize;
using namespace noise;

// Component c of a port that is either per-component or a single float applying to all components.
inline float broadcast(const InPort& p, int c, int lane) { return p.at(p.components == 1 ? 0 : c, lane); }

inline V2 point2(const InPort& p, int lane) { return {p.at(0, lane), p.at(1, lane)}; }
inline V3 point3(const InPort& p, int lane) { return {p.at(0, lane), p.at(1, lane), p.at(2, lane)}; }

inline int asInt(float v) { return static_cast<int>(v); }

// The offsets the official implementation adds to the point for the extra scalar channel of 2- and
// 4-component noise.
constexpr V2 kNoiseW2{19.0f, 73.0f};
constexpr V3 kNoiseW3{19.0f, 73.0f, 29.0f};
constexpr V2 kFractalW2{19.0f, 193.0f};
constexpr V3 kFractalW3{19.0f, 193.0f, 17.0f};

inline V2 offset(V2 p, V2 o) { return {p.x + o.x, p.y + o.y}; }
inline V3 offset(V3 p, V3 o) { return {p.x + o.x, p.y + o.y, p.z + o.z}; }

// Points of a batch as D arrays of lanes (a port's components, or a kernel's own working copy).
template <int D>
struct Lanes;
template <>
struct Lanes<2> {
    using Point = V2;
    float c[2][kBatchSize];
    V2 at(int i) const { return {c[0][i], c[1][i]}; }
    void set(int i, V2 p) {
        c[0][i] = p.x;
        c[1][i] = p.y;
    }
};
template <>
struct Lanes<3> {
    using Point = V3;
    float c[3][kBatchSize];
    V3 at(int i) const { return {c[0][i], c[1][i], c[2][i]}; }
    void set(int i, V3 p) {
        c[0][i] = p.x;
        c[1][i] = p.y;
        c[2][i] = p.z;
    }
};

template <int D>
inline typename Lanes<D>::Point pointOf(const InPort& p, int lane) {
    if constexpr (D == 2) return point2(p, lane);
    else return point3(p, lane);
}

// The lane loops below are each one loop over lanes around a function of noise_functions.h, run through
// eval::simd::dispatch so that it vectorises for the processor's widest vectors. Where a noise loops
// (octaves, Worley's neighbours) that loop runs outside and the lanes inside, every lane doing the scalar
// function's operations in its order, so the values are those of the scalar functions.

// Inputs: amplitude, pivot, texcoord|position. The shape of the result follows the official per-type
// functions: 1 component = scalar noise, 2 = the first two channels of the vector noise, 3 = vector noise,
// 4 = vector noise plus the scalar noise at an offset point.
template <int D>
void runNoise(const KernelCall& call, typename Lanes<D>::Point wOffset) {
    const InPort& amplitude = call.in(0);
    const InPort& pivot = call.in(1);
    const InPort& where = call.in(2);
    const eval::OutPort& out = call.out();
    const int comps = out.components;
    const int n = call.count;
    eval::simd::dispatch([&] {
        float v[4][kBatchSize];
        if (comps == 1) {
            for (int i = 0; i < n; ++i) v[0][i] = perlin(pointOf<D>(where, i));
        } else {
            for (int i = 0; i < n; ++i) {
                const V3 r = perlinVec(pointOf<D>(where, i));
                v[0][i] = r.x;
                v[1][i] = r.y;
                v[2][i] = r.z;
            }
            if (comps == 4)
                for (int i = 0; i < n; ++i) v[3][i] = perlin(offset(pointOf<D>(where, i), wOffset));
        }
        const float* piv = pivot.component(0);
        for (int c = 0; c < comps; ++c) {
            const float* amp = amplitude.component(amplitude.components == 1 ? 0 : c);
            float* o = out.component(c);
            for (int i = 0; i < n; ++i) o[i] = v[c][i] * amp[i] + piv[i];
        }
    });
}

void noise2d(const KernelCall& call) { runNoise<2>(call, kNoiseW2); }
void noise3d(const KernelCall& call) { runNoise<3>(call, kNoiseW3); }

// fractalSum for every lane of `p` (which it moves), `Values` components of `noise` summed into `sum`.
// Lanes may differ in octaves: a lane past its count keeps its sum.
template <int D, int Values, class Noise>
inline void fractalLanes(Lanes<D>& p, const int* octaves, const float* lacunarity, const float* diminish, int n,
                         Noise noise, float (&sum)[Values][kBatchSize]) {
    using Value = std::conditional_t<Values == 1, float, V3>;
    int most = 0;
    float amplitude[kBatchSize];
    for (int i = 0; i < n; ++i) {
        most = std::max(most, octaves[i]);
        amplitude[i] = 1.0f;
        for (int k = 0; k < Values; ++k) sum[k][i] = 0.0f;
    }
    for (int octave = 0; octave < most; ++octave)
        for (int i = 0; i < n; ++i) {
            auto q = p.at(i);
            Value s;
            if constexpr (Values == 1) s = sum[0][i];
            else s = V3{sum[0][i], sum[1][i], sum[2][i]};
            float a = amplitude[i];
            fractalOctave(q, s, a, lacunarity[i], diminish[i], noise);
            const bool on = octave < octaves[i];
            if constexpr (Values == 1) {
                sum[0][i] = on ? s : sum[0][i];
            } else {
                sum[0][i] = on ? s.x : sum[0][i];
                sum[1][i] = on ? s.y : sum[1][i];
                sum[2][i] = on ? s.z : sum[2][i];
            }
            amplitude[i] = a;
            p.set(i, q);
        }
}

// Inputs: amplitude, octaves, lacunarity, diminish, texcoord|position. The per-type shapes of runNoise,
// except that the 2-component result is the scalar sum at the point and at an offset point (not two channels
// of the vector sum).
template <int D>
void runFractal(const KernelCall& call, typename Lanes<D>::Point wOffset) {
    const InPort& amplitude = call.in(0);
    const InPort& octavesIn = call.in(1);
    const float* lacunarity = call.in(2).component(0);
    const float* diminish = call.in(3).component(0);
    const InPort& where = call.in(4);
    const eval::OutPort& out = call.out();
    const int comps = out.components;
    const int n = call.count;
    auto scalar = [](typename Lanes<D>::Point q) { return perlin(q); };
    auto vector = [](typename Lanes<D>::Point q) { return perlinVec(q); };
    eval::simd::dispatch([&] {
        int octaves[kBatchSize];
        for (int i = 0; i < n; ++i) octaves[i] = asInt(octavesIn.at(0, i));
        float v[4][kBatchSize];
        Lanes<D> p;
        auto start = [&](bool shifted) {
            for (int i = 0; i < n; ++i) p.set(i, shifted ? offset(pointOf<D>(where, i), wOffset) : pointOf<D>(where, i));
        };
        auto sumInto = [&](float(&row)[kBatchSize]) {
            float one[1][kBatchSize];
            fractalLanes<D, 1>(p, octaves, lacunarity, diminish, n, scalar, one);
            std::copy_n(one[0], n, row);
        };
        if (comps == 1 || comps == 2) {
            start(false);
            sumInto(v[0]);
            if (comps == 2) {
                start(true);
                sumInto(v[1]);
            }
        } else {
            float three[3][kBatchSize];
            start(false);
            fractalLanes<D, 3>(p, octaves, lacunarity, diminish, n, vector, three);
            for (int k = 0; k < 3; ++k) std::copy_n(three[k], n, v[k]);
            if (comps == 4) {
                start(true);
                sumInto(v[3]);
            }
        }
        for (int c = 0; c < comps; ++c) {
            const float* amp = amplitude.component(amplitude.components == 1 ? 0 : c);
            float* o = out.component(c);
            for (int i = 0; i < n; ++i) o[i] = v[c][i] * amp[i];
        }
    });
}

void fractal2d(const KernelCall& call) { runFractal<2>(call, kFractalW2); }
void fractal3d(const KernelCall& call) { runFractal<3>(call, kFractalW3); }

// Input: texcoord|position.
template <int D>
void runCellnoise(const KernelCall& call) {
    const InPort& where = call.in(0);
    float* out = call.out().data;
    const int n = call.count;
    eval::simd::dispatch([&] {
        for (int i = 0; i < n; ++i) out[i] = cell(pointOf<D>(where, i));
    });
}

void cellnoise2d(const KernelCall& call) { runCellnoise<2>(call); }
void cellnoise3d(const KernelCall& call) { runCellnoise<3>(call); }

// Euclidean worley() for every lane: the neighbours outside, the lanes inside.
template <int D>
inline void worleyLanes(const InPort& where, const float* jitter, int n, WorleyResult* results) {
    float dist[3][kBatchSize];
    Lanes<D> minOffset;
    for (int i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) dist[k][i] = kWorleyFar;
        minOffset.set(i, {});
    }
    auto visit = [&](auto... neighbour) {
        for (int i = 0; i < n; ++i) {
            float d[3] = {dist[0][i], dist[1][i], dist[2][i]};
            auto m = minOffset.at(i);
            worleyNeighbour(worleyCell(pointOf<D>(where, i)), neighbour..., jitter[i], Metric::Euclidean, d, m);
            for (int k = 0; k < 3; ++k) dist[k][i] = d[k];
            minOffset.set(i, m);
        }
    };
    for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y) {
            if constexpr (D == 2) visit(x, y);
            else
                for (int z = -1; z <= 1; ++z) visit(x, y, z);
        }
    for (int i = 0; i < n; ++i) {
        const float d[3] = {dist[0][i], dist[1][i], dist[2][i]};
        results[i] = worleyFinish(d, minOffset.at(i), pointOf<D>(where, i), Metric::Euclidean);
    }
}

// Style 1 ("solid"): the cell value of the nearest feature point; otherwise the distances to the
// 1, 2 or 3 nearest feature points.
inline void worleyWrite(const WorleyResult& r, bool solid, bool is3d, int comps, float* out, int lane) {
    if (!solid) {
        for (int c = 0; c < comps; ++c) out[c * kBatchSize + lane] = r.dist[c];
        return;
    }
    if (comps == 1) {
        out[lane] = is3d ? cell(V3{r.nearest[0], r.nearest[1], r.nearest[2]}) : cell(V2{r.nearest[0], r.nearest[1]});
        return;
    }
    V3 v = is3d ? cell3(V3{r.nearest[0], r.nearest[1], r.nearest[2]}) : cell3(V2{r.nearest[0], r.nearest[1]});
    const float vs[3] = {v.x, v.y, v.z};
    for (int c = 0; c < comps; ++c) out[c * kBatchSize + lane] = vs[c];
}

// Inputs: texcoord|position, jitter, style. The nodes always use the Euclidean metric.
template <int D>
void runWorley(const KernelCall& call) {
    const InPort& where = call.in(0);
    const float* jitter = call.in(1).component(0);
    const InPort& style = call.in(2);
    const eval::OutPort& out = call.out();
    const int n = call.count;
    WorleyResult results[kBatchSize];
    eval::simd::dispatch([&] { worleyLanes<D>(where, jitter, n, results); });
    for (int i = 0; i < n; ++i) worleyWrite(results[i], asInt(style.at(0, i)) == 1, D == 3, out.components, out.data, i);
}

void worleynoise2d(const KernelCall& call) { runWorley<2>(call); }
void worleynoise3d(const KernelCall& call) { runWorley<3>(call); }

// The stdlib <range> node with gamma 1 and input range [0, 1]: remap to [low, high], optionally clamped.
inline float rangeFromUnit(float v, float low, float high, bool doClamp) {
    float r = low + (v - 0.0f) * (high - low) / (1.0f - 0.0f);
    return doClamp ? std::min(std::max(r, low), high) : r;
}

inline float radians(float degrees) { return degrees * (3.14159265358979323846f / 180.0f); }

// MaterialX <rotate2d>: rotation by `degrees` in the row-vector convention.
inline V2 rotate2d(V2 v, float degrees) {
    float rad = radians(degrees), s = std::sin(rad), c = std::cos(rad);
    return {c * v.x + s * v.y, -s * v.x + c * v.y};
}

// The unified noise `type` read as a <switch> reads `which`: the first input whose index exceeds it.
enum class UnifiedType { Perlin, Cell, Worley, Fractal, None };
inline UnifiedType unifiedType(float which) {
    if (which < 1.0f) return UnifiedType::Perlin;
    if (which < 2.0f) return UnifiedType::Cell;
    if (which < 3.0f) return UnifiedType::Worley;
    if (which < 4.0f) return UnifiedType::Fractal;
    return UnifiedType::None;  // an unconnected switch input: 0
}

// unifiednoise2d/3d, as the official node graphs compose it. Inputs: texcoord|position, freq, offset,
// jitter, outmin, outmax, clampoutput, octaves, lacunarity, diminish, type, style.
// p' = p * freq + offset; a = (jitter - 1) * 90000 degrees. Perlin (amplitude 0.5, pivot 0.5) and cell
// noise read p' rotated by a; Worley reads p'; 2D fractal reads the 3D point (p'.x, p'.y, a) and 3D fractal
// reads p' rotated by a around (0.1, 1, 0). `type` selects like a <switch>: < 1 Perlin, < 2 cell, < 3 Worley,
// < 4 fractal, else 0. The result goes through <range> from [0, 1] to [outmin, outmax].
void unifiednoise2d(const KernelCall& call) {
    float* out = call.out().data;
    for (int i = 0; i < call.count; ++i) {
        V2 p = point2(call.in(0), i);
        V2 q{p.x * call.in(1).at(0, i) + call.in(2).at(0, i), p.y * call.in(1).at(1, i) + call.in(2).at(1, i)};
        const float jitter = call.in(3).at(0, i);
        const float angle = (jitter - 1.0f) * 90000.0f;
        float v = 0.0f;
        switch (unifiedType(call.in(10).at(0, i))) {
            case UnifiedType::Perlin: v = perlin(rotate2d(q, angle)) * 0.5f + 0.5f; break;
            case UnifiedType::Cell: v = cell(rotate2d(q, angle)); break;
            case UnifiedType::Worley: {
                WorleyResult r = worley(q, jitter, Metric::Euclidean);
                v = asInt(call.in(11).at(0, i)) == 1 ? cell(V2{r.nearest[0], r.nearest[1]}) : r.dist[0];
                break;
            }
            case UnifiedType::Fractal:
                v = fractalSum(V3{q.x, q.y, angle}, asInt(call.in(7).at(0, i)), call.in(8).at(0, i), call.in(9).at(0, i),
                               [](V3 x) { return perlin(x); });
                break;
            case UnifiedType::None: break;
        }
        out[i] = rangeFromUnit(v, call.in(4).at(0, i), call.in(5).at(0, i), call.in(6).at(0, i) != 0.0f);
    }
}

// Rodrigues rotation in MaterialX's row-vector convention: v cos + (v x axis) sin + axis (axis . v)(1 - cos).
inline V3 rotate3d(V3 v, float degrees, V3 axis) {
    float len = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
    V3 a{axis.x / len, axis.y / len, axis.z / len};
    float rad = radians(degrees), s = std::sin(rad), c = std::cos(rad), oc = 1.0f - c;
    V3 cr{v.y * a.z - v.z * a.y, v.z * a.x - v.x * a.z, v.x * a.y - v.y * a.x};
    float d = a.x * v.x + a.y * v.y + a.z * v.z;
    return {v.x * c + cr.x * s + a.x * d * oc, v.y * c + cr.y * s + a.y * d * oc, v.z * c + cr.z * s + a.z * d * oc};
}

void unifiednoise3d(const KernelCall& call) {
    float* out = call.out().data;
    const V3 axis{0.1f, 1.0f, 0.0f};
    for (int i = 0; i < call.count; ++i) {
        V3 p = point3(call.in(0), i);
        V3 q{p.x * call.in(1).at(0, i) + call.in(2).at(0, i), p.y * call.in(1).at(1, i) + call.in(2).at(1, i),
             p.z * call.in(1).at(2, i) + call.in(2).at(2, i)};
        const float jitter = call.in(3).at(0, i);
        const float angle = (jitter - 1.0f) * 90000.0f;
        float v = 0.0f;
        switch (unifiedType(call.in(10).at(0, i))) {
            case UnifiedType::Perlin: v = perlin(rotate3d(q, angle, axis)) * 0.5f + 0.5f; break;
            case UnifiedType::Cell: v = cell(rotate3d(q, angle, axis)); break;
            case UnifiedType::Worley: {
                WorleyResult r = worley(q, jitter, Metric::Euclidean);
                v = asInt(call.in(11).at(0, i)) == 1 ? cell(V3{r.nearest[0], r.nearest[1], r.nearest[2]}) : r.dist[0];
                break;
            }
            case UnifiedType::Fractal:
                v = fractalSum(rotate3d(q, angle, axis), asInt(call.in(7).at(0, i)), call.in(8).at(0, i),
                               call.in(9).at(0, i), [](V3 x) { return perlin(x); });
                break;
            case UnifiedType::None: break;
        }
        out[i] = rangeFromUnit(v, call.in(4).at(0, i), call.in(5).at(0, i), call.in(6).at(0, i) != 0.0f);
    }
}

// randomfloat: cell noise of (in * 4096, seed) for a float `in`, of (in, seed) for an integer `in`, ranged
// into [min, max] and clamped. Inputs: in, min, max, seed. Integer and float `in` look alike in a register,
// so prepare() reads the input's type.
inline float randomUnit(float in, float seed) { return cell(V2{in, static_cast<float>(asInt(seed))}); }

struct RandomFloatState {
    bool integerInput = false;
};

std::shared_ptr<const void> prepareRandomfloat(const eval::PrepareContext& context) {
    auto state = std::make_shared<RandomFloatState>();
    if (!context.inputs.empty()) state->integerInput = context.inputs[0].type == "integer";
    return state;
}

void randomfloat(const KernelCall& call) {
    const auto* state = static_cast<const RandomFloatState*>(call.state);
    const bool integerInput = state && state->integerInput;
    const float scale = integerInput ? 1.0f : 4096.0f;
    float* out = call.out().data;
    for (int i = 0; i < call.count; ++i) {
        float v = randomUnit(call.in(0).at(0, i) * scale, call.in(3).at(0, i));
        out[i] = rangeFromUnit(v, call.in(1).at(0, i), call.in(2).at(0, i), true);
    }
}

// HSV (all in [0, 1]) to RGB, the Foley & van Dam sextant construction.
inline V3 hsvToRgb(float h, float s, float v) {
    if (s < 0.0001f) return {v, v, v};
    h = 6.0f * (h - std::floor(h));
    int hi = static_cast<int>(h);
    float f = h - static_cast<float>(hi);
    float p = v * (1.0f - s), q = v * (1.0f - s * f), t = v * (1.0f - s * (1.0f - f));
    switch (hi) {
        case 0: return {v, t, p};
        case 1: return {q, v, p};
        case 2: return {p, v, t};
        case 3: return {p, q, v};
        case 4: return {t, p, v};
        default: return {v, p, q};
    }
}

// randomcolor: three randomfloats of `in` with seeds ceil(seed + 413.3), ceil(seed + 1522.4) and
// ceil(seed + 1813.8), ranged (unclamped) into the hue, saturation and brightness bounds, then HSV -> RGB.
// The integer variant converts `in` to float and uses the float graph. Inputs: in, huelow, huehigh,
// saturationlow, saturationhigh, brightnesslow, brightnesshigh, seed.
void randomcolor(const KernelCall& call) {
    const eval::OutPort& out = call.out();
    for (int i = 0; i < call.count; ++i) {
        const float in = call.in(0).at(0, i) * 4096.0f;
        const float seed = static_cast<float>(asInt(call.in(7).at(0, i)));
        float hsv[3];
        const float seedOffsets[3] = {413.3f, 1522.4f, 1813.8f};
        for (int k = 0; k < 3; ++k) {
            float channelSeed = std::ceil(seed + seedOffsets[k]);
            float unit = rangeFromUnit(randomUnit(in, channelSeed), 0.0f, 1.0f, true);
            hsv[k] = rangeFromUnit(unit, call.in(1 + 2 * k).at(0, i), call.in(2 + 2 * k).at(0, i), false);
        }
        V3 rgb = hsvToRgb(hsv[0], hsv[1], hsv[2]);
        out.data[i] = rgb.x;
        out.data[kBatchSize + i] = rgb.y;
        out.data[2 * kBatchSize + i] = rgb.z;
    }
}

const eval::KernelDefinition kKernels[] = {
    {"mx_noise2d", noise2d},
    {"mx_noise3d", noise3d},
    {"mx_fractal2d", fractal2d},
    {"mx_fractal3d", fractal3d},
    {"mx_cellnoise2d", cellnoise2d},
    {"mx_cellnoise3d", cellnoise3d},
    {"mx_worleynoise2d", worleynoise2d},
    {"mx_worleynoise3d", worleynoise3d},
    {"mx_unifiednoise2d", unifiednoise2d},
    {"mx_unifiednoise3d", unifiednoise3d},
    {"mx_randomfloat", randomfloat, prepareRandomfloat},
    {"mx_randomcolor", randomcolor},
};

const eval::KernelRegistration kRegistration(kKernels, sizeof(kKernels) / sizeof(kKernels[0]));

}  // namespace
}  // namespace mxkit::stdlib
