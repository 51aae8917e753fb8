// Pattern kernels against values worked out by hand from the official node graphs (stdlib_ng.mtlx) and
// GLSL sources. Flake values are checked against a separate transcription of the lattice hash.

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "kernel_harness.h"

using kernel_test::checkNear;
using kernel_test::Input;
using kernel_test::run;

namespace {

const std::vector<float> kRed{1, 0, 0, 1}, kGreen{0, 1, 0, 1}, kBlue{0, 0, 1, 1};

float one(const char* fn, std::vector<Input> in) { return run(fn, std::move(in), {1}).lane(0)[0]; }
float grey(const char* fn, std::vector<Input> in) {
    auto r = run(fn, std::move(in), {3});
    CHECK(r.lane(0)[0] == r.lane(0)[1]);
    CHECK(r.lane(0)[0] == r.lane(0)[2]);
    return r.lane(0)[0];
}

}  // namespace

TEST_CASE("procedural: constant passes its value through, any component count") {
    checkNear(run("mx_constant", {Input{{0.25f}}}, {1}).lane(0), {0.25f});
    checkNear(run("mx_constant", {Input{{1, 2, 3, 4}}}, {4}).lane(0), {1, 2, 3, 4});
    std::vector<float> m(16);
    for (int k = 0; k < 16; ++k) m[k] = static_cast<float>(k * k);
    auto r = run("mx_constant", {Input{std::vector<std::vector<float>>{m}}}, {16});
    checkNear(r.lane(0), m);
}

TEST_CASE("procedural: ramplr and ramptb blend by the clamped u or v") {
    std::vector<std::vector<float>> uv = {{0.25f, 0.9f}, {-1.0f, 0.0f}, {2.0f, 0.0f}};
    auto r = run("mx_ramplr", {Input{{0, 1, 2}}, Input{{4, 5, 6}}, Input{uv}}, {3}, 3);
    checkNear(r.lane(0), {1, 2, 3});
    checkNear(r.lane(1), {0, 1, 2});
    checkNear(r.lane(2), {4, 5, 6});
    // ramptb: valuet at v = 1, valueb at v = 0.
    auto t = run("mx_ramptb", {Input{{10}}, Input{{2}}, Input{{{0.0f, 0.75f}, {0.0f, 5.0f}}}}, {1}, 2);
    CHECK(t.lane(0)[0] == doctest::Approx(8.0f));
    CHECK(t.lane(1)[0] == 10.0f);
}

TEST_CASE("procedural: splitlr and splittb switch at the centre") {
    std::vector<std::vector<float>> uv = {{0.49f, 0.0f}, {0.5f, 0.0f}, {0.9f, 0.0f}};
    auto r = run("mx_splitlr", {Input{{1, 2}}, Input{{7, 8}}, Input{{0.5f}}, Input{uv}}, {2}, 3);
    checkNear(r.lane(0), {1, 2});
    checkNear(r.lane(1), {7, 8});
    checkNear(r.lane(2), {7, 8});
    auto t = run("mx_splittb", {Input{{5}}, Input{{3}}, Input{{0.3f}}, Input{{{0.0f, 0.2f}, {0.0f, 0.8f}}}}, {1}, 2);
    CHECK(t.lane(0)[0] == 3.0f);
    CHECK(t.lane(1)[0] == 5.0f);
}

TEST_CASE("procedural: checkerboard alternates on floor(u) + floor(v)") {
    // color1, color2, uvtiling, uvoffset, texcoord
    std::vector<std::vector<float>> uv = {{0.01f, 0.01f}, {0.13f, 0.01f}, {-0.01f, 0.01f}, {0.13f, 0.13f}};
    auto r = run("mx_checkerboard", {Input{{1, 0.5f, 0}}, Input{{0, 0, 1}}, Input{{8, 8}}, Input{{0, 0}}, Input{uv}}, {3}, 4);
    checkNear(r.lane(0), {0, 0, 1});     // cell (0, 0): even -> color2
    checkNear(r.lane(1), {1, 0.5f, 0});  // cell (1, 0): odd -> color1
    checkNear(r.lane(2), {1, 0.5f, 0});  // cell (-1, 0): mod(-1, 2) = 1 -> color1
    checkNear(r.lane(3), {0, 0, 1});
    // uvoffset is subtracted: 0.01 * 8 - 1 = -0.92 lands in cell -1.
    auto o = run("mx_checkerboard", {Input{{1, 1, 1}}, Input{{0, 0, 0}}, Input{{8, 8}}, Input{{1, 0}}, Input{{0.01f, 0.01f}}}, {3});
    checkNear(o.lane(0), {1, 1, 1});
}

