// Noise kernels against an independent reference: the Jenkins hash is re-derived here in 64-bit arithmetic
// masked to 32 bits, gradients come from explicit direction tables written out by hand from the bit rules,
// the fade curve is the textbook 6t^5 - 15t^4 + 10t^3 and interpolation is the usual lerp. A few values
// (hash of lattice point (0, 0) etc.) were worked out once with a separate script and are pinned as constants.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "kernel_harness.h"

using kernel_test::checkNear;
using kernel_test::Input;
using kernel_test::run;

namespace {

// ---- reference -------------------------------------------------------------------------------------------

using u64 = std::uint64_t;
constexpr u64 kMask = 0xffffffffull;

u64 refRot(u64 x, int k) { return ((x << k) | (x >> (32 - k))) & kMask; }

struct Abc {
    u64 a, b, c;
};

// One step of lookup3's final(): x ^= y; x -= rot(y, k).
void finalStep(u64& x, u64 y, int k) {
    x ^= y;
    x = (x + (kMask + 1) - refRot(y, k)) & kMask;
}

u64 refFinal(Abc s) {
    const int ks[7] = {14, 11, 25, 16, 4, 14, 24};
    u64* order[7][2] = {{&s.c, &s.b}, {&s.a, &s.c}, {&s.b, &s.a}, {&s.c, &s.b}, {&s.a, &s.c}, {&s.b, &s.a}, {&s.c, &s.b}};
    for (int i = 0; i < 7; ++i) finalStep(*order[i][0], *order[i][1], ks[i]);
    return s.c;
}

// One step of lookup3's mix(): x -= z; x ^= rot(z, k); z += y.
void mixStep(u64& x, u64& y, u64& z, int k) {
    x = (x + (kMask + 1) - z) & kMask;
    x ^= refRot(z, k);
    z = (z + y) & kMask;
}

Abc refMix(Abc s) {
    mixStep(s.a, s.b, s.c, 4);
    mixStep(s.b, s.c, s.a, 6);
    mixStep(s.c, s.a, s.b, 8);
    mixStep(s.a, s.b, s.c, 16);
    mixStep(s.b, s.c, s.a, 19);
    mixStep(s.c, s.a, s.b, 4);
    return s;
}

u64 word(long long v) { return static_cast<u64>(v) & kMask; }
u64 initial(int words) { return (0xdeadbeefull + static_cast<u64>(words) * 4 + 13) & kMask; }

u64 refHash(long long x, long long y) {
    u64 s = initial(2);
    return refFinal({(s + word(x)) & kMask, (s + word(y)) & kMask, s});
}
u64 refHash(long long x, long long y, long long z) {
    u64 s = initial(3);
    return refFinal({(s + word(x)) & kMask, (s + word(y)) & kMask, (s + word(z)) & kMask});
}
// The three channels of 3D cell noise: a mixed 4-word key, the channel added to the first word.
u64 refCell3Hash(long long x, long long y, long long z, int channel) {
    u64 s = initial(4);
    Abc m = refMix({(s + word(x)) & kMask, (s + word(y)) & kMask, (s + word(z)) & kMask});
    m.a = (m.a + static_cast<u64>(channel)) & kMask;
    return refFinal(m);
}

double toUnit(u64 h) { return static_cast<double>(static_cast<float>(h)) / 4294967296.0; }

// The eight 2D gradient directions, indexed by the low three hash bits.
const int kGrad2[8][2] = {{1, 2}, {-1, 2}, {1, -2}, {-1, -2}, {2, 1}, {2, -1}, {-2, 1}, {-2, -1}};
// The sixteen 3D gradient codes: cube edge directions, four repeated.
const int kGrad3[16][3] = {{1, 1, 0},  {-1, 1, 0},  {1, -1, 0}, {-1, -1, 0}, {1, 0, 1},  {-1, 0, 1},
                           {1, 0, -1}, {-1, 0, -1}, {0, 1, 1},  {0, -1, 1},  {0, 1, -1}, {0, -1, -1},
                           {1, 1, 0},  {0, -1, 1},  {-1, 1, 0}, {0, -1, -1}};

double refFade(double t) { return 6 * std::pow(t, 5) - 15 * std::pow(t, 4) + 10 * std::pow(t, 3); }
double lerp(double a, double b, double t) { return a + (b - a) * t; }

// Perlin noise; channel -1 uses the whole hash, 0..2 one byte of it.
double refPerlin2(double x, double y, int channel = -1) {
    long long X = static_cast<long long>(std::floor(x)), Y = static_cast<long long>(std::floor(y));
    double fx = x - X, fy = y - Y;
    double corner[2][2];
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            u64 h = refHash(X + i, Y + j);
            if (channel >= 0) h = (h / (1ull << (8 * channel))) % 256;
            const int* g = kGrad2[h % 8];
            corner[j][i] = g[0] * (fx - i) + g[1] * (fy - j);
        }
    double u = refFade(fx), v = refFade(fy);
    return 0.6616 * lerp(lerp(corner[0][0], corner[0][1], u), lerp(corner[1][0], corner[1][1], u), v);
}

