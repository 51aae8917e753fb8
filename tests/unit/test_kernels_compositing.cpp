// Compositing kernels against values worked out by hand from the official formulas (see the comments).

#include <cmath>

#include "kernel_harness.h"

using kernel_test::checkNear;
using kernel_test::Input;
using kernel_test::run;

TEST_CASE("compositing: premult and unpremult") {
    // (0.8, 0.4, 0.2) * 0.5
    checkNear(run("mx_premult", {{0.8f, 0.4f, 0.2f, 0.5f}}, {4}).lane(0), {0.4f, 0.2f, 0.1f, 0.5f});
    // (0.4, 0.2, 0.1) / 0.5
    checkNear(run("mx_unpremult", {{0.4f, 0.2f, 0.1f, 0.5f}}, {4}).lane(0), {0.8f, 0.4f, 0.2f, 0.5f});
    // alpha 0: OSL's division by zero gives 0 (documented), never inf or NaN
    checkNear(run("mx_unpremult", {{0.4f, 0.2f, 0.1f, 0.0f}}, {4}).lane(0), {0.0f, 0.0f, 0.0f, 0.0f});
}

TEST_CASE("compositing: plus, minus, difference, screen") {
    // fg 0.25, bg 0.5, mix 1: 0.75, 0.25, |0.5 - 0.25| = 0.25, 1 - 0.75 * 0.5 = 0.625
    checkNear(run("mx_plus", {{0.25f}, {0.5f}, {1.0f}}, {1}).lane(0), {0.75f});
    checkNear(run("mx_minus", {{0.25f}, {0.5f}, {1.0f}}, {1}).lane(0), {0.25f});
    checkNear(run("mx_difference", {{0.75f}, {0.5f}, {1.0f}}, {1}).lane(0), {0.25f});
    checkNear(run("mx_screen", {{0.25f}, {0.5f}, {1.0f}}, {1}).lane(0), {0.625f});
    // mix 0.5 over color3: plus (0.1+0.2, 0.3+0.4, 0.5+0.6) * 0.5 + bg * 0.5 = bg + fg/2 = (0.25, 0.55, 0.85)
    checkNear(run("mx_plus", {{0.1f, 0.3f, 0.5f}, {0.2f, 0.4f, 0.6f}, {0.5f}}, {3}).lane(0), {0.25f, 0.55f, 0.85f});
    // difference color4, mix 0.5: |b - f| = (0.5, 0.5, 0, 0.25); 0.5 * that + 0.5 * bg(1, 0, 0.5, 0.5)
    checkNear(run("mx_difference", {{0.5f, 0.5f, 0.5f, 0.25f}, {1.0f, 0.0f, 0.5f, 0.5f}, {0.5f}}, {4}).lane(0),
              {0.75f, 0.25f, 0.25f, 0.375f});
}

TEST_CASE("compositing: burn and dodge, with the official zero guards") {
    // burn: 1 - (1 - 0.5) / 0.8 = 1 - 0.625 = 0.375; mix 0.5 -> 0.5 * 0.375 + 0.5 * 0.5 = 0.4375
    checkNear(run("mx_burn", {{0.8f}, {0.5f}, {1.0f}}, {1}).lane(0), {0.375f});
    checkNear(run("mx_burn", {{0.8f}, {0.5f}, {0.5f}}, {1}).lane(0), {0.4375f});
    // fg = 0: 0 whatever mix and bg
    checkNear(run("mx_burn", {{0.0f, 0.8f, 0.0f}, {0.5f, 0.5f, 0.9f}, {0.5f}}, {3}).lane(0), {0.0f, 0.4375f, 0.0f});
    // dodge: 0.5 / (1 - 0.75) = 2; mix 0.25 -> 0.25 * 2 + 0.75 * 0.5 = 0.875
    checkNear(run("mx_dodge", {{0.75f}, {0.5f}, {1.0f}}, {1}).lane(0), {2.0f});
    checkNear(run("mx_dodge", {{0.75f}, {0.5f}, {0.25f}}, {1}).lane(0), {0.875f});
    // fg = 1: 0
    checkNear(run("mx_dodge", {{1.0f, 0.0f, 0.0f, 0.5f}, {0.5f, 0.5f, 0.5f, 0.5f}, {1.0f}}, {4}).lane(0), {0.0f, 0.5f, 0.5f, 1.0f});
}

TEST_CASE("compositing: overlay") {
    // bg 0.25 < 0.5: 2 * 0.5 * 0.25 = 0.25; bg 0.75 >= 0.5: 1 - 2 * 0.5 * 0.25 = 0.75; bg 0.5: 1 - 2 * 0.5 * 0.5 = 0.5
    checkNear(run("mx_overlay", {{0.5f, 0.5f, 0.5f}, {0.25f, 0.75f, 0.5f}, {1.0f}}, {3}).lane(0), {0.25f, 0.75f, 0.5f});
    // fg 0.8, bg 0.2: 2 * 0.16 = 0.32; mix 0.5 -> 0.2 * 0.5 + 0.32 * 0.5 = 0.26
    checkNear(run("mx_overlay", {{0.8f}, {0.2f}, {0.5f}}, {1}).lane(0), {0.26f});
}