TEST_CASE("procedural: line is 1 within radius of the segment, round caps included") {
    // texcoord, center, radius, point1, point2 (the nodedef defaults for the last four)
    auto line = [](float u, float v, float cx = 0, float p1 = 0.25f, float p2 = 0.75f) {
        return one("mx_line", {Input{{u, v}}, Input{{cx, 0}}, Input{{0.1f}}, Input{{p1, p1}}, Input{{p2, p2}}});
    };
    CHECK(line(0.5f, 0.5f) == 1.0f);
    CHECK(line(0.5f, 0.6f) == 1.0f);   // 0.1 / sqrt 2 = 0.0707 from the diagonal
    CHECK(line(0.5f, 0.7f) == 0.0f);   // 0.1414
    CHECK(line(0.8f, 0.8f) == 1.0f);   // 0.0707 past the end point
    CHECK(line(0.85f, 0.85f) == 0.0f); // 0.1414 past it
    CHECK(line(0.6f, 0.5f, 0.1f) == 1.0f);  // center shifts the segment to (0.35, 0.25)..(0.85, 0.75)
    CHECK(line(0.4f, 0.5f, 0.1f) == 0.0f);  // (-0.1, 0.1) from its nearest point: 0.1414
    // A zero-length segment is a disc around the point (the 0/0 projection clamps to 0).
    CHECK(line(0.3f, 0.3f, 0, 0.25f, 0.25f) == 1.0f);
    CHECK(line(0.4f, 0.25f, 0, 0.25f, 0.25f) == 0.0f);
}

TEST_CASE("procedural: circle and cloverleaf") {
    // texcoord, center, radius
    auto circle = [](float u, float v) { return one("mx_circle", {Input{{u, v}}, Input{{0.5f, 0.5f}}, Input{{0.25f}}}); };
    CHECK(circle(0.5f, 0.74f) == 1.0f);
    CHECK(circle(0.5f, 0.76f) == 0.0f);
    CHECK(circle(0.75f, 0.5f) == 1.0f);  // on the rim: distance^2 == radius^2 is inside
    // Cloverleaf of radius 0.5 at the origin: four discs of radius 0.25 centred at (+-0.25, 0), (0, +-0.25).
    auto clover = [](float u, float v) { return one("mx_cloverleaf", {Input{{u, v}}, Input{{0, 0}}, Input{{0.5f}}}); };
    CHECK(clover(0.0f, 0.0f) == 1.0f);
    CHECK(clover(0.45f, 0.0f) == 1.0f);
    CHECK(clover(0.55f, 0.0f) == 0.0f);
    CHECK(clover(0.0f, -0.45f) == 1.0f);
    CHECK(clover(0.3f, 0.3f) == 0.0f);  // between the leaves: 0.3^2 + 0.05^2 > 0.25^2 for every disc
}

TEST_CASE("procedural: hexagon, flat edges at distance radius along u, corners along v") {
    auto hex = [](float u, float v) { return one("mx_hexagon", {Input{{u, v}}, Input{{0, 0}}, Input{{0.5f}}}); };
    CHECK(hex(0.0f, 0.0f) == 1.0f);
    CHECK(hex(0.4f, 0.0f) == 1.0f);
    CHECK(hex(-0.6f, 0.0f) == 0.0f);
    CHECK(hex(0.0f, 0.55f) == 1.0f);   // the vertex is at 0.5 / cos 30 = 0.577
    CHECK(hex(0.0f, -0.6f) == 0.0f);
    auto shifted = one("mx_hexagon", {Input{{2.0f, 1.0f}}, Input{{2.0f, 1.5f}}, Input{{0.6f}}});
    CHECK(shifted == 1.0f);
}