double refPerlin3(double x, double y, double z, int channel = -1) {
    long long X = static_cast<long long>(std::floor(x)), Y = static_cast<long long>(std::floor(y)),
              Z = static_cast<long long>(std::floor(z));
    double f[3] = {x - X, y - Y, z - Z};
    double corner[2][2][2];
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) {
                u64 h = refHash(X + i, Y + j, Z + k);
                if (channel >= 0) h = (h / (1ull << (8 * channel))) % 256;
                const int* g = kGrad3[h % 16];
                corner[k][j][i] = g[0] * (f[0] - i) + g[1] * (f[1] - j) + g[2] * (f[2] - k);
            }
    double u = refFade(f[0]), v = refFade(f[1]), w = refFade(f[2]);
    double c0 = lerp(lerp(corner[0][0][0], corner[0][0][1], u), lerp(corner[0][1][0], corner[0][1][1], u), v);
    double c1 = lerp(lerp(corner[1][0][0], corner[1][0][1], u), lerp(corner[1][1][0], corner[1][1][1], u), v);
    return 0.982 * lerp(c0, c1, w);
}

// Worley distances by brute force over a 5x5 neighbourhood, sorted.
std::vector<double> refWorley2(double x, double y, double jitter) {
    long long X = static_cast<long long>(std::floor(x)), Y = static_cast<long long>(std::floor(y));
    std::vector<double> d;
    for (long long j = Y - 2; j <= Y + 2; ++j)
        for (long long i = X - 2; i <= X + 2; ++i) {
            double ox = (toUnit(refHash(i, j, 0)) - 0.5) * jitter + 0.5;
            double oy = (toUnit(refHash(i, j, 1)) - 0.5) * jitter + 0.5;
            d.push_back(std::hypot(i + ox - x, j + oy - y));
        }
    std::sort(d.begin(), d.end());
    return d;
}

// 3D Worley distances by brute force over a 5x5x5 neighbourhood, sorted.
std::vector<double> refWorley3(double x, double y, double z, double jitter) {
    long long X = static_cast<long long>(std::floor(x)), Y = static_cast<long long>(std::floor(y)),
              Z = static_cast<long long>(std::floor(z));
    std::vector<double> d;
    for (long long k = Z - 2; k <= Z + 2; ++k)
        for (long long j = Y - 2; j <= Y + 2; ++j)
            for (long long i = X - 2; i <= X + 2; ++i) {
                double o[3];
                for (int c = 0; c < 3; ++c) o[c] = (toUnit(refCell3Hash(i, j, k, c)) - 0.5) * jitter + 0.5;
                double dx = i + o[0] - x, dy = j + o[1] - y, dz = k + o[2] - z;
                d.push_back(std::sqrt(dx * dx + dy * dy + dz * dz));
            }
    std::sort(d.begin(), d.end());
    return d;
}

float f(double v) { return static_cast<float>(v); }

}  // namespace

TEST_CASE("noise: the lattice hash of (0, 0) and (1, 0), pinned from a separate script") {
    // hash2(0, 0) = 0xdc3d74f9 and hash2(1, 0) = 0x4b85f272: seen through cellnoise2d.
    CHECK(refHash(0, 0) == 0xdc3d74f9ull);
    CHECK(refHash(1, 0) == 0x4b85f272ull);
    auto r = run("mx_cellnoise2d", {Input{{0.3f, 0.7f}}}, {1});
    CHECK(r.lane(0)[0] == static_cast<float>(0xdc3d74f9u) / 4294967296.0f);
    r = run("mx_cellnoise2d", {Input{{1.0f, 0.99f}}}, {1});
    CHECK(r.lane(0)[0] == static_cast<float>(0x4b85f272u) / 4294967296.0f);
}