TEST_CASE("compositing: disjointover") {
    // f + b = 0.3 + 0.4 <= 1: F + B = (0.3, 0.5, 0.7); alpha 0.7
    checkNear(run("mx_disjointover", {{0.1f, 0.2f, 0.3f, 0.3f}, {0.2f, 0.3f, 0.4f, 0.4f}, {1.0f}}, {4}).lane(0),
              {0.3f, 0.5f, 0.7f, 0.7f});
    // f + b = 0.75 + 0.5 > 1: F + B (1 - 0.75) / 0.5 = F + B / 2; alpha min(1.25, 1) = 1
    checkNear(run("mx_disjointover", {{0.4f, 0.2f, 0.0f, 0.75f}, {0.2f, 0.4f, 0.8f, 0.5f}, {1.0f}}, {4}).lane(0),
              {0.5f, 0.4f, 0.4f, 1.0f});
    // the same with mix 0.5: 0.5 * result + 0.5 * bg -> (0.35, 0.4, 0.6, 0.75)
    checkNear(run("mx_disjointover", {{0.4f, 0.2f, 0.0f, 0.75f}, {0.2f, 0.4f, 0.8f, 0.5f}, {0.5f}}, {4}).lane(0),
              {0.35f, 0.4f, 0.6f, 0.75f});
    // f + b > 1 with b = 0 (f = 1.5): colour 0 (official guard), alpha min(1.5, 1) = 1
    checkNear(run("mx_disjointover", {{0.4f, 0.2f, 0.1f, 1.5f}, {0.2f, 0.4f, 0.8f, 0.0f}, {1.0f}}, {4}).lane(0),
              {0.0f, 0.0f, 0.0f, 1.0f});
}

TEST_CASE("compositing: in, mask, out, matte, over") {
    const Input fg{0.8f, 0.6f, 0.4f, 0.5f};
    const Input bg{0.2f, 0.4f, 0.6f, 0.25f};
    // in: F b -> fg * 0.25 = (0.2, 0.15, 0.1, 0.125)
    checkNear(run("mx_in", {fg, bg, {1.0f}}, {4}).lane(0), {0.2f, 0.15f, 0.1f, 0.125f});
    // mask: B f -> bg * 0.5 = (0.1, 0.2, 0.3, 0.125)
    checkNear(run("mx_mask", {fg, bg, {1.0f}}, {4}).lane(0), {0.1f, 0.2f, 0.3f, 0.125f});
    // out: F (1 - b) -> fg * 0.75 = (0.6, 0.45, 0.3, 0.375)
    checkNear(run("mx_out", {fg, bg, {1.0f}}, {4}).lane(0), {0.6f, 0.45f, 0.3f, 0.375f});
    // matte: F f + B (1 - f) = 0.5 F + 0.5 B = (0.5, 0.5, 0.5); alpha f + b (1 - f) = 0.5 + 0.125 = 0.625
    checkNear(run("mx_matte", {fg, bg, {1.0f}}, {4}).lane(0), {0.5f, 0.5f, 0.5f, 0.625f});
    // over: F + B (1 - f) = F + 0.5 B = (0.9, 0.8, 0.7); alpha 0.5 + 0.125 = 0.625
    checkNear(run("mx_over", {fg, bg, {1.0f}}, {4}).lane(0), {0.9f, 0.8f, 0.7f, 0.625f});
    // over with mix 0.5: 0.5 * (0.9, 0.8, 0.7, 0.625) + 0.5 * bg = (0.55, 0.6, 0.65, 0.4375)
    checkNear(run("mx_over", {fg, bg, {0.5f}}, {4}).lane(0), {0.55f, 0.6f, 0.65f, 0.4375f});
    // in with mix 0: bg unchanged
    checkNear(run("mx_in", {fg, bg, {0.0f}}, {4}).lane(0), {0.2f, 0.4f, 0.6f, 0.25f});
}

TEST_CASE("compositing: inside and outside") {
    // 0.8 * 0.25 = 0.2; 0.8 * 0.75 = 0.6
    checkNear(run("mx_inside", {{0.8f}, {0.25f}}, {1}).lane(0), {0.2f});
    checkNear(run("mx_outside", {{0.8f}, {0.25f}}, {1}).lane(0), {0.6f});
    // colour4: every channel, alpha too
    checkNear(run("mx_inside", {{0.4f, 0.8f, 1.0f, 0.5f}, {0.5f}}, {4}).lane(0), {0.2f, 0.4f, 0.5f, 0.25f});
    checkNear(run("mx_outside", {{0.4f, 0.8f, 1.0f}, {0.25f}}, {3}).lane(0), {0.3f, 0.6f, 0.75f});
}

TEST_CASE("compositing: mix, float and per-component amounts") {
    // 0.2 * (1 - 0.25) + 1 * 0.25 = 0.15 + 0.25 = 0.4
    checkNear(run("mx_mix", {{1.0f}, {0.2f}, {0.25f}}, {1}).lane(0), {0.4f});
    // vector3 with a float mix 0.5: midpoints
    checkNear(run("mx_mix", {{1, 2, 3}, {3, 2, 1}, {0.5f}}, {3}).lane(0), {2.0f, 2.0f, 2.0f});
    // color3_color3: per-channel amounts 0, 0.5, 1 -> bg, midpoint, fg
    checkNear(run("mx_mix", {{1, 1, 1}, {0, 0, 0}, {0.0f, 0.5f, 1.0f}}, {3}).lane(0), {0.0f, 0.5f, 1.0f});
    // vector2 per lane: mix 0 on lane 0, 1 on lane 1
    auto r = run("mx_mix", {{5.0f, 6.0f}, {1.0f, 2.0f}, Input(std::vector<std::vector<float>>{{0.0f}, {1.0f}})}, {2}, 2);
    checkNear(r.lane(0), {1.0f, 2.0f});
    checkNear(r.lane(1), {5.0f, 6.0f});
}