TEST_CASE("procedural: grid and crosshatch") {
    // texcoord, uvtiling, uvoffset, thickness, staggered
    auto grid = [](float u, float v, float staggered = 0) {
        return grey("mx_grid", {Input{{u, v}}, Input{{1, 1}}, Input{{0, 0}}, Input{{0.05f}}, Input{{staggered}}});
    };
    CHECK(grid(0.5f, 0.5f) == 0.0f);
    CHECK(grid(0.01f, 0.5f) == 1.0f);   // |2 * 0.01 - 1| = 0.98 > 0.95: on a line
    CHECK(grid(0.5f, 0.99f) == 1.0f);
    CHECK(grid(0.01f, 1.5f) == 1.0f);
    CHECK(grid(0.01f, 1.5f, 1) == 0.0f);  // odd row shifted by 0.5: u 0.51 is mid-tile
    CHECK(grid(0.51f, 1.5f, 1) == 1.0f);
    auto hatch = [](float u, float v) {
        return grey("mx_crosshatch", {Input{{u, v}}, Input{{1, 1}}, Input{{0, 0}}, Input{{0.05f}}, Input{{0}}});
    };
    CHECK(hatch(0.5f, 0.5f) == 1.0f);
    CHECK(hatch(0.5f, 0.25f) == 0.0f);   // (0, -0.5) is 0.354 from both diagonals
    CHECK(hatch(0.26f, 0.25f) == 1.0f);  // (-0.48, -0.5) is 0.014 from y = x
    CHECK(hatch(0.76f, 0.25f) == 1.0f);  // (0.52, -0.5) is 0.014 from y = -x
}

TEST_CASE("procedural: tiled circles, cloverleafs and hexagons") {
    // texcoord, uvtiling, uvoffset, size, staggered
    auto tiled = [](const char* fn, float u, float v, float staggered, float tiling = 1) {
        return grey(fn, {Input{{u, v}}, Input{{tiling, tiling}}, Input{{0, 0}}, Input{{0.5f}}, Input{{staggered}}});
    };
    CHECK(tiled("mx_tiledcircles", 0.5f, 0.5f, 0) == 1.0f);
    CHECK(tiled("mx_tiledcircles", 0.1f, 0.5f, 0) == 0.0f);  // (-0.8, 0) in the tile's [-1, 1] square
    CHECK(tiled("mx_tiledcircles", 0.3f, 0.5f, 0) == 1.0f);
    CHECK(tiled("mx_tiledcircles", 2.3f, 0.5f, 0, 2) == 0.0f);  // tiling 2: (4.6, 1.0) -> (0.2, -1), outside
    // Staggered: discs of radius 0.25 at the vertices of a triangle grid with row height 0.866025.
    CHECK(tiled("mx_tiledcircles", 0.0f, 0.0f, 1) == 1.0f);
    CHECK(tiled("mx_tiledcircles", 0.5f, 0.433f, 1) == 0.0f);
    CHECK(tiled("mx_tiledcircles", 0.5f, 0.8f, 1) == 1.0f);  // near (0.5, 0.866)
    CHECK(tiled("mx_tiledcircles", 0.0f, 1.0f, 1) == 0.0f);  // second row is shifted by half a tile
    CHECK(tiled("mx_tiledcircles", 0.5f, 1.0f, 1) == 1.0f);
    CHECK(tiled("mx_tiledcloverleafs", 0.5f, 0.5f, 0) == 1.0f);
    CHECK(tiled("mx_tiledcloverleafs", 0.9f, 0.9f, 0) == 0.0f);
    CHECK(tiled("mx_tiledcloverleafs", 0.0f, 0.0f, 1) == 1.0f);
    CHECK(tiled("mx_tiledhexagons", 0.5f, 0.5f, 0) == 1.0f);
    CHECK(tiled("mx_tiledhexagons", 0.5f, 0.8f, 0) == 0.0f);   // (0, 0.6): beyond the 0.577 vertex
    CHECK(tiled("mx_tiledhexagons", 0.5f, 0.77f, 0) == 1.0f);  // (0, 0.54)
    CHECK(tiled("mx_tiledhexagons", 0.0f, 0.0f, 1) == 1.0f);
}

TEST_CASE("procedural: ramp_gradient blends one interval or passes the previous colour") {
    // x, interval1, interval2, color1, color2, interpolation, prev_color, interval_num, num_intervals
    auto grad = [](float x, float interpolation, float num = 1, float intervals = 2) {
        return run("mx_ramp_gradient", {Input{{x}}, Input{{0}}, Input{{1}}, Input{{0, 0, 0, 1}}, Input{{1, 1, 1, 1}},
                                        Input{{interpolation}}, Input{{9, 9, 9, 9}}, Input{{num}}, Input{{intervals}}},
                   {4})
            .lane(0);
    };
    checkNear(grad(0.5f, 0), {0.5f, 0.5f, 0.5f, 1});
    checkNear(grad(0.25f, 1), {0.15625f, 0.15625f, 0.15625f, 1});  // 0.25^2 (3 - 0.5)
    checkNear(grad(0.25f, 2), {0, 0, 0, 1});                     // step: interval2 > x -> color1
    checkNear(grad(1.5f, 2), {1, 1, 1, 1});
    checkNear(grad(2.0f, 0), {1, 1, 1, 1});                      // linear clamps at interval2
    checkNear(grad(0.0f, 0), {9, 9, 9, 9});                      // not past interval1 -> prev
    checkNear(grad(0.5f, 0, 3, 2), {9, 9, 9, 9});                // interval 3 of 2 -> prev
    checkNear(grad(0.5f, 5), {0, 0, 0, 0});                      // unknown interpolation: an unset switch input
}

