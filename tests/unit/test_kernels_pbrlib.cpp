// The pbrlib utility kernels against values worked out by hand from the official genglsl formulas.

#include <cmath>

#include "kernel_harness.h"

using kernel_test::checkNear;
using kernel_test::run;
using kernel_test::scalars;

TEST_CASE("pbrlib: roughness_anisotropy squares the roughness and splits it by the anisotropy") {
    // 0.5^2 = 0.25; aspect sqrt(1 - 0.5) = 0.70710678: x = 0.25 / 0.7071 = 0.35355339, y = 0.25 * 0.7071
    checkNear(run("mx_roughness_anisotropy", {{0.5f}, {0.5f}}, {2}).lane(0), {0.35355339f, 0.17677670f});
    // no anisotropy: x = y = 0.25
    checkNear(run("mx_roughness_anisotropy", {{0.5f}, {0.0f}}, {2}).lane(0), {0.25f, 0.25f});
    // anisotropy 0.99 clamps to 0.98: aspect sqrt(0.02) = 0.14142136; x = 0.81 / 0.1414 > 1 caps at 1,
    // y = 0.81 * 0.14142136 = 0.11455130
    checkNear(run("mx_roughness_anisotropy", {{0.9f}, {0.99f}}, {2}).lane(0), {1.0f, 0.11455130f});
    // roughness 0 stays at the smallest roughness, 1e-8
    checkNear(run("mx_roughness_anisotropy", {{0.0f}, {0.0f}}, {2}).lane(0), {1e-8f, 1e-8f});
}

TEST_CASE("pbrlib: roughness_dual squares each component, clamped to [1e-8, 1]") {
    // 0.5^2 = 0.25, 0.2^2 = 0.04; 2^2 = 4 clamps to 1; 0 clamps to 1e-8; -0.5 squares to 0.25 as genglsl does
    checkNear(run("mx_roughness_dual", {{0.5f, 0.2f}}, {2}).lane(0), {0.25f, 0.04f});
    checkNear(run("mx_roughness_dual", {{2.0f, 0.0f}}, {2}).lane(0), {1.0f, 1e-8f});
    checkNear(run("mx_roughness_dual", {{0.1f, -0.5f}}, {2}).lane(0), {0.01f, 0.25f});
}

TEST_CASE("pbrlib: blackbody follows the Planckian locus approximation") {
    // 5000 K (the default): u = 0.2, x = -3.0258469 u^3 + 2.1070379 u^2 + 0.2226347 u + 0.240390 = 0.34499168,
    // y = 3.0817580 x^3 - 5.87338670 x^2 + 3.75112997 x - 0.37001483 = 0.35158667; XYZ = (x/y, 1, (1-x-y)/y)
    // = (0.98123286, 1, 0.86298604) times the XYZ-to-Rec.709 rows
    const auto at5000 = run("mx_blackbody", {{5000.0f}}, {3}).lane(0);
    checkNear(at5000, {1.21231839f, 0.96088919f, 0.76285329f});
    // unit luminance: 0.2126 R + 0.7152 G + 0.0722 B = 1
    CHECK(0.2126f * at5000[0] + 0.7152f * at5000[1] + 0.0722f * at5000[2] == doctest::Approx(1.0f).epsilon(1e-3));
    // 3000 K uses the middle pieces (x cubic for t < 4000 K, y cubic for 2222 K <= t < 4000 K)
    checkNear(run("mx_blackbody", {{3000.0f}}, {3}).lane(0), {1.76676268f, 0.84557018f, 0.27262824f});
    // 2000 K the low y piece
    checkNear(run("mx_blackbody", {{2000.0f}}, {3}).lane(0), {2.52230047f, 0.64648400f, 0.02004825f});
    // below 1667 K the temperature clamps to 1667 K, whose blue is negative and cut to 0; above 25000 K to 25000 K
    checkNear(run("mx_blackbody", {{1000.0f}}, {3}).lane(0), run("mx_blackbody", {{1667.0f}}, {3}).lane(0));
    CHECK(run("mx_blackbody", {{1000.0f}}, {3}).lane(0)[2] == 0.0f);
    checkNear(run("mx_blackbody", {{30000.0f}}, {3}).lane(0), {0.72726149f, 0.98754219f, 1.92704169f});
    checkNear(run("mx_blackbody", {{30000.0f}}, {3}).lane(0), run("mx_blackbody", {{25000.0f}}, {3}).lane(0));
}