TEST_CASE("noise: noise2d at (0.5, 0.5) is the average of its four corner gradients, which cancel") {
    // Corner hashes & 7 are 1, 2, 7, 3: gradients (-1,2), (1,-2), (-2,-1), (-1,-2) dotted with
    // (0.5,0.5), (-0.5,0.5), (0.5,-0.5), (-0.5,-0.5) give 0.5, -1.5, -0.5, 1.5; fade(0.5) = 0.5.
    auto r = run("mx_noise2d", {Input{{1.0f}}, Input{{0.25f}}, Input{{0.5f, 0.5f}}}, {1});
    CHECK(r.lane(0)[0] == doctest::Approx(0.25f));
    // At (0.25, 0.5): u = fade(0.25) = 0.103515625, v = 0.5; corner values 0.75, -1.75, 0.0, 1.75.
    double u = refFade(0.25);
    double expected = 0.6616 * 0.5 * ((0.75 * (1 - u) + -1.75 * u) + (0.0 * (1 - u) + 1.75 * u));
    r = run("mx_noise2d", {Input{{2.0f}}, Input{{0.0f}}, Input{{0.25f, 0.5f}}}, {1});
    CHECK(r.lane(0)[0] == doctest::Approx(2.0 * expected).epsilon(1e-5));
    CHECK(expected == doctest::Approx(refPerlin2(0.25, 0.5)));
}

TEST_CASE("noise: noise2d/3d are zero (the pivot) at lattice points") {
    std::vector<std::vector<float>> pts2 = {{0, 0}, {3, -2}, {-7, 11}, {100, 5}};
    auto r = run("mx_noise2d", {Input{{1.0f}}, Input{{0.5f}}, Input{pts2}}, {1}, 4);
    for (int i = 0; i < 4; ++i) CHECK(r.lane(i)[0] == 0.5f);
    std::vector<std::vector<float>> pts3 = {{0, 0, 0}, {3, -2, 1}, {-7, 11, -4}, {100, 5, 9}};
    auto r3 = run("mx_noise3d", {Input{{1.0f, 1.0f, 1.0f}}, Input{{-1.0f}}, Input{pts3}}, {3}, 4);
    for (int i = 0; i < 4; ++i) checkNear(r3.lane(i), {-1.0f, -1.0f, -1.0f});
}

TEST_CASE("noise: noise2d, every type shape, against the reference") {
    std::vector<std::vector<float>> pts = {{0.25f, 0.5f}, {1.3f, -2.7f}, {-5.55f, 3.125f}, {12.9f, 0.01f}, {-0.4f, -0.6f}};
    const int n = static_cast<int>(pts.size());
    // float
    auto r = run("mx_noise2d", {Input{{1.0f}}, Input{{0.0f}}, Input{pts}}, {1}, n);
    for (int i = 0; i < n; ++i) CHECK(r.lane(i)[0] == doctest::Approx(refPerlin2(pts[i][0], pts[i][1])).epsilon(1e-4));
    // vector2 / vector3 from the byte channels, with a per-component amplitude and a pivot
    auto r2 = run("mx_noise2d", {Input{{1.0f, -2.0f}}, Input{{0.5f}}, Input{pts}}, {2}, n);
    auto r3 = run("mx_noise2d", {Input{{1.0f, 1.0f, 1.0f}}, Input{{0.0f}}, Input{pts}}, {3}, n);
    auto r4 = run("mx_noise2d", {Input{{1.0f, 1.0f, 1.0f, 3.0f}}, Input{{0.0f}}, Input{pts}}, {4}, n);
    auto fa = run("mx_noise2d", {Input{{3.0f}}, Input{{0.0f}}, Input{pts}}, {3}, n);
    for (int i = 0; i < n; ++i) {
        double x = pts[i][0], y = pts[i][1];
        double c0 = refPerlin2(x, y, 0), c1 = refPerlin2(x, y, 1), c2 = refPerlin2(x, y, 2);
        checkNear(r2.lane(i), {f(c0 + 0.5), f(-2.0 * c1 + 0.5)}, 1e-4f);
        checkNear(r3.lane(i), {f(c0), f(c1), f(c2)}, 1e-4f);
        checkNear(r4.lane(i), {f(c0), f(c1), f(c2), f(3.0 * refPerlin2(x + 19, y + 73))}, 1e-4f);
        checkNear(fa.lane(i), {f(3 * c0), f(3 * c1), f(3 * c2)}, 1e-4f);
    }
}

