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
inline int lattice(float x) {
    float f = std::floor(x);
    if (!(f > -2147483648.0f)) return INT32_MIN;  // also catches NaN
    if (f >= 2147483648.0f) return INT32_MAX;
    return static_cast<int>(f);
}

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
    float r = bilerp(gradient(hash(X, Y), fx, fy), gradient(hash(X + 1, Y), fx - 1.0f, fy),
                     gradient(hash(X, Y + 1), fx, fy - 1.0f), gradient(hash(X + 1, Y + 1), fx - 1.0f, fy - 1.0f),
                     fade(fx), fade(fy));
    return kScale2d * r;
}

inline float perlin(V3 p) {
    int X = lattice(p.x), Y = lattice(p.y), Z = lattice(p.z);
    float fx = p.x - static_cast<float>(X), fy = p.y - static_cast<float>(Y), fz = p.z - static_cast<float>(Z);
    float gx = fx - 1.0f, gy = fy - 1.0f, gz = fz - 1.0f;
    float r = trilerp(gradient(hash(X, Y, Z), fx, fy, fz), gradient(hash(X + 1, Y, Z), gx, fy, fz),
                      gradient(hash(X, Y + 1, Z), fx, gy, fz), gradient(hash(X + 1, Y + 1, Z), gx, gy, fz),
                      gradient(hash(X, Y, Z + 1), fx, fy, gz), gradient(hash(X + 1, Y, Z + 1), gx, fy, gz),
                      gradient(hash(X, Y + 1, Z + 1), fx, gy, gz), gradient(hash(X + 1, Y + 1, Z + 1), gx, gy, gz),
                      fade(fx), fade(fy), fade(fz));
    return kScale3d * r;
}

// Vector Perlin noise: the same lattice hash, one byte of it per channel.
inline V3 perlinVec(V2 p) {
    int X = lattice(p.x), Y = lattice(p.y);
    float fx = p.x - static_cast<float>(X), fy = p.y - static_cast<float>(Y);
    const u32 h[4] = {hash(X, Y), hash(X + 1, Y), hash(X, Y + 1), hash(X + 1, Y + 1)};
    float u = fade(fx), v = fade(fy);
    float out[3];
    for (int c = 0; c < 3; ++c) {
        out[c] = kScale2d * bilerp(gradient(channelByte(h[0], c), fx, fy), gradient(channelByte(h[1], c), fx - 1.0f, fy),
                                   gradient(channelByte(h[2], c), fx, fy - 1.0f),
                                   gradient(channelByte(h[3], c), fx - 1.0f, fy - 1.0f), u, v);
    }
    return {out[0], out[1], out[2]};
}

inline V3 perlinVec(V3 p) {
    int X = lattice(p.x), Y = lattice(p.y), Z = lattice(p.z);
    float fx = p.x - static_cast<float>(X), fy = p.y - static_cast<float>(Y), fz = p.z - static_cast<float>(Z);
    float gx = fx - 1.0f, gy = fy - 1.0f, gz = fz - 1.0f;
    const u32 h[8] = {hash(X, Y, Z),     hash(X + 1, Y, Z),     hash(X, Y + 1, Z),     hash(X + 1, Y + 1, Z),
                      hash(X, Y, Z + 1), hash(X + 1, Y, Z + 1), hash(X, Y + 1, Z + 1), hash(X + 1, Y + 1, Z + 1)};
    float u = fade(fx), v = fade(fy), w = fade(fz);
    float out[3];
    for (int c = 0; c < 3; ++c) {
        out[c] = kScale3d * trilerp(gradient(channelByte(h[0], c), fx, fy, fz), gradient(channelByte(h[1], c), gx, fy, fz),
                                    gradient(channelByte(h[2], c), fx, gy, fz), gradient(channelByte(h[3], c), gx, gy, fz),
                                    gradient(channelByte(h[4], c), fx, fy, gz), gradient(channelByte(h[5], c), gx, fy, gz),
                                    gradient(channelByte(h[6], c), fx, gy, gz), gradient(channelByte(h[7], c), gx, gy, gz),
                                    u, v, w);
    }
    return {out[0], out[1], out[2]};
}

