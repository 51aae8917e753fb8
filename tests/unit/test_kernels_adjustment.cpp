// Adjustment kernels against values worked out by hand from the official formulas (see the comments).

#include "kernel_harness.h"

using kernel_test::checkNear;
using kernel_test::Input;
using kernel_test::run;

TEST_CASE("adjustment: remap float, FA and per-component variants") {
    // 1 + (0.25 - 0) * (3 - 1) / (0.5 - 0) = 1 + 0.5 / 0.5 = 2
    checkNear(run("mx_remap", {{0.25f}, {0.0f}, {0.5f}, {1.0f}, {3.0f}}, {1}).lane(0), {2.0f});
    // color3FA: 10 + x * (20 - 10) / (2 - 0) = 10 + 5x for x = 0.2, 0.5, 1
    checkNear(run("mx_remap", {{0.2f, 0.5f, 1.0f}, {0.0f}, {2.0f}, {10.0f}, {20.0f}}, {3}).lane(0), {11.0f, 12.5f, 15.0f});
    // vector3: (1-0)*1/2 = 0.5, (2-1)*10/2 = 5, (3-2)*100/2 = 50
    checkNear(run("mx_remap", {{1, 2, 3}, {0, 1, 2}, {2, 3, 4}, {0, 0, 0}, {1, 10, 100}}, {3}).lane(0), {0.5f, 5.0f, 50.0f});
}

TEST_CASE("adjustment: remap runs every lane in use") {
    // in = 0, 1, 2 over [0, 4] -> [0, 1]: 0, 0.25, 0.5
    auto r = run("mx_remap", {Input(std::vector<std::vector<float>>{{0.0f}, {1.0f}, {2.0f}}), {0.0f}, {4.0f}, {0.0f}, {1.0f}}, {1}, 3);
    checkNear(r.lane(0), {0.0f});
    checkNear(r.lane(1), {0.25f});
    checkNear(r.lane(2), {0.5f});
}

TEST_CASE("adjustment: smoothstep") {
    // t = 0.25: 0.25^2 * (3 - 0.5) = 0.0625 * 2.5 = 0.15625
    checkNear(run("mx_smoothstep", {{0.25f}, {0.0f}, {1.0f}}, {1}).lane(0), {0.15625f});
    checkNear(run("mx_smoothstep", {{1.0f}, {0.0f}, {1.0f}}, {1}).lane(0), {1.0f});
    checkNear(run("mx_smoothstep", {{-1.0f}, {0.0f}, {1.0f}}, {1}).lane(0), {0.0f});
    // low == high: the `in >= high` test comes first, so in == high gives 1 (official genglsl order)
    checkNear(run("mx_smoothstep", {{0.5f}, {0.5f}, {0.5f}}, {1}).lane(0), {1.0f});
    // vector2FA: t = 0.5 -> 0.25 * 2 = 0.5; t = 0.75 -> 0.5625 * 1.5 = 0.84375
    checkNear(run("mx_smoothstep", {{0.5f, 0.75f}, {0.0f}, {1.0f}}, {2}).lane(0), {0.5f, 0.84375f});
    // color3: (1 in [0,2]) t = 0.5 -> 0.5; (2 in [2,4]) at low -> 0; (3 in [2,4]) t = 0.5 -> 0.5
    checkNear(run("mx_smoothstep", {{1, 2, 3}, {0, 2, 2}, {2, 4, 4}}, {3}).lane(0), {0.5f, 0.0f, 0.5f});
}

TEST_CASE("adjustment: luminance") {
    // ACEScg: 0.2722287*1 + 0.6740818*0.5 + 0.0536895*0.25 = 0.622691975
    const float y = 0.622691975f;
    checkNear(run("mx_luminance", {{1.0f, 0.5f, 0.25f}, {0.2722287f, 0.6740818f, 0.0536895f}}, {3}).lane(0), {y, y, y});
    // rec709 on grey 0.5: 0.5 * (0.2126 + 0.7152 + 0.0722) = 0.5; alpha 0.3 kept
    checkNear(run("mx_luminance", {{0.5f, 0.5f, 0.5f, 0.3f}, {0.2126f, 0.7152f, 0.0722f}}, {4}).lane(0), {0.5f, 0.5f, 0.5f, 0.3f});
}