TEST_CASE("noise: noise3d, every type shape, against the reference") {
    std::vector<std::vector<float>> pts = {{0.25f, 0.5f, 0.75f}, {1.3f, -2.7f, 4.2f}, {-5.55f, 3.125f, -0.5f}, {12.9f, 0.01f, 7.7f}};
    const int n = static_cast<int>(pts.size());
    auto r = run("mx_noise3d", {Input{{1.0f}}, Input{{0.0f}}, Input{pts}}, {1}, n);
    auto r2 = run("mx_noise3d", {Input{{2.0f}}, Input{{0.0f}}, Input{pts}}, {2}, n);
    auto r4 = run("mx_noise3d", {Input{{1.0f, 1.0f, 1.0f, 1.0f}}, Input{{0.0f}}, Input{pts}}, {4}, n);
    for (int i = 0; i < n; ++i) {
        double x = pts[i][0], y = pts[i][1], z = pts[i][2];
        CHECK(r.lane(i)[0] == doctest::Approx(refPerlin3(x, y, z)).epsilon(1e-4));
        checkNear(r2.lane(i), {f(2 * refPerlin3(x, y, z, 0)), f(2 * refPerlin3(x, y, z, 1))}, 1e-4f);
        checkNear(r4.lane(i), {f(refPerlin3(x, y, z, 0)), f(refPerlin3(x, y, z, 1)), f(refPerlin3(x, y, z, 2)),
                               f(refPerlin3(x + 19, y + 73, z + 29))},
                  1e-4f);
    }
}

TEST_CASE("noise: noise2d/3d stay within [-1, 1] and are continuous across cell edges") {
    std::vector<std::vector<float>> pts2, pts3;
    for (int i = 0; i < kernel_test::kBatchSize; ++i) {
        pts2.push_back({-8.0f + 0.2513f * i, 3.0f - 0.1377f * i});
        pts3.push_back({-8.0f + 0.2513f * i, 3.0f - 0.1377f * i, 0.731f * i});
    }
    auto r2 = run("mx_noise2d", {Input{{1.0f, 1.0f, 1.0f}}, Input{{0.0f}}, Input{pts2}}, {3}, kernel_test::kBatchSize);
    auto r3 = run("mx_noise3d", {Input{{1.0f, 1.0f, 1.0f}}, Input{{0.0f}}, Input{pts3}}, {3}, kernel_test::kBatchSize);
    for (int i = 0; i < kernel_test::kBatchSize; ++i)
        for (int c = 0; c < 3; ++c) {
            CHECK(std::fabs(r2.lane(i)[c]) <= 1.0f);
            CHECK(std::fabs(r3.lane(i)[c]) <= 1.0f);
        }
    // Both sides of the edge x = 2 (and of z = -1 in 3D).
    auto e2 = run("mx_noise2d", {Input{{1.0f}}, Input{{0.0f}}, Input{{{1.99999f, 0.3f}, {2.00001f, 0.3f}}}}, {1}, 2);
    CHECK(std::fabs(e2.lane(0)[0] - e2.lane(1)[0]) < 1e-3f);
    auto e3 = run("mx_noise3d", {Input{{1.0f}}, Input{{0.0f}}, Input{{{0.4f, 0.3f, -1.00001f}, {0.4f, 0.3f, -0.99999f}}}}, {1}, 2);
    CHECK(std::fabs(e3.lane(0)[0] - e3.lane(1)[0]) < 1e-3f);
}

TEST_CASE("noise: fractal2d/3d with one octave is the base noise times the amplitude") {
    std::vector<std::vector<float>> pts = {{0.25f, 0.5f}, {1.3f, -2.7f}, {-5.55f, 3.125f}};
    auto r = run("mx_fractal2d", {Input{{2.0f}}, Input{{1.0f}}, Input{{2.0f}}, Input{{0.5f}}, Input{pts}}, {1}, 3);
    for (int i = 0; i < 3; ++i) CHECK(r.lane(i)[0] == doctest::Approx(2.0 * refPerlin2(pts[i][0], pts[i][1])).epsilon(1e-4));
    auto r3 = run("mx_fractal3d", {Input{{1.0f, 2.0f, 3.0f}}, Input{{1.0f}}, Input{{2.0f}}, Input{{0.5f}},
                                   Input{{{0.25f, 0.5f, 0.75f}}}},
                  {3});
    checkNear(r3.lane(0), {f(refPerlin3(0.25, 0.5, 0.75, 0)), f(2 * refPerlin3(0.25, 0.5, 0.75, 1)),
                           f(3 * refPerlin3(0.25, 0.5, 0.75, 2))},
              1e-4f);
}

