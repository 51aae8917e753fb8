// The cmlib colour-transform kernels against values worked out by hand from the cmlib nodegraphs.

#include "kernel_harness.h"

using kernel_test::checkNear;
using kernel_test::run;

TEST_CASE("cmlib: every colour transform node has a kernel with a prepare step") {
    for (const char* name : {"mx_g18_rec709_to_lin_rec709", "mx_g22_rec709_to_lin_rec709", "mx_rec709_display_to_lin_rec709",
                             "mx_acescg_to_lin_rec709", "mx_g22_ap1_to_lin_rec709", "mx_srgb_texture_to_lin_rec709",
                             "mx_lin_adobergb_to_lin_rec709", "mx_adobergb_to_lin_rec709", "mx_srgb_displayp3_to_lin_rec709",
                             "mx_lin_displayp3_to_lin_rec709"}) {
        const auto* k = mxkit::eval::findKernel(name);
        REQUIRE_MESSAGE(k, name);
        const bool hasPrepare = k->prepare != nullptr;
        CHECK_MESSAGE(hasPrepare, name);
        CHECK_FALSE(k->readsGeometry);
        // colour 0 is 0 in every space
        checkNear(run(name, {{0.0f, 0.0f, 0.0f}}, {3}).lane(0), {0.0f, 0.0f, 0.0f});
    }
}

TEST_CASE("cmlib: transfer-function nodes") {
    // ((0.5 + 0.055) / 1.055)^2.4 = 0.21404114; 0.04 <= 0.04045 so 0.04 / 12.92 = 0.0030959752; alpha kept
    checkNear(run("mx_srgb_texture_to_lin_rec709", {{0.5f, 0.04f, 1.0f, 0.3f}}, {4}).lane(0), {0.21404114f, 0.0030959752f, 1.0f, 0.3f});
    // 0.5^1.8 = 0.28717459; negatives clamp to 0; 1 stays 1
    checkNear(run("mx_g18_rec709_to_lin_rec709", {{0.5f, -0.5f, 1.0f}}, {3}).lane(0), {0.28717459f, 0.0f, 1.0f});
    // 0.5^2.2 = 0.21763764
    checkNear(run("mx_g22_rec709_to_lin_rec709", {{0.5f, 0.5f, 0.5f, 1.0f}}, {4}).lane(0), {0.21763764f, 0.21763764f, 0.21763764f, 1.0f});
    // 0.5^2.4 = 0.18946457
    checkNear(run("mx_rec709_display_to_lin_rec709", {{0.5f, 0.0f, 0.5f}}, {3}).lane(0), {0.18946457f, 0.0f, 0.18946457f});
}

TEST_CASE("cmlib: matrix nodes") {
    // acescg on green: the second row of cmlib's matrix33 (row-vector form)
    checkNear(run("mx_acescg_to_lin_rec709", {{0.0f, 1.0f, 0.0f}}, {3}).lane(0), {-0.621792120657f, 1.140804736575f, -0.128968976065f});
    // g22_ap1 (0.5, 0, 0): 0.5^2.2 = 0.21763764 times the first row (1.705050992658, -0.130256417507, -0.024003356805)
    checkNear(run("mx_g22_ap1_to_lin_rec709", {{0.5f, 0.0f, 0.0f, 0.7f}}, {4}).lane(0), {0.37108328f, -0.02834870f, -0.00522403f, 0.7f});
    // lin_adobergb on red: first row (1.39835574, -2.5e-16, 2.8e-17)
    checkNear(run("mx_lin_adobergb_to_lin_rec709", {{1.0f, 0.0f, 0.0f}}, {3}).lane(0), {1.39835574f, 0.0f, 0.0f});
    // adobergb grey 0.5: 0.5^(563/256) = 0.21775553, and grey stays grey (rows sum to 1)
    checkNear(run("mx_adobergb_to_lin_rec709", {{0.5f, 0.5f, 0.5f}}, {3}).lane(0), {0.21775553f, 0.21775553f, 0.21775553f});
    // lin_displayp3 on blue: third row (0.00000006, -0.00000001, 1.09828925)
    checkNear(run("mx_lin_displayp3_to_lin_rec709", {{0.0f, 0.0f, 1.0f}}, {3}).lane(0), {0.0f, 0.0f, 1.09828925f});
    // srgb_displayp3 (0.5, 0, 0): 0.21404114 * (1.22493029, -0.04205868, -0.01964128)
    checkNear(run("mx_srgb_displayp3_to_lin_rec709", {{0.5f, 0.0f, 0.0f}}, {3}).lane(0), {0.26218548f, -0.00900229f, -0.00420404f});
}