TEST_CASE("adjustment: rgbtohsv") {
    checkNear(run("mx_rgbtohsv", {{1, 0, 0}}, {3}).lane(0), {0.0f, 1.0f, 1.0f});
    // green max: h = (2 + (0 - 0) / 1) / 6 = 1/3
    checkNear(run("mx_rgbtohsv", {{0, 1, 0}}, {3}).lane(0), {1.0f / 3.0f, 1.0f, 1.0f});
    // (0.2, 0.4, 0.8): v = 0.8, chroma 0.6, s = 0.75, h = (4 + (0.2 - 0.4) / 0.6) / 6 = (11/3) / 6 = 0.6111111
    checkNear(run("mx_rgbtohsv", {{0.2f, 0.4f, 0.8f}}, {3}).lane(0), {0.6111111f, 0.75f, 0.8f});
    // (1, 0, 0.5): red max, h = (0 - 0.5) / 1 / 6 = -1/12, wrapped to 11/12; alpha passes
    checkNear(run("mx_rgbtohsv", {{1.0f, 0.0f, 0.5f, 0.4f}}, {4}).lane(0), {11.0f / 12.0f, 1.0f, 1.0f, 0.4f});
    // black: v = 0, so s = 0 and h = 0
    checkNear(run("mx_rgbtohsv", {{0, 0, 0}}, {3}).lane(0), {0.0f, 0.0f, 0.0f});
}

TEST_CASE("adjustment: hsvtorgb") {
    // h = 11/18 -> 6h = 3.6667: sextant 3, f = 2/3; p = 0.8*0.25 = 0.2, q = 0.8*(1 - 0.75*2/3) = 0.4 -> (p, q, v)
    checkNear(run("mx_hsvtorgb", {{0.6111111f, 0.75f, 0.8f}}, {3}).lane(0), {0.2f, 0.4f, 0.8f});
    // h = 1.25 wraps to 0.25 -> 6h = 1.5: sextant 1, f = 0.5, q = 0.5, p = 0 -> (q, v, p)
    checkNear(run("mx_hsvtorgb", {{1.25f, 1.0f, 1.0f}}, {3}).lane(0), {0.5f, 1.0f, 0.0f});
    // h = -0.25 wraps to 0.75 -> 4.5: sextant 4, f = 0.5, t = 0.5, p = 0 -> (t, p, v)
    checkNear(run("mx_hsvtorgb", {{-0.25f, 1.0f, 1.0f}}, {3}).lane(0), {0.5f, 0.0f, 1.0f});
    // s below 1e-4 is grey at v; alpha passes
    checkNear(run("mx_hsvtorgb", {{0.3f, 0.00005f, 0.7f, 0.9f}}, {4}).lane(0), {0.7f, 0.7f, 0.7f, 0.9f});
}

namespace {
// colorcorrect inputs in nodedef order: in, hue, saturation, gamma, lift, gain, contrast, contrastpivot, exposure.
std::vector<Input> colorcorrect(Input in, float hue, float saturation, float gamma, float lift, float gain, float contrast,
                                float pivot, float exposure) {
    return {std::move(in), {hue}, {saturation}, {gamma}, {lift}, {gain}, {contrast}, {pivot}, {exposure}};
}
}  // namespace

TEST_CASE("adjustment: colorcorrect") {
    // Defaults are the identity.
    checkNear(run("mx_colorcorrect", colorcorrect({0.2f, 0.4f, 0.8f}, 0, 1, 1, 0, 1, 1, 0.5f, 0), {3}).lane(0), {0.2f, 0.4f, 0.8f});
    // Grey 0.5 (hue and saturation change nothing: the ACEScg coefficients sum to 1):
    // gamma 2: sqrt(0.5) = 0.70710678; lift 0.1: *0.9 + 0.1 = 0.73639610; gain 2: 1.47279221;
    // contrast 1.5 about 0.5: (1.47279221 - 0.5) * 1.5 + 0.5 = 1.95918831; exposure 1: *2 = 3.91837662
    const float v = 3.91837662f;
    checkNear(run("mx_colorcorrect", colorcorrect({0.5f, 0.5f, 0.5f}, 0.3f, 0.5f, 2, 0.1f, 2, 1.5f, 0.5f, 1), {3}).lane(0), {v, v, v});
    // Red, hue + 1/3 -> green (0, 1, 0); saturation 0 -> its ACEScg luminance 0.6740818 everywhere; alpha kept
    const float g = 0.6740818f;
    checkNear(run("mx_colorcorrect", colorcorrect({1.0f, 0.0f, 0.0f, 0.25f}, 1.0f / 3.0f, 0, 1, 0, 1, 1, 0.5f, 0), {4}).lane(0),
              {g, g, g, 0.25f});
    // Green, saturation 2: 0.6740818 * (1 - 2) + 2c -> (-0.6740818, 1.3259182, -0.6740818); gamma 2 keeps the
    // sign: -sqrt(0.6740818) = -0.82102485, sqrt(1.3259182) = 1.15148521
    checkNear(run("mx_colorcorrect", colorcorrect({0, 1, 0}, 0, 2, 2, 0, 1, 1, 0.5f, 0), {3}).lane(0),
              {-0.82102485f, 1.15148521f, -0.82102485f});
}