TEST_CASE("noise: fractal sums octaves with lacunarity and diminish - the extra channels use offset points") {
    const double x = 0.37, y = -1.21, z = 2.6;
    auto fbm2 = [](double px, double py, int octaves, double lac, double dim, int channel) {
        double sum = 0, amp = 1;
        for (int o = 0; o < octaves; ++o, amp *= dim, px *= lac, py *= lac) sum += amp * refPerlin2(px, py, channel);
        return sum;
    };
    auto fbm3 = [](double px, double py, double pz, int octaves, double lac, double dim, int channel) {
        double sum = 0, amp = 1;
        for (int o = 0; o < octaves; ++o, amp *= dim, px *= lac, py *= lac, pz *= lac)
            sum += amp * refPerlin3(px, py, pz, channel);
        return sum;
    };
    auto r1 = run("mx_fractal2d", {Input{{1.0f}}, Input{{4.0f}}, Input{{2.5f}}, Input{{0.6f}}, Input{{f(x), f(y)}}}, {1});
    CHECK(r1.lane(0)[0] == doctest::Approx(fbm2(x, y, 4, 2.5, 0.6, -1)).epsilon(1e-4));
    auto r2 = run("mx_fractal2d", {Input{{1.0f}}, Input{{3.0f}}, Input{{2.0f}}, Input{{0.5f}}, Input{{f(x), f(y)}}}, {2});
    checkNear(r2.lane(0), {f(fbm2(x, y, 3, 2, 0.5, -1)), f(fbm2(x + 19, y + 193, 3, 2, 0.5, -1))}, 1e-4f);
    auto r4 = run("mx_fractal2d", {Input{{1.0f}}, Input{{3.0f}}, Input{{2.0f}}, Input{{0.5f}}, Input{{f(x), f(y)}}}, {4});
    checkNear(r4.lane(0), {f(fbm2(x, y, 3, 2, 0.5, 0)), f(fbm2(x, y, 3, 2, 0.5, 1)), f(fbm2(x, y, 3, 2, 0.5, 2)),
                           f(fbm2(x + 19, y + 193, 3, 2, 0.5, -1))},
              1e-4f);
    auto s2 = run("mx_fractal3d", {Input{{1.0f}}, Input{{3.0f}}, Input{{2.0f}}, Input{{0.5f}}, Input{{f(x), f(y), f(z)}}}, {2});
    checkNear(s2.lane(0), {f(fbm3(x, y, z, 3, 2, 0.5, -1)), f(fbm3(x + 19, y + 193, z + 17, 3, 2, 0.5, -1))}, 1e-4f);
    auto s4 = run("mx_fractal3d", {Input{{1.0f}}, Input{{2.0f}}, Input{{2.0f}}, Input{{0.5f}}, Input{{f(x), f(y), f(z)}}}, {4});
    checkNear(s4.lane(0), {f(fbm3(x, y, z, 2, 2, 0.5, 0)), f(fbm3(x, y, z, 2, 2, 0.5, 1)), f(fbm3(x, y, z, 2, 2, 0.5, 2)),
                           f(fbm3(x + 19, y + 193, z + 17, 2, 2, 0.5, -1))},
              1e-4f);
    // Zero octaves sum nothing.
    auto z0 = run("mx_fractal3d", {Input{{1.0f}}, Input{{0.0f}}, Input{{2.0f}}, Input{{0.5f}}, Input{{f(x), f(y), f(z)}}}, {1});
    CHECK(z0.lane(0)[0] == 0.0f);
}

TEST_CASE("noise: cellnoise is constant within a cell and floors negative coordinates") {
    std::vector<std::vector<float>> pts = {{0.01f, 0.01f}, {0.99f, 0.5f}, {-0.5f, -0.5f}, {-1.0f, -0.001f}, {7.5f, -3.25f}};
    auto r = run("mx_cellnoise2d", {Input{pts}}, {1}, 5);
    CHECK(r.lane(0)[0] == r.lane(1)[0]);
    CHECK(r.lane(2)[0] == f(toUnit(refHash(-1, -1))));
    CHECK(r.lane(3)[0] == f(toUnit(refHash(-1, -1))));
    CHECK(r.lane(4)[0] == f(toUnit(refHash(7, -4))));
    auto r3 = run("mx_cellnoise3d", {Input{{{0.2f, 0.3f, 0.4f}, {0.8f, 0.9f, 0.1f}, {-2.5f, 4.0f, -0.5f}}}}, {1}, 3);
    CHECK(r3.lane(0)[0] == r3.lane(1)[0]);
    CHECK(r3.lane(0)[0] == f(toUnit(refHash(0, 0, 0))));
    CHECK(r3.lane(2)[0] == f(toUnit(refHash(-3, 4, -1))));
}

