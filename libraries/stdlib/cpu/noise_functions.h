#pragma once
// The MaterialX noise functions for one point: lattice hash, Perlin gradient noise, cell noise, fractal
// noise and Worley noise, bit for bit the functions of the official GLSL library (lib/mx_noise.glsl, itself
// OSL's oslnoise): the same Bob Jenkins "lookup3" final mix seeded with 0xdeadbeef, the same gradient sets,
// quintic fade and normalising scales. These are *what* a noise is; the kernels in stdlib_noise.cpp decide
// *how* they run over a batch.
//
// Every function works in 32-bit float and 32-bit unsigned integer arithmetic, as the shader does:
// unsigned wrap-around is relied on, and a lattice coordinate is floor() of the float coordinate.

#include <cmath>
#include <cstdint>

namespace mxkit::stdlib::noise {

using u32 = std::uint32_t;

struct V2 { float x, y; };
struct V3 { float x, y, z; };

inline float add(float a, float b) { return a + b; }
inline V3 add(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline float scale(float a, float s) { return s * a; }
inline V2 scale(V2 a, float s) { return {a.x * s, a.y * s}; }
inline V3 scale(V3 a, float s) { return {s * a.x, s * a.y, s * a.z}; }

// floor() as a lattice index. Out-of-range coordinates (beyond +-2^31) saturate instead of being undefined.
// Written with selects, not branches, so that a loop over lanes calling it vectorises (eval/simd.h).
inline int lattice(float x) {
    const float f = std::floor(x);
    const bool low = !(f > -2147483648.0f);  // also NaN
    const bool high = f >= 2147483648.0f;
    const int i = static_cast<int>(low || high ? 0.0f : f);
    return low ? INT32_MIN : (high ? INT32_MAX : i);
}

// a + b on lattice indices, wrapping at +-2^31 as a GPU's 32-bit integers do (lattice() saturates there, so
// the next index along would otherwise overflow, which C++ leaves undefined).
inline int wrapAdd(int a, int b) { return static_cast<int>(static_cast<u32>(a) + static_cast<u32>(b)); }

inline u32 rotl(u32 x, int k) { return (x << k) | (x >> (32 - k)); }

// lookup3's mix(): the rotations 4, 6, 8, 16, 19, 4.
inline void bjMix(u32& a, u32& b, u32& c) {
    a -= c; a ^= rotl(c, 4);  c += b;
    b -= a; b ^= rotl(a, 6);  a += c;
    c -= b; c ^= rotl(b, 8);  b += a;
    a -= c; a ^= rotl(c, 16); c += b;
    b -= a; b ^= rotl(a, 19); a += c;
    c -= b; c ^= rotl(b, 4);  b += a;
}

// lookup3's final(): the rotations 14, 11, 25, 16, 4, 14, 24; the result is c.
inline u32 bjFinal(u32 a, u32 b, u32 c) {
    c ^= b; c -= rotl(b, 14);
    a ^= c; a -= rotl(c, 11);
    b ^= a; b -= rotl(a, 25);
    c ^= b; c -= rotl(b, 16);
    a ^= c; a -= rotl(c, 4);
    b ^= a; b -= rotl(a, 14);
    c ^= b; c -= rotl(b, 24);
    return c;
}

// The initial value of a, b and c for a key of `words` 32-bit words.
constexpr u32 seedFor(u32 words) { return 0xdeadbeefu + (words << 2) + 13u; }

inline u32 hash(int x) {
    const u32 s = seedFor(1);
    return bjFinal(s + static_cast<u32>(x), s, s);
}
inline u32 hash(int x, int y) {
    const u32 s = seedFor(2);
    return bjFinal(s + static_cast<u32>(x), s + static_cast<u32>(y), s);
}
inline u32 hash(int x, int y, int z) {
    const u32 s = seedFor(3);
    return bjFinal(s + static_cast<u32>(x), s + static_cast<u32>(y), s + static_cast<u32>(z));
}
inline u32 hash(int x, int y, int z, int w) {
    const u32 s = seedFor(4);
    u32 a = s + static_cast<u32>(x), b = s + static_cast<u32>(y), c = s + static_cast<u32>(z);
    bjMix(a, b, c);
    return bjFinal(a + static_cast<u32>(w), b, c);
}

// A hash as a float in [0, 1]: both operands are rounded to float first, as float(uint) does in GLSL.
inline float unitFloat(u32 bits) { return static_cast<float>(bits) / static_cast<float>(0xffffffffu); }

inline float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

// Dot product of (x, y) with one of the eight directions (+-1, +-2), (+-2, +-1) picked by the low 3 bits.
inline float gradient(u32 h, float x, float y) {
    h &= 7u;
    float u = h < 4u ? x : y;
    float v = 2.0f * (h < 4u ? y : x);
    return ((h & 1u) ? -u : u) + ((h & 2u) ? -v : v);
}

// Dot product of (x, y, z) with one of the twelve cube-edge directions picked by the low 4 bits (16 codes,
// four of them repeated).
inline float gradient(u32 h, float x, float y, float z) {
    h &= 15u;
    float u = h < 8u ? x : y;
    float v = h < 4u ? y : ((h == 12u || h == 14u) ? x : z);
    return ((h & 1u) ? -u : u) + ((h & 2u) ? -v : v);
}

inline constexpr float kScale2d = 0.6616f;
inline constexpr float kScale3d = 0.9820f;

// Bilinear / trilinear interpolation written with the shader's association order, so float rounding matches.
inline float bilerp(float v0, float v1, float v2, float v3, float s, float t) {
    float s1 = 1.0f - s;
    return (1.0f - t) * (v0 * s1 + v1 * s) + t * (v2 * s1 + v3 * s);
}
inline float trilerp(float v0, float v1, float v2, float v3, float v4, float v5, float v6, float v7, float s, float t,
                     float r) {
    float s1 = 1.0f - s, t1 = 1.0f - t, r1 = 1.0f - r;
    return r1 * (t1 * (v0 * s1 + v1 * s) + t * (v2 * s1 + v3 * s)) + r * (t1 * (v4 * s1 + v5 * s) + t * (v6 * s1 + v7 * s));
}

// The hash of a 2D/3D lattice point as a per-channel hash: three bytes of one 32-bit hash.
inline u32 channelByte(u32 h, int channel) { return (h >> (8 * channel)) & 0xFFu; }

// Perlin noise of a point: the scalar noise uses the full 32-bit corner hash.
inline float perlin(V2 p) {
    int X = lattice(p.x), Y = lattice(p.y);
    float fx = p.x - static_cast<float>(X), fy = p.y - static_cast<float>(Y);
    float r = bilerp(gradient(hash(X, Y), fx, fy), gradient(hash(wrapAdd(X, 1), Y), fx - 1.0f, fy),
                     gradient(hash(X, wrapAdd(Y, 1)), fx, fy - 1.0f), gradient(hash(wrapAdd(X, 1), wrapAdd(Y, 1)), fx - 1.0f, fy - 1.0f),
                     fade(fx), fade(fy));
    return kScale2d * r;
}

inline float perlin(V3 p) {
    int X = lattice(p.x), Y = lattice(p.y), Z = lattice(p.z);
    float fx = p.x - static_cast<float>(X), fy = p.y - static_cast<float>(Y), fz = p.z - static_cast<float>(Z);
    float gx = fx - 1.0f, gy = fy - 1.0f, gz = fz - 1.0f;
    float r = trilerp(gradient(hash(X, Y, Z), fx, fy, fz), gradient(hash(wrapAdd(X, 1), Y, Z), gx, fy, fz),
                      gradient(hash(X, wrapAdd(Y, 1), Z), fx, gy, fz), gradient(hash(wrapAdd(X, 1), wrapAdd(Y, 1), Z), gx, gy, fz),
                      gradient(hash(X, Y, wrapAdd(Z, 1)), fx, fy, gz), gradient(hash(wrapAdd(X, 1), Y, wrapAdd(Z, 1)), gx, fy, gz),
                      gradient(hash(X, wrapAdd(Y, 1), wrapAdd(Z, 1)), fx, gy, gz), gradient(hash(wrapAdd(X, 1), wrapAdd(Y, 1), wrapAdd(Z, 1)), gx, gy, gz),
                      fade(fx), fade(fy), fade(fz));
    return kScale3d * r;
}

// Vector Perlin noise: the same lattice hash, one byte of it per channel. (The channels are written out
// rather than looped over, so that a loop over lanes around it stays one loop and vectorises.)
inline V3 perlinVec(V2 p) {
    int X = lattice(p.x), Y = lattice(p.y);
    float fx = p.x - static_cast<float>(X), fy = p.y - static_cast<float>(Y);
    const u32 h[4] = {hash(X, Y), hash(wrapAdd(X, 1), Y), hash(X, wrapAdd(Y, 1)), hash(wrapAdd(X, 1), wrapAdd(Y, 1))};
    float u = fade(fx), v = fade(fy);
    auto channel = [&](int c) {
        return kScale2d * bilerp(gradient(channelByte(h[0], c), fx, fy), gradient(channelByte(h[1], c), fx - 1.0f, fy),
                                 gradient(channelByte(h[2], c), fx, fy - 1.0f),
                                 gradient(channelByte(h[3], c), fx - 1.0f, fy - 1.0f), u, v);
    };
    return {channel(0), channel(1), channel(2)};
}

inline V3 perlinVec(V3 p) {
    int X = lattice(p.x), Y = lattice(p.y), Z = lattice(p.z);
    float fx = p.x - static_cast<float>(X), fy = p.y - static_cast<float>(Y), fz = p.z - static_cast<float>(Z);
    float gx = fx - 1.0f, gy = fy - 1.0f, gz = fz - 1.0f;
    const u32 h[8] = {hash(X, Y, Z),     hash(wrapAdd(X, 1), Y, Z),     hash(X, wrapAdd(Y, 1), Z),     hash(wrapAdd(X, 1), wrapAdd(Y, 1), Z),
                      hash(X, Y, wrapAdd(Z, 1)), hash(wrapAdd(X, 1), Y, wrapAdd(Z, 1)), hash(X, wrapAdd(Y, 1), wrapAdd(Z, 1)), hash(wrapAdd(X, 1), wrapAdd(Y, 1), wrapAdd(Z, 1))};
    float u = fade(fx), v = fade(fy), w = fade(fz);
    auto channel = [&](int c) {
        return kScale3d * trilerp(gradient(channelByte(h[0], c), fx, fy, fz), gradient(channelByte(h[1], c), gx, fy, fz),
                                  gradient(channelByte(h[2], c), fx, gy, fz), gradient(channelByte(h[3], c), gx, gy, fz),
                                  gradient(channelByte(h[4], c), fx, fy, gz), gradient(channelByte(h[5], c), gx, fy, gz),
                                  gradient(channelByte(h[6], c), fx, gy, gz), gradient(channelByte(h[7], c), gx, gy, gz),
                                  u, v, w);
    };
    return {channel(0), channel(1), channel(2)};
}

// Fractal (fBm) sums of Perlin noise: `octaves` layers, each `lacunarity` times finer and `diminish` times
// weaker than the previous one. fractalOctave is one layer, so that a loop over lanes can run the octaves
// outside and the lanes inside with the same operations.
template <class P, class S, class Noise>
inline void fractalOctave(P& p, S& sum, float& amplitude, float lacunarity, float diminish, Noise noise) {
    sum = add(sum, scale(noise(p), amplitude));
    amplitude *= diminish;
    p = scale(p, lacunarity);
}

template <class P, class Noise>
inline auto fractalSum(P p, int octaves, float lacunarity, float diminish, Noise noise) {
    decltype(noise(p)) sum{};
    float amplitude = 1.0f;
    for (int i = 0; i < octaves; ++i) fractalOctave(p, sum, amplitude, lacunarity, diminish, noise);
    return sum;
}

// Cell noise: one value in [0, 1] per unit lattice cell.
inline float cell(V2 p) { return unitFloat(hash(lattice(p.x), lattice(p.y))); }
inline float cell(V3 p) { return unitFloat(hash(lattice(p.x), lattice(p.y), lattice(p.z))); }
inline float cell(V3 p, float w) { return unitFloat(hash(lattice(p.x), lattice(p.y), lattice(p.z), lattice(w))); }

// Three cell values of a 2D cell: the 3-word hash with channel index 0, 1, 2 as last word.
inline V3 cell3(int ix, int iy) {
    return {unitFloat(hash(ix, iy, 0)), unitFloat(hash(ix, iy, 1)), unitFloat(hash(ix, iy, 2))};
}
inline V3 cell3(V2 p) { return cell3(lattice(p.x), lattice(p.y)); }

// Three cell values of a 3D cell: a 4-word key whose fourth word (0, 1, 2) is added after the mix.
inline V3 cell3(int ix, int iy, int iz) {
    const u32 s = seedFor(4);
    u32 a = s + static_cast<u32>(ix), b = s + static_cast<u32>(iy), c = s + static_cast<u32>(iz);
    bjMix(a, b, c);
    return {unitFloat(bjFinal(a, b, c)), unitFloat(bjFinal(a + 1u, b, c)), unitFloat(bjFinal(a + 2u, b, c))};
}
inline V3 cell3(V3 p) { return cell3(lattice(p.x), lattice(p.y), lattice(p.z)); }

// Three cell values of a 4D cell: a 5-word key; the channel index is added to the second word.
inline V3 cell3(V3 p, float w) {
    const u32 s = seedFor(5);
    u32 a = s + static_cast<u32>(lattice(p.x)), b = s + static_cast<u32>(lattice(p.y)), c = s + static_cast<u32>(lattice(p.z));
    bjMix(a, b, c);
    a += static_cast<u32>(lattice(w));
    return {unitFloat(bjFinal(a, b, c)), unitFloat(bjFinal(a, b + 1u, c)), unitFloat(bjFinal(a, b + 2u, c))};
}

// Worley (cellular) noise over the 3x3 (2D) or 3x3x3 (3D) neighbourhood of the point's cell. Keeps the
// `count` (1..3) smallest distances in `dist` in increasing order and the offset of the nearest feature point.
enum class Metric { Euclidean = 0, DistanceSquared = 1, Manhattan = 2, Chebyshev = 3 };

struct WorleyResult {
    float dist[3];
    float nearest[3];  // the nearest feature point, absolute (2D uses x, y)
};

// Inserts d into the sorted dist; isNearest when it became the first. Selects instead of branches (as
// lattice()), with the outcome of the if/else-if chain it stands for: d < dist[0] shifts all three, else
// d < dist[1] shifts two, else d < dist[2] replaces the last (a NaN changes nothing).
inline void keepSmallest(float d, float (&dist)[3], bool& isNearest) {
    const bool first = d < dist[0], second = d < dist[1], third = d < dist[2];
    const float d0 = dist[0], d1 = dist[1], d2 = dist[2];
    dist[2] = first || second ? d1 : (third ? d : d2);
    dist[1] = first ? d0 : (second ? d : d1);
    dist[0] = first ? d : d0;
    isNearest = first;
}

inline float distance(V2 d, Metric metric) {
    if (metric == Metric::Manhattan) return std::fabs(d.x) + std::fabs(d.y);
    if (metric == Metric::Chebyshev) return std::fmax(std::fabs(d.x), std::fabs(d.y));
    return d.x * d.x + d.y * d.y;
}
inline float distance(V3 d, Metric metric) {
    if (metric == Metric::Manhattan) return std::fabs(d.x) + std::fabs(d.y) + std::fabs(d.z);
    if (metric == Metric::Chebyshev) return std::fmax(std::fmax(std::fabs(d.x), std::fabs(d.y)), std::fabs(d.z));
    return d.x * d.x + d.y * d.y + d.z * d.z;
}

inline V2 select(bool c, V2 a, V2 b) { return {c ? a.x : b.x, c ? a.y : b.y}; }
inline V3 select(bool c, V3 a, V3 b) { return {c ? a.x : b.x, c ? a.y : b.y, c ? a.z : b.z}; }

// The point's cell and its position inside it, as worley() sees them.
struct WorleyCell2 {
    int X, Y;
    V2 local;
};
struct WorleyCell3 {
    int X, Y, Z;
    V3 local;
};
inline WorleyCell2 worleyCell(V2 p) {
    const int X = lattice(p.x), Y = lattice(p.y);
    return {X, Y, {p.x - static_cast<float>(X), p.y - static_cast<float>(Y)}};
}
inline WorleyCell3 worleyCell(V3 p) {
    const int X = lattice(p.x), Y = lattice(p.y), Z = lattice(p.z);
    return {X, Y, Z, {p.x - static_cast<float>(X), p.y - static_cast<float>(Y), p.z - static_cast<float>(Z)}};
}

// One neighbour (x, y) / (x, y, z), each in -1..1, of worley()'s search: its feature point's distance kept
// in `dist`, its offset in `minOffset` when it is the nearest so far. A loop over lanes can run the
// neighbours outside and the lanes inside with the same operations.
inline void worleyNeighbour(const WorleyCell2& cell, int x, int y, float jitter, Metric metric, float (&dist)[3],
                            V2& minOffset) {
    V3 rnd = cell3(wrapAdd(x, cell.X), wrapAdd(y, cell.Y));
    V2 feature{static_cast<float>(x) + ((rnd.x - 0.5f) * jitter + 0.5f), static_cast<float>(y) + ((rnd.y - 0.5f) * jitter + 0.5f)};
    V2 d{feature.x - cell.local.x, feature.y - cell.local.y};
    bool nearest;
    keepSmallest(distance(d, metric), dist, nearest);
    minOffset = select(nearest, d, minOffset);
}
inline void worleyNeighbour(const WorleyCell3& cell, int x, int y, int z, float jitter, Metric metric, float (&dist)[3],
                            V3& minOffset) {
    V3 rnd = cell3(wrapAdd(x, cell.X), wrapAdd(y, cell.Y), wrapAdd(z, cell.Z));
    V3 feature{static_cast<float>(x) + ((rnd.x - 0.5f) * jitter + 0.5f), static_cast<float>(y) + ((rnd.y - 0.5f) * jitter + 0.5f),
               static_cast<float>(z) + ((rnd.z - 0.5f) * jitter + 0.5f)};
    V3 d{feature.x - cell.local.x, feature.y - cell.local.y, feature.z - cell.local.z};
    bool nearest;
    keepSmallest(distance(d, metric), dist, nearest);
    minOffset = select(nearest, d, minOffset);
}

// The search's result: Euclidean distances are square roots of what was compared; the nearest feature point
// absolute.
inline WorleyResult worleyFinish(const float (&dist)[3], V2 minOffset, V2 p, Metric metric) {
    WorleyResult r{{dist[0], dist[1], dist[2]}, {minOffset.x + p.x, minOffset.y + p.y, 0.0f}};
    if (metric == Metric::Euclidean)
        for (float& d : r.dist) d = std::sqrt(d);
    return r;
}
inline WorleyResult worleyFinish(const float (&dist)[3], V3 minOffset, V3 p, Metric metric) {
    WorleyResult r{{dist[0], dist[1], dist[2]}, {minOffset.x + p.x, minOffset.y + p.y, minOffset.z + p.z}};
    if (metric == Metric::Euclidean)
        for (float& d : r.dist) d = std::sqrt(d);
    return r;
}

inline constexpr float kWorleyFar = 1e6f;  // the distances before any neighbour is seen

inline WorleyResult worley(V2 p, float jitter, Metric metric) {
    const WorleyCell2 cell = worleyCell(p);
    float dist[3] = {kWorleyFar, kWorleyFar, kWorleyFar};
    V2 minOffset{0.0f, 0.0f};
    for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y) worleyNeighbour(cell, x, y, jitter, metric, dist, minOffset);
    return worleyFinish(dist, minOffset, p, metric);
}

inline WorleyResult worley(V3 p, float jitter, Metric metric) {
    const WorleyCell3 cell = worleyCell(p);
    float dist[3] = {kWorleyFar, kWorleyFar, kWorleyFar};
    V3 minOffset{0.0f, 0.0f, 0.0f};
    for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y)
            for (int z = -1; z <= 1; ++z) worleyNeighbour(cell, x, y, z, jitter, metric, dist, minOffset);
    return worleyFinish(dist, minOffset, p, metric);
}

}  // namespace mxkit::stdlib::noise