TEST_CASE("procedural: ramp chains its intervals over the selected coordinate") {
    // texcoord, type, interpolation, num_intervals, (interval_k, color_k) k = 1..10
    auto ramp = [](float u, float v, float type) {
        std::vector<Input> in{Input{{u, v}}, Input{{type}}, Input{{0}}, Input{{3}}};
        const float intervals[10] = {0, 0.5f, 1, 1, 1, 1, 1, 1, 1, 1};
        const std::vector<float> colors[3] = {kRed, kGreen, kBlue};
        for (int k = 0; k < 10; ++k) {
            in.push_back(Input{{intervals[k]}});
            const std::vector<float>& c = k < 3 ? colors[k] : kBlue;
            in.push_back(Input{{c[0], c[1], c[2], c[3]}});
        }
        return run("mx_ramp", in, {4}).lane(0);
    };
    checkNear(ramp(0.25f, 0, 0), {0.5f, 0.5f, 0, 1});
    checkNear(ramp(0.75f, 0, 0), {0, 0.5f, 0.5f, 1});
    checkNear(ramp(0.0f, 0, 0), kRed);
    checkNear(ramp(1.0f, 0, 0), kBlue);
    // radial: atan2(u - 0.5, v - 0.5) / 6.28319 + 0.5; straight up is 0.5.
    checkNear(ramp(0.5f, 1.0f, 1), kGreen, 1e-4f);
    // circular: |(uv - 0.5) * 1.414|; (1, 0.5) -> 0.707.
    checkNear(ramp(1.0f, 0.5f, 2), {0, 1 - 0.414f, 0.414f, 1}, 1e-4f);
    // box: twice the larger of |u - 0.5|, |v - 0.5|; (0.9, 0.6) -> 0.8.
    checkNear(ramp(0.9f, 0.6f, 3), {0, 0.4f, 0.6f, 1}, 1e-4f);
}

namespace {

// The lattice hash again, transcribed independently of the kernel's (64-bit arithmetic masked to 32 bits).
using u64 = std::uint64_t;
constexpr u64 kMask = 0xffffffffull;
u64 rot(u64 x, int k) { return ((x << k) | (x >> (32 - k))) & kMask; }
u64 sub(u64 a, u64 b) { return (a + (kMask + 1) - b) & kMask; }
u64 word(long long v) { return static_cast<u64>(v) & kMask; }

struct Key {
    u64 a, b, c;
    void mix() {
        a = sub(a, c); a ^= rot(c, 4);  c = (c + b) & kMask;
        b = sub(b, a); b ^= rot(a, 6);  a = (a + c) & kMask;
        c = sub(c, b); c ^= rot(b, 8);  b = (b + a) & kMask;
        a = sub(a, c); a ^= rot(c, 16); c = (c + b) & kMask;
        b = sub(b, a); b ^= rot(a, 19); a = (a + c) & kMask;
        c = sub(c, b); c ^= rot(b, 4);  b = (b + a) & kMask;
    }
    u64 final() const {
        u64 x = a, y = b, z = c;
        z ^= y; z = sub(z, rot(y, 14));
        x ^= z; x = sub(x, rot(z, 11));
        y ^= x; y = sub(y, rot(x, 25));
        z ^= y; z = sub(z, rot(y, 16));
        x ^= z; x = sub(x, rot(z, 4));
        y ^= x; y = sub(y, rot(x, 14));
        z ^= y; z = sub(z, rot(y, 24));
        return z;
    }
};

Key start(int words, long long x, long long y, long long z) {
    u64 s = (0xdeadbeefull + 4ull * words + 13) & kMask;
    return {(s + word(x)) & kMask, (s + word(y)) & kMask, (s + word(z)) & kMask};
}
float unit(u64 h) { return static_cast<float>(h) / 4294967296.0f; }
// cell noise of the 4D point (x, y, z, w): a 4-word key, w added after the mix.
float cell4(long long x, long long y, long long z, long long w) {
    Key k = start(4, x, y, z);
    k.mix();
    k.a = (k.a + word(w)) & kMask;
    return unit(k.final());
}
// the third channel of the vector cell noise of (x, y, z, w): a 5-word key, channel 2 added to b.
float cell4z(long long x, long long y, long long z, long long w) {
    Key k = start(5, x, y, z);
    k.mix();
    k.a = (k.a + word(w)) & kMask;
    k.b = (k.b + 2) & kMask;
    return unit(k.final());
}

}  // namespace