TEST_CASE("noise: worley with jitter 0 puts feature points at cell centres") {
    // From (0.25, 0.5): the centre (0.5, 0.5) at 0.25, (-0.5, 0.5) at 0.75, (0.5, +-0.5 + 1) at sqrt(1.0625).
    auto r = run("mx_worleynoise2d", {Input{{0.25f, 0.5f}}, Input{{0.0f}}, Input{{0.0f}}}, {3});
    checkNear(r.lane(0), {0.25f, 0.75f, std::sqrt(1.0625f)});
    auto atCentre = run("mx_worleynoise2d", {Input{{{3.5f, -1.5f}}}, Input{{0.0f}}, Input{{0.0f}}}, {1});
    CHECK(atCentre.lane(0)[0] == 0.0f);
    // 3D, from (0.5, 0.5, 0.9): centre at 0.4, (0.5, 0.5, 1.5) at 0.6, then four at sqrt(1 + 0.16).
    auto r3 = run("mx_worleynoise3d", {Input{{0.5f, 0.5f, 0.9f}}, Input{{0.0f}}, Input{{0.0f}}}, {3});
    checkNear(r3.lane(0), {0.4f, 0.6f, std::sqrt(1.16f)});
    auto r31 = run("mx_worleynoise3d", {Input{{{-2.5f, 0.5f, 9.5f}}}, Input{{0.0f}}, Input{{0.0f}}}, {2});
    checkNear(r31.lane(0), {0.0f, 1.0f});
}

TEST_CASE("noise: worley style 1 returns the cell value of the nearest feature point") {
    // jitter 0 at (0.25, 0.5): the nearest feature point (0.5, 0.5) lies in cell (0, 0).
    auto r = run("mx_worleynoise2d", {Input{{0.25f, 0.5f}}, Input{{0.0f}}, Input{{1.0f}}}, {1});
    CHECK(r.lane(0)[0] == f(toUnit(refHash(0, 0))));
    auto r2 = run("mx_worleynoise2d", {Input{{0.25f, 0.5f}}, Input{{0.0f}}, Input{{1.0f}}}, {3});
    checkNear(r2.lane(0), {f(toUnit(refHash(0, 0, 0))), f(toUnit(refHash(0, 0, 1))), f(toUnit(refHash(0, 0, 2)))});
    // 3D at (-0.9, 0.5, 0.5): the nearest centre is (-0.5, 0.5, 0.5) in cell (-1, 0, 0).
    auto r3 = run("mx_worleynoise3d", {Input{{-0.9f, 0.5f, 0.5f}}, Input{{0.0f}}, Input{{1.0f}}}, {1});
    CHECK(r3.lane(0)[0] == f(toUnit(refHash(-1, 0, 0))));
    auto r33 = run("mx_worleynoise3d", {Input{{-0.9f, 0.5f, 0.5f}}, Input{{0.0f}}, Input{{1.0f}}}, {3});
    checkNear(r33.lane(0), {f(toUnit(refCell3Hash(-1, 0, 0, 0))), f(toUnit(refCell3Hash(-1, 0, 0, 1))),
                            f(toUnit(refCell3Hash(-1, 0, 0, 2)))});
}

TEST_CASE("noise: worley with full jitter matches a brute-force nearest search") {
    std::vector<std::vector<float>> pts = {{0.3f, 0.7f}, {-4.2f, 2.9f}, {10.01f, -3.5f}, {0.5f, 0.5f}, {-0.1f, -0.1f}};
    const int n = static_cast<int>(pts.size());
    auto r = run("mx_worleynoise2d", {Input{pts}, Input{{1.0f}}, Input{{0.0f}}}, {3}, n);
    for (int i = 0; i < n; ++i) {
        std::vector<double> d = refWorley2(pts[i][0], pts[i][1], 1.0);
        checkNear(r.lane(i), {f(d[0]), f(d[1]), f(d[2])}, 1e-4f);
    }
}