// Fractal (fBm) sums of Perlin noise: `octaves` layers, each `lacunarity` times finer and `diminish` times
// weaker than the previous one.
template <class P, class Noise>
inline auto fractalSum(P p, int octaves, float lacunarity, float diminish, Noise noise) {
    decltype(noise(p)) sum{};
    float amplitude = 1.0f;
    for (int i = 0; i < octaves; ++i) {
        auto n = noise(p);
        sum = add(sum, scale(n, amplitude));
        amplitude *= diminish;
        p = scale(p, lacunarity);
    }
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

inline void keepSmallest(float d, float (&dist)[3], bool& isNearest) {
    isNearest = false;
    if (d < dist[0]) {
        dist[2] = dist[1];
        dist[1] = dist[0];
        dist[0] = d;
        isNearest = true;
    } else if (d < dist[1]) {
        dist[2] = dist[1];
        dist[1] = d;
    } else if (d < dist[2]) {
        dist[2] = d;
    }
}

inline WorleyResult worley(V2 p, float jitter, Metric metric) {
    int X = lattice(p.x), Y = lattice(p.y);
    V2 local{p.x - static_cast<float>(X), p.y - static_cast<float>(Y)};
    WorleyResult r{{1e6f, 1e6f, 1e6f}, {0.0f, 0.0f, 0.0f}};
    V2 minOffset{0.0f, 0.0f};
    for (int x = -1; x <= 1; ++x) {
        for (int y = -1; y <= 1; ++y) {
            V3 rnd = cell3(x + X, y + Y);
            V2 feature{static_cast<float>(x) + ((rnd.x - 0.5f) * jitter + 0.5f),
                       static_cast<float>(y) + ((rnd.y - 0.5f) * jitter + 0.5f)};
            V2 d{feature.x - local.x, feature.y - local.y};
            float dist;
            if (metric == Metric::Manhattan) dist = std::fabs(d.x) + std::fabs(d.y);
            else if (metric == Metric::Chebyshev) dist = std::fmax(std::fabs(d.x), std::fabs(d.y));
            else dist = d.x * d.x + d.y * d.y;
            bool nearest;
            keepSmallest(dist, r.dist, nearest);
            if (nearest) minOffset = d;
        }
    }
    if (metric == Metric::Euclidean)
        for (float& d : r.dist) d = std::sqrt(d);
    r.nearest[0] = minOffset.x + p.x;
    r.nearest[1] = minOffset.y + p.y;
    return r;
}

inline WorleyResult worley(V3 p, float jitter, Metric metric) {
    int X = lattice(p.x), Y = lattice(p.y), Z = lattice(p.z);
    V3 local{p.x - static_cast<float>(X), p.y - static_cast<float>(Y), p.z - static_cast<float>(Z)};
    WorleyResult r{{1e6f, 1e6f, 1e6f}, {0.0f, 0.0f, 0.0f}};
    V3 minOffset{0.0f, 0.0f, 0.0f};
    for (int x = -1; x <= 1; ++x) {
        for (int y = -1; y <= 1; ++y) {
            for (int z = -1; z <= 1; ++z) {
                V3 rnd = cell3(x + X, y + Y, z + Z);
                V3 feature{static_cast<float>(x) + ((rnd.x - 0.5f) * jitter + 0.5f),
                           static_cast<float>(y) + ((rnd.y - 0.5f) * jitter + 0.5f),
                           static_cast<float>(z) + ((rnd.z - 0.5f) * jitter + 0.5f)};
                V3 d{feature.x - local.x, feature.y - local.y, feature.z - local.z};
                float dist;
                if (metric == Metric::Manhattan) dist = std::fabs(d.x) + std::fabs(d.y) + std::fabs(d.z);
                else if (metric == Metric::Chebyshev) dist = std::fmax(std::fmax(std::fabs(d.x), std::fabs(d.y)), std::fabs(d.z));
                else dist = d.x * d.x + d.y * d.y + d.z * d.z;
                bool nearest;
                keepSmallest(dist, r.dist, nearest);
                if (nearest) minOffset = d;
            }
        }
    }
    if (metric == Metric::Euclidean)
        for (float& d : r.dist) d = std::sqrt(d);
    r.nearest[0] = minOffset.x + p.x;
    r.nearest[1] = minOffset.y + p.y;
    r.nearest[2] = minOffset.z + p.z;
    return r;
}

}  // namespace mxkit::stdlib::noise