TEST_CASE("pbrlib: artistic_ior inverts Gulbrandsen's reflectivity and edge colour") {
    // per component (r, g): (0.25, 1): n = (1 - 0.25) / (1 + 0.25) = 0.6, k^2 = (1.6^2 * 0.25 - 0.4^2) / 0.75
    // = 0.64, k = 0.8. (0.5, 0.5): n = the mean of (1 + sqrt 0.5) / (1 - sqrt 0.5) = 5.82842712 and
    // 0.5 / 1.5, 3.08088023; k^2 = (4.08088023^2 * 0.5 - 2.08088023^2) / 0.5 = 7.99345839.
    // (1, 1.5): r clamps to 0.99, g to 1: n = 0.01 / 1.99 = 0.00502513,
    // k^2 = (1.00502513^2 * 0.99 - 0.99497487^2) / 0.01 = 0.99997475
    const auto r = run("mx_artistic_ior", {{0.25f, 0.5f, 1.0f}, {1.0f, 0.5f, 1.5f}}, {3, 3});
    checkNear(r.lane(0, 0), {0.6f, 3.08088023f, 0.00502513f});
    checkNear(r.lane(0, 1), {0.8f, 2.82727048f, 0.99998737f}, 1e-4f);
    // the edge colour alone: g = 0 gives the largest n, (1 + sqrt r) / (1 - sqrt r), 5.82842712 for r = 0.5
    CHECK(run("mx_artistic_ior", {{0.5f, 0.5f, 0.5f}, {0.0f, 0.0f, 0.0f}}, {3, 3}).lane(0, 0)[0] == doctest::Approx(5.82842712f));
    // the defaults (a gold)
    const auto gold = run("mx_artistic_ior", {{0.944f, 0.776f, 0.373f}, {0.998f, 0.981f, 0.751f}}, {3, 3});
    checkNear(gold.lane(0, 0), {0.16757730f, 0.42381244f, 1.37329640f}, 1e-4f);
    checkNear(gold.lane(0, 1), {3.25677302f, 2.35389835f, 1.76876391f}, 1e-4f);
}

TEST_CASE("pbrlib: deon_hair_absorption_from_melanin") {
    // concentration 1 is capped: melanin = -log(1e-4) = 9.21034037; redness 0 makes it all eumelanin, whose
    // colour 0.5 absorbs -log(0.5) = 0.69314718 each: 6.38412146
    checkNear(run("mx_deon_hair_absorption_from_melanin", {{1.0f}, {0.0f}, {0.5f, 0.5f, 0.5f}, {1.0f, 1.0f, 1.0f}}, {3}).lane(0),
              {6.38412146f, 6.38412146f, 6.38412146f}, 1e-4f);
    // the defaults: melanin = -log(0.75) = 0.28768207, half of it each kind:
    // 0.14384104 * (-log eumelanin - log pheomelanin) per component
    checkNear(run("mx_deon_hair_absorption_from_melanin",
                  {{0.25f}, {0.5f}, {0.657704f, 0.498077f, 0.254107f}, {0.829444f, 0.67032f, 0.349938f}}, {3})
                  .lane(0),
              {0.08716766f, 0.15779371f, 0.34809518f}, 1e-4f);
}

TEST_CASE("pbrlib: chiang_hair_absorption_from_color") {
    // b = 0.2: f = 5.969 - 0.043 + 0.10128 - 0.08584 + 0.00891840 + 0.0000784 = 5.9504368;
    // colour 1 absorbs nothing; 0.5: (log 0.5 / f)^2 = 0.01356917; 0 clamps to 0.001: (log 0.001 / f)^2 = 1.34764714
    checkNear(run("mx_chiang_hair_absorption_from_color", {{1.0f, 0.5f, 0.0f}, {0.2f}}, {3}).lane(0),
              {0.0f, 0.01356917f, 1.34764714f}, 1e-4f);
}

TEST_CASE("pbrlib: chiang_hair_roughness") {
    // the defaults l = 0.1, a = 0.2: v = (0.0726 + 0.00812 + 3.7e-20)^2 = 0.00651572;
    // s = 0.053 + 0.04776 + 5.372 * 0.2^22 = 0.10076; TT scales v by 0.5^2, TRT by 2^2
    const auto r = run("mx_chiang_hair_roughness", {{0.1f}, {0.2f}, {0.5f}, {2.0f}}, {2, 2, 2});
    checkNear(r.lane(0, 0), {0.00651572f, 0.10076f}, 1e-4f);
    checkNear(r.lane(0, 1), {0.00162893f, 0.10076f}, 1e-4f);
    checkNear(r.lane(0, 2), {0.02606287f, 0.10076f}, 1e-4f);
    // roughnesses clamp to 1: v = (0.726 + 0.812 + 3.7)^2 = 27.436644, s = 0.265 + 1.194 + 5.372 = 6.831
    checkNear(run("mx_chiang_hair_roughness", {{3.0f}, {3.0f}, {1.0f}, {1.0f}}, {2, 2, 2}).lane(0, 0), {27.436644f, 6.831f}, 1e-4f);
}

TEST_CASE("pbrlib: the utility kernels are per lane") {
    const auto r = run("mx_roughness_anisotropy", {scalars({0.5f, 1.0f}), scalars({0.0f, 0.0f})}, {2}, 2);
    checkNear(r.lane(0), {0.25f, 0.25f});
    checkNear(r.lane(1), {1.0f, 1.0f});
    for (const char* name : {"mx_roughness_anisotropy", "mx_roughness_dual", "mx_blackbody", "mx_artistic_ior",
                             "mx_deon_hair_absorption_from_melanin", "mx_chiang_hair_absorption_from_color",
                             "mx_chiang_hair_roughness"}) {
        const auto* kernel = mxkit::eval::findKernel(name);
        REQUIRE_MESSAGE(kernel, name);
        CHECK_FALSE(kernel->readsGeometry);
    }
}