TEST_CASE("noise: worleynoise3d with jitter 0.8 matches a brute-force nearest search") {
    std::vector<std::vector<float>> pts = {{0.3f, 0.7f, 0.1f}, {-4.2f, 2.9f, 7.3f}, {10.01f, -3.5f, -0.8f}};
    const int n = static_cast<int>(pts.size());
    auto r = run("mx_worleynoise3d", {Input{pts}, Input{{0.8f}}, Input{{0.0f}}}, {3}, n);
    for (int i = 0; i < n; ++i) {
        std::vector<double> d = refWorley3(pts[i][0], pts[i][1], pts[i][2], 0.8);
        checkNear(r.lane(i), {f(d[0]), f(d[1]), f(d[2])}, 1e-4f);
    }
}

TEST_CASE("noise: unifiednoise2d/3d select, transform and range the component noises") {
    const float x = 0.37f, y = -1.21f;
    // texcoord, freq, offset, jitter, outmin, outmax, clampoutput, octaves, lacunarity, diminish, type, style
    auto call2 = [&](float type, float outmin, float outmax, float clampOut, float jitter = 1.0f) {
        return run("mx_unifiednoise2d", {Input{{x, y}}, Input{{2.0f, 3.0f}}, Input{{0.5f, 0.25f}}, Input{{jitter}},
                                         Input{{outmin}}, Input{{outmax}}, Input{{clampOut}}, Input{{2.0f}}, Input{{2.0f}},
                                         Input{{0.5f}}, Input{{type}}, Input{{0.0f}}},
                   {1})
            .lane(0)[0];
    };
    const double qx = x * 2.0 + 0.5, qy = y * 3.0 + 0.25;
    CHECK(call2(0, 0, 1, 1) == doctest::Approx(0.5 * refPerlin2(qx, qy) + 0.5).epsilon(1e-4));
    CHECK(call2(0, -2, 2, 0) == doctest::Approx(-2 + 4 * (0.5 * refPerlin2(qx, qy) + 0.5)).epsilon(1e-4));
    CHECK(call2(1, 0, 1, 1) == f(toUnit(refHash(static_cast<long long>(std::floor(qx)), static_cast<long long>(std::floor(qy))))));
    CHECK(call2(2, 0, 1, 1) == doctest::Approx(std::min(1.0, refWorley2(qx, qy, 1.0)[0])).epsilon(1e-4));
    // Fractal reads the 3D point (q.x, q.y, (jitter - 1) * 90000) = (q.x, q.y, 0) here.
    double fbm = refPerlin3(qx, qy, 0) + 0.5 * refPerlin3(2 * qx, 2 * qy, 0);
    CHECK(call2(3, -1, 1, 0) == doctest::Approx(-1 + 2 * fbm).epsilon(1e-4));
    CHECK(call2(3, -1, 1, 1) == doctest::Approx(std::max(-1.0, -1 + 2 * fbm)).epsilon(1e-4));
    // Clamping: outmin 0.2, outmax 0.3 with clampoutput clamps into [0.2, 0.3].
    float c = call2(1, 0.2f, 0.3f, 1);
    CHECK(c >= 0.2f);
    CHECK(c <= 0.3f);
    // A type beyond the four selects an unconnected switch input: 0, ranged to outmin.
    CHECK(call2(7, 0.25f, 1, 1) == 0.25f);

    const float z = 2.6f;
    auto call3 = [&](float type) {
        return run("mx_unifiednoise3d", {Input{{x, y, z}}, Input{{1.0f, 1.0f, 1.0f}}, Input{{0.0f, 0.0f, 0.0f}}, Input{{1.0f}},
                                         Input{{0.0f}}, Input{{1.0f}}, Input{{0.0f}}, Input{{3.0f}}, Input{{2.0f}},
                                         Input{{0.5f}}, Input{{type}}, Input{{0.0f}}},
                   {1})
            .lane(0)[0];
    };
    CHECK(call3(0) == doctest::Approx(0.5 * refPerlin3(x, y, z) + 0.5).epsilon(1e-4));
    CHECK(call3(1) == f(toUnit(refHash(0, -2, 2))));
    double fbm3 = refPerlin3(x, y, z) + 0.5 * refPerlin3(2.0 * x, 2.0 * y, 2.0 * z) + 0.25 * refPerlin3(4.0 * x, 4.0 * y, 4.0 * z);
    CHECK(call3(3) == doctest::Approx(fbm3).epsilon(1e-4));
}