TEST_CASE("procedural: flakes") {
    // size, roughness, coverage, position, normal, tangent, bitangent; outputs id, rand, presence, flakenormal
    auto flake = [](std::vector<std::vector<float>> pos, float roughness, float coverage, int n) {
        return run("mx_flake3d", {Input{{1.0f}}, Input{{roughness}}, Input{{coverage}}, Input{pos}, Input{{0, 0, 1}},
                                  Input{{1, 0, 0}}, Input{{0, 1, 0}}},
                   {1, 1, 1, 3}, n);
    };
    // No coverage: probability 0, no flake anywhere.
    auto none = flake({{0.5f, 0.5f, 0.5f}, {3.2f, -1.7f, 8.9f}}, 0.1f, 0.0f, 2);
    for (int i = 0; i < 2; ++i) {
        CHECK(none.lane(i, 0)[0] == 0.0f);
        CHECK(none.lane(i, 1)[0] == 0.0f);
        CHECK(none.lane(i, 2)[0] == 0.0f);
        checkNear(none.lane(i, 3), {0, 0, 1});
    }
    // Full coverage at cell centres: the winning flake is one of the 27 cells around; its presence is that
    // cell's priority (cell noise of (cell, 3)) and its rand the third channel of the vector cell noise of
    // (cell, 2); id = int(rand * (2^24 - 1)). Roughness 0 keeps the base normal.
    std::vector<std::vector<float>> pos;
    for (int i = 0; i < 16; ++i) pos.push_back({0.5f + static_cast<float>(i % 4) - 2, 0.5f + static_cast<float>(i / 4), 0.5f - 1.0f * (i % 3)});
    auto r = flake(pos, 0.0f, 1.0f, 16);
    int found = 0;
    for (int i = 0; i < 16; ++i) {
        float presence = r.lane(i, 2)[0];
        if (presence <= 0.0f) continue;
        ++found;
        long long bx = static_cast<long long>(std::floor(pos[i][0])), by = static_cast<long long>(std::floor(pos[i][1])),
                  bz = static_cast<long long>(std::floor(pos[i][2]));
        bool matched = false;
        for (int dx = -1; dx <= 1 && !matched; ++dx)
            for (int dy = -1; dy <= 1 && !matched; ++dy)
                for (int dz = -1; dz <= 1 && !matched; ++dz)
                    if (cell4(bx + dx, by + dy, bz + dz, 3) == presence && cell4z(bx + dx, by + dy, bz + dz, 2) == r.lane(i, 1)[0])
                        matched = true;
        CHECK(matched);
        CHECK(r.lane(i, 0)[0] == static_cast<float>(static_cast<int>(r.lane(i, 1)[0] * 16777215.0f)));
        checkNear(r.lane(i, 3), {0, 0, 1});
    }
    CHECK(found > 8);  // probability 0.934 per cell: nearly every centre is covered
    // flake2d is flake3d at z = 0.
    auto f2 = run("mx_flake2d", {Input{{0.3f}}, Input{{0.5f}}, Input{{0.8f}}, Input{{1.7f, 2.2f}}, Input{{0, 0, 1}},
                                 Input{{1, 0, 0}}, Input{{0, 1, 0}}},
                  {1, 1, 1, 3});
    auto f3 = run("mx_flake3d", {Input{{0.3f}}, Input{{0.5f}}, Input{{0.8f}}, Input{{1.7f, 2.2f, 0.0f}}, Input{{0, 0, 1}},
                                 Input{{1, 0, 0}}, Input{{0, 1, 0}}},
                  {1, 1, 1, 3});
    for (int o = 0; o < 4; ++o) checkNear(f2.lane(0, o), f3.lane(0, o));
    // A rough flake tilts the normal but keeps it unit length.
    auto rough = flake(pos, 0.8f, 1.0f, 16);
    for (int i = 0; i < 16; ++i) {
        const auto& n = rough.lane(i, 3);
        CHECK(n[0] * n[0] + n[1] * n[1] + n[2] * n[2] == doctest::Approx(1.0f));
    }
}
