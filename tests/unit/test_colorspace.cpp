// The colour-space module against published values and values worked out by hand from the cmlib formulas.

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "mxkit/eval/colorspace.h"
#include "ocio_config.h"
#include "mxkit/model/colorspaces.h"

using namespace mxkit::eval;

namespace {

// Converts one colour through the transform from `source` to `target`.
std::vector<float> convert(const char* source, const char* target, std::vector<float> color) {
    ColorTransformResult t = colorTransform(source, target);
    REQUIRE_MESSAGE(t, t.error);
    std::vector<float> out(color.size());
    // one lane, so the stride between components is 1
    applyColorTransform(*t.transform, color.data(), out.data(), static_cast<int>(color.size()), 1, 1);
    return out;
}

void checkNear(const std::vector<float>& got, const std::vector<float>& expected, double tolerance = 1e-5) {
    REQUIRE(got.size() == expected.size());
    for (size_t c = 0; c < got.size(); ++c)
        CHECK_MESSAGE(got[c] == doctest::Approx(expected[c]).epsilon(tolerance).scale(1.0), "component " << c);
}

}  // namespace

TEST_CASE("colorspace: transfer functions") {
    const TransferFunction srgb = findColorSpace("srgb_texture")->transfer;
    // ((0.5 + 0.055) / 1.055)^2.4 = 0.21404114
    CHECK(decodeTransfer(srgb, 0.5f) == doctest::Approx(0.21404114));
    CHECK(encodeTransfer(srgb, 0.21404114f) == doctest::Approx(0.5));
    // at or below 0.04045 the linear segment: 0.04 / 12.92 = 0.0030959752; back: 0.001 * 12.92 = 0.01292
    CHECK(decodeTransfer(srgb, 0.04f) == doctest::Approx(0.0030959752));
    CHECK(encodeTransfer(srgb, 0.001f) == doctest::Approx(0.01292));
    CHECK(decodeTransfer(srgb, 1.0f) == doctest::Approx(1.0));
    // gamma 2.2: 0.5^2.2 = 0.21763764; negative values clamp to 0 first (cmlib's max(in, 0))
    const TransferFunction g22 = findColorSpace("g22_rec709")->transfer;
    CHECK(decodeTransfer(g22, 0.5f) == doctest::Approx(0.21763764));
    CHECK(decodeTransfer(g22, -0.5f) == 0.0f);
    // Adobe RGB: 0.5^(563/256) = 0.5^2.19921875 = 0.21775553
    CHECK(decodeTransfer(findColorSpace("adobergb")->transfer, 0.5f) == doctest::Approx(0.21775553));
}

TEST_CASE("colorspace: names") {
    for (const char* name : {"srgb_texture", "lin_rec709", "g22_rec709", "g18_rec709", "acescg", "lin_ap1", "g22_ap1",
                             "g18_ap1", "lin_srgb", "adobergb", "lin_adobergb", "srgb_displayp3", "lin_displayp3",
                             "rec709_display"})
        CHECK_MESSAGE(findColorSpace(name), name);
    CHECK(colorSpaceNames().size() == 14);
    // The model layer's list (used by lint) and the evaluator's transforms name the same spaces.
    for (std::string_view name : mxkit::kStandardColorSpaces) CHECK_MESSAGE(findColorSpace(name), name);
    CHECK_FALSE(findColorSpace("acescc"));
    ColorTransformResult bad = colorTransform("lin_rec709", "acescc");
    CHECK_FALSE(bad);
    CHECK(bad.error.rfind("unknown colour space 'acescc' (", 0) == 0);
    CHECK_FALSE(colorTransform("sRGB", "lin_rec709"));
    // no colour management: identity
    ColorTransformResult none = colorTransform("none", "acescg");
    REQUIRE(none);
    CHECK(none.transform->isIdentity);
    CHECK(colorTransform("acescg", "lin_ap1").transform->isIdentity);
}

TEST_CASE("colorspace: matrices") {
    // The published ACES Rec.709 -> AP1 matrix, by columns: R (0.6130974, 0.0701937, 0.0206156),
    // G (0.3395231, 0.9163539, 0.1095698), B (0.0473795, 0.0134524, 0.8698147).
    checkNear(convert("lin_rec709", "acescg", {1, 0, 0}), {0.6130974f, 0.0701937f, 0.0206156f});
    checkNear(convert("lin_rec709", "acescg", {0, 1, 0}), {0.3395231f, 0.9163539f, 0.1095698f});
    checkNear(convert("lin_rec709", "acescg", {0, 0, 1}), {0.0473795f, 0.0134524f, 0.8698147f});
    // cmlib's acescg_to_lin_rec709 applied to red is the first row of its matrix33 value
    checkNear(convert("acescg", "lin_rec709", {1, 0, 0}), {1.705050992658f, -0.130256417507f, -0.024003356805f});
    // cmlib's lin_displayp3_to_lin_rec709 on red: the first row of its matrix33
    checkNear(convert("lin_displayp3", "lin_rec709", {1, 0, 0}), {1.22493029f, -0.04205868f, -0.01964128f});
    // Adobe RGB (D65) grey stays grey: rows of the matrix sum to 1 (1.39835574 - 0.398355744 = 1, ...)
    checkNear(convert("lin_adobergb", "lin_rec709", {0.3f, 0.3f, 0.3f}), {0.3f, 0.3f, 0.3f});
}