TEST_CASE("noise: unifiednoise2d rotates Perlin and cell input by (jitter - 1) * 90000 degrees") {
    // jitter 1.001 -> 90 degrees: rotate2d maps (x, y) to (y, -x) (row-vector convention).
    auto r = run("mx_unifiednoise2d", {Input{{0.3f, 0.6f}}, Input{{1.0f, 1.0f}}, Input{{0.0f, 0.0f}}, Input{{1.001f}},
                                       Input{{0.0f}}, Input{{1.0f}}, Input{{0.0f}}, Input{{3.0f}}, Input{{2.0f}},
                                       Input{{0.5f}}, Input{{1.0f}}, Input{{0.0f}}},
                 {1});
    // The angle is 90.0000xx degrees in float; (0.3, 0.6) lands in cell (0, -1).
    CHECK(r.lane(0)[0] == f(toUnit(refHash(0, -1))));
}

TEST_CASE("noise: randomfloat is cell noise of (in * 4096, seed), or (in, seed) for an integer in") {
    // in, min, max, seed
    auto r = run("mx_randomfloat", {Input{{0.5f}}, Input{{0.0f}}, Input{{1.0f}}, Input{{3.0f}}}, {1});
    CHECK(r.lane(0)[0] == f(toUnit(refHash(2048, 3))));
    r = run("mx_randomfloat", {Input{{0.5f}}, Input{{-2.0f}}, Input{{2.0f}}, Input{{3.0f}}}, {1});
    CHECK(r.lane(0)[0] == doctest::Approx(-2.0 + 4.0 * toUnit(refHash(2048, 3))));
    std::vector<mxkit::eval::PrepareContext::Input> types(4);
    types[0].name = "in";
    types[0].type = "integer";
    r = run("mx_randomfloat", {Input{{5.0f}}, Input{{0.0f}}, Input{{1.0f}}, Input{{-7.0f}}}, {1}, 1, nullptr, types);
    CHECK(r.lane(0)[0] == f(toUnit(refHash(5, -7))));
}

TEST_CASE("noise: randomcolor draws hue, saturation and brightness with offset seeds, then converts HSV") {
    // in 0.25 -> cells (1024, ceil(seed + 413.3)), (1024, ceil(seed + 1522.4)), (1024, ceil(seed + 1813.8)).
    const double h = toUnit(refHash(1024, 414)), s = toUnit(refHash(1024, 1523)), v = toUnit(refHash(1024, 1814));
    // Full ranges: hue in [0, 1], saturation in [0.5, 1], brightness in [0.2, 0.9].
    const double H = h, S = 0.5 + 0.5 * s, V = 0.2 + 0.7 * v;
    // HSV to RGB by the textbook hexcone: chroma, then the sextant.
    double C = V * S, hp = H * 6, X = C * (1 - std::fabs(std::fmod(hp, 2.0) - 1)), m = V - C;
    double rgb[3];
    switch (static_cast<int>(hp)) {
        case 0: rgb[0] = C; rgb[1] = X; rgb[2] = 0; break;
        case 1: rgb[0] = X; rgb[1] = C; rgb[2] = 0; break;
        case 2: rgb[0] = 0; rgb[1] = C; rgb[2] = X; break;
        case 3: rgb[0] = 0; rgb[1] = X; rgb[2] = C; break;
        case 4: rgb[0] = X; rgb[1] = 0; rgb[2] = C; break;
        default: rgb[0] = C; rgb[1] = 0; rgb[2] = X; break;
    }
    auto r = run("mx_randomcolor", {Input{{0.25f}}, Input{{0.0f}}, Input{{1.0f}}, Input{{0.5f}}, Input{{1.0f}},
                                    Input{{0.2f}}, Input{{0.9f}}, Input{{0.0f}}},
                 {3});
    checkNear(r.lane(0), {f(rgb[0] + m), f(rgb[1] + m), f(rgb[2] + m)}, 1e-4f);
    // Zero saturation range gives grey at the brightness.
    auto grey = run("mx_randomcolor", {Input{{0.25f}}, Input{{0.0f}}, Input{{1.0f}}, Input{{0.0f}}, Input{{0.0f}},
                                       Input{{0.6f}}, Input{{0.6f}}, Input{{0.0f}}},
                    {3});
    checkNear(grey.lane(0), {0.6f, 0.6f, 0.6f});
}