TEST_CASE("colorspace: transfer and matrix together") {
    // srgb 0.5 grey to ACEScg: decode to 0.21404114, and the Rec.709 -> AP1 rows sum to 1, so grey stays grey
    checkNear(convert("srgb_texture", "acescg", {0.5f, 0.5f, 0.5f}), {0.21404114f, 0.21404114f, 0.21404114f});
    // srgb_displayp3 (0.5, 0, 0): 0.21404114 * (1.22493029, -0.04205868, -0.01964128)
    checkNear(convert("srgb_displayp3", "lin_rec709", {0.5f, 0.0f, 0.0f}), {0.26218548f, -0.00900229f, -0.00420404f});
    // lin_rec709 to srgb_texture encodes: 0.21404114 -> 0.5, 0.001 -> 0.01292, 1 -> 1
    checkNear(convert("lin_rec709", "srgb_texture", {0.21404114f, 0.001f, 1.0f}), {0.5f, 0.01292f, 1.0f});
    // g22_rec709 -> g18_rec709: 0.5^2.2 = 0.21763764, then ^(1/1.8): 0.5^(2.2/1.8) = 0.5^1.2222222 = 0.42862199
    checkNear(convert("g22_rec709", "g18_rec709", {0.5f, 0.5f, 0.5f}), {0.42862199f, 0.42862199f, 0.42862199f});
}

TEST_CASE("colorspace: round trips between every pair") {
    const std::vector<float> color = {0.4f, 0.5f, 0.6f};
    for (std::string_view a : colorSpaceNames())
        for (std::string_view b : colorSpaceNames()) {
            const std::string from(a), to(b);
            CAPTURE(from);
            CAPTURE(to);
            checkNear(convert(to.c_str(), from.c_str(), convert(from.c_str(), to.c_str(), color)), color, 1e-4);
        }
}

TEST_CASE("colorspace: apply over SoA data, alpha untouched, in place, any stride") {
    ColorTransformResult t = colorTransform("srgb_texture", "lin_rec709");
    REQUIRE(t);
    // 100 lanes (more than one batch), stride 100: lane i holds (0.5, 0.04, 1, alpha i / 100)
    const int n = 100;
    std::vector<float> data(4 * n);
    for (int i = 0; i < n; ++i) {
        data[static_cast<size_t>(i)] = 0.5f;
        data[static_cast<size_t>(n + i)] = 0.04f;
        data[static_cast<size_t>(2 * n + i)] = 1.0f;
        data[static_cast<size_t>(3 * n + i)] = static_cast<float>(i) / 100.0f;
    }
    applyColorTransform(*t.transform, data.data(), data.data(), 4, n, n);
    for (int i : {0, 63, 64, 99}) {
        CAPTURE(i);
        CHECK(data[static_cast<size_t>(i)] == doctest::Approx(0.21404114));
        CHECK(data[static_cast<size_t>(n + i)] == doctest::Approx(0.0030959752));
        CHECK(data[static_cast<size_t>(2 * n + i)] == doctest::Approx(1.0));
        CHECK(data[static_cast<size_t>(3 * n + i)] == static_cast<float>(i) / 100.0f);
    }
}

TEST_CASE("colorspace: names beyond MaterialX's come from the OpenColorIO config $OCIO names") {
    test_ocio::Config config;
    ColorTransformResult t = colorTransform("doubled", "lin");
    REQUIRE_MESSAGE(t, t.error);
    CHECK(t.transform->processor);
    std::vector<float> rgb = {0.25f, 0.5f, 1.0f};
    applyColorTransform(*t.transform, rgb.data(), rgb.data(), 3, 1, 1);
    CHECK(rgb[0] == doctest::Approx(0.5f));
    CHECK(rgb[1] == doctest::Approx(1.0f));
    CHECK(rgb[2] == doctest::Approx(2.0f));
    // Several colours component-major, as registers hold them, and back the other way.
    std::vector<float> soa = {1, 2, /* g */ 3, 4, /* b */ 5, 6};
    ColorTransformResult back = colorTransform("lin", "doubled");
    REQUIRE(back);
    applyColorTransform(*back.transform, soa.data(), soa.data(), 3, 2, 2);
    CHECK(soa == std::vector<float>{0.5f, 1, 1.5f, 2, 2.5f, 3});

    // A name the config does not have either: the error names it and the config.
    ColorTransformResult unknown = colorTransform("tripled", "lin");
    REQUIRE_FALSE(unknown);
    CHECK(unknown.error.find("'tripled'") != std::string::npos);
    CHECK(unknown.error.find(config.file.string()) != std::string::npos);
    // A MaterialX name the config lacks, paired with one of its own names.
    ColorTransformResult mixed = colorTransform("doubled", "srgb_texture");
    REQUIRE_FALSE(mixed);
    CHECK(mixed.error.find("no colour space 'srgb_texture'") != std::string::npos);

    // MaterialX's own spaces never reach the config: the built-in transform, exactly as without one.
    ColorTransformResult builtin = colorTransform("srgb_texture", "lin_rec709");
    REQUIRE(builtin);
    CHECK_FALSE(builtin.transform->processor);
    CHECK(convert("srgb_texture", "lin_rec709", {0.5f, 0.5f, 0.5f})[0] == doctest::Approx(0.21404f).epsilon(1e-4));
}
