// Texture kernels on small images the tests write themselves (OpenImageIO, into a temporary folder). Expected
// values are worked out by hand in the comments: texel centres, bilinear weights, B-spline weights, address
// modes, UDIM tiles, and the sRGB decode.


#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>
#include <string>
#include <vector>

#include "kernel_harness.h"
#include "ocio_config.h"
#include "mxkit/eval/texture.h"
#include "mxkit/image/image_io.h"

using kernel_test::checkNear;
using kernel_test::Input;
using kernel_test::run;
namespace fs = std::filesystem;
using mxkit::eval::PrepareContext;

namespace {

// A fresh folder per test case, removed at the end.
struct TempFolder {
    fs::path path;
    TempFolder() {
        static int counter = 0;
        path = fs::temp_directory_path() / ("mxkit_texture_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        fs::create_directories(path);
    }
    ~TempFolder() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    std::string file(const std::string& name) const { return (path / name).string(); }
};

// Writes `pixels` (top scanline first, channels interleaved) as float (EXR) or 8-bit (PNG, by extension).
void writeImage(const std::string& path, int width, int height, std::vector<std::string> channels,
                const std::vector<float>& pixels) {
    const bool eightBit = fs::path(path).extension() == ".png";
    mxkit::image::WriteSpec spec;
    spec.width = width;
    spec.height = height;
    spec.channels = static_cast<int>(channels.size());
    spec.depth = eightBit ? mxkit::image::PixelDepth::UInt8 : mxkit::image::PixelDepth::Float;
    spec.channelNames = channels;
    std::string error;
    auto out = mxkit::image::openImageWriter(path, spec, error);
    REQUIRE_MESSAGE(out, "cannot create a writer for " << path << ": " << error);
    REQUIRE(out->writeRows(0, height, pixels.data()));
    REQUIRE_MESSAGE(out->close(), out->error());
}

// 2x2 RGB, top row first: top-left red, top-right green, bottom-left blue, bottom-right white.
void writeCorners(const std::string& path) {
    writeImage(path, 2, 2, {"R", "G", "B"}, {1, 0, 0, 0, 1, 0, /* bottom */ 0, 0, 1, 1, 1, 1});
}

PrepareContext::Input named(const char* name, const char* type, std::string text = {}, std::string colorspace = {}) {
    PrepareContext::Input i;
    i.name = name;
    i.type = type;
    i.constant = true;
    i.text = std::move(text);
    i.colorspace = std::move(colorspace);
    return i;
}

struct ImageCall {
    std::string file;
    std::string layer;
    std::vector<float> fallback = {-1.0f, -1.0f, -1.0f};
    std::string uaddress = "periodic", vaddress = "periodic", filter = "linear";
    std::string colorspace, working;
    std::string type = "color3";
    int components = 3;
};

// A batch whose points have the geometric uvs `points` (texcoord set 0), one per lane.
struct PointsBatch {
    std::vector<float> texcoord = std::vector<float>(2 * mxkit::eval::kBatchSize, 0.0f);
    mxkit::eval::GeometryBatch batch;
    explicit PointsBatch(const std::vector<std::vector<float>>& points) {
        for (std::size_t i = 0; i < points.size(); ++i)
            for (std::size_t c = 0; c < 2; ++c) texcoord[c * mxkit::eval::kBatchSize + i] = points[i][c];
        batch.texcoord = texcoord.data();
    }
};

// Runs mx_image at the given texcoords, one per lane, in `geometry` (null: a batch without geometric uv).
kernel_test::Result imageIn(const ImageCall& c, std::vector<std::vector<float>> uvs,
                            const mxkit::eval::GeometryBatch* geometry) {
    std::vector<Input> inputs = {Input::string(c.file), Input::string(c.layer), Input({c.fallback}), Input(uvs),
                                 Input::string(c.uaddress), Input::string(c.vaddress), Input::string(c.filter),
                                 Input::string(""), Input({0.0f}), Input::string("constant")};
    std::vector<PrepareContext::Input> prep = {
        named("file", "filename", c.file, c.colorspace), named("layer", "string", c.layer), named("default", c.type.c_str()),
        named("texcoord", "vector2"), named("uaddressmode", "string", c.uaddress), named("vaddressmode", "string", c.vaddress),
        named("filtertype", "string", c.filter), named("framerange", "string"), named("frameoffset", "integer"),
        named("frameendaction", "string", "constant")};
    return run("mx_image", inputs, {c.components}, static_cast<int>(uvs.size()), geometry, prep, {c.type}, c.working);
}

// mx_image at the given texcoords, at points whose geometric uv is `points` (by default the texcoords
// themselves: an image reading <texcoord> unchanged).
kernel_test::Result image(const ImageCall& c, std::vector<std::vector<float>> uvs,
                          std::vector<std::vector<float>> points = {}) {
    const PointsBatch geometry(points.empty() ? uvs : points);
    return imageIn(c, std::move(uvs), &geometry.batch);
}

// Runs mx_image as a bake runs it: every lane's texcoord also one texel further in u and in v (the ports the
// compiler adds for KernelDefinition::differentiatedInput), in a batch whose points are texels of a grid.
kernel_test::Result imageWithFootprint(const ImageCall& c, std::vector<std::vector<float>> uvs, float du, float dv) {
    std::vector<std::vector<float>> shiftedU = uvs, shiftedV = uvs;
    for (auto& uv : shiftedU) uv[0] += du;
    for (auto& uv : shiftedV) uv[1] += dv;
    std::vector<Input> inputs = {Input::string(c.file), Input::string(c.layer), Input({c.fallback}), Input(uvs),
                                 Input::string(c.uaddress), Input::string(c.vaddress), Input::string(c.filter),
                                 Input::string(""), Input({0.0f}), Input::string("constant"),
                                 Input(shiftedU), Input(shiftedV), Input(uvs)};
    std::vector<PrepareContext::Input> prep = {
        named("file", "filename", c.file, c.colorspace), named("layer", "string", c.layer), named("default", c.type.c_str()),
        named("texcoord", "vector2"), named("uaddressmode", "string", c.uaddress), named("vaddressmode", "string", c.vaddress),
        named("filtertype", "string", c.filter), named("framerange", "string"), named("frameoffset", "integer"),
        named("frameendaction", "string", "constant"), named("texcoord", "vector2"), named("texcoord", "vector2"),
        named("texcoord", "vector2")};
    mxkit::eval::GeometryBatch grid;
    grid.footprint = true;
    return run("mx_image", inputs, {c.components}, static_cast<int>(uvs.size()), &grid, prep, {c.type}, c.working);
}

std::size_t warnings(const kernel_test::Result& r) {
    std::size_t n = 0;
    for (const auto& d : r.diagnostics) n += d.severity == mxkit::Severity::Warning;
    return n;
}

}  // namespace

TEST_CASE("image: texel centres, with v = 0 at the bottom of the image") {
    TempFolder dir;
    writeCorners(dir.file("corners.exr"));
    ImageCall c;
    c.file = dir.file("corners.exr");
    auto r = image(c, {{0.25f, 0.25f}, {0.75f, 0.25f}, {0.25f, 0.75f}, {0.75f, 0.75f}});
    CHECK(warnings(r) == 0);
    checkNear(r.lane(0), {0, 0, 1});  // bottom-left: blue
    checkNear(r.lane(1), {1, 1, 1});  // bottom-right: white
    checkNear(r.lane(2), {1, 0, 0});  // top-left: red
    checkNear(r.lane(3), {0, 1, 0});  // top-right: green
}

TEST_CASE("image: the same orientation from an 8-bit PNG") {
    TempFolder dir;
    writeCorners(dir.file("corners.png"));
    ImageCall c;
    c.file = dir.file("corners.png");
    c.filter = "closest";
    auto r = image(c, {{0.1f, 0.1f}, {0.9f, 0.9f}});
    checkNear(r.lane(0), {0, 0, 1});
    checkNear(r.lane(1), {0, 1, 0});
}

TEST_CASE("image: linear interpolation between texel centres, closest picks one texel") {
    TempFolder dir;
    writeCorners(dir.file("corners.exr"));
    ImageCall c;
    c.file = dir.file("corners.exr");
    // (0.5, 0.25): halfway between bottom-left blue and bottom-right white -> (0.5, 0.5, 1)
    // (0.5, 0.5): the four texels a quarter each -> (0.5, 0.5, 0.5)
    // (0.375, 0.25): x = 0.75 - 0.5 = 0.25 of the way from blue to white -> (0.25, 0.25, 1)
    // (0.25, 0.625): y from the top = 0.375 * 2 - 0.5 = 0.25: 0.75 red + 0.25 blue -> (0.75, 0, 0.25)
    auto r = image(c, {{0.5f, 0.25f}, {0.5f, 0.5f}, {0.375f, 0.25f}, {0.25f, 0.625f}});
    checkNear(r.lane(0), {0.5f, 0.5f, 1.0f});
    checkNear(r.lane(1), {0.5f, 0.5f, 0.5f});
    checkNear(r.lane(2), {0.25f, 0.25f, 1.0f});
    checkNear(r.lane(3), {0.75f, 0.0f, 0.25f});
    c.filter = "closest";
    auto n = image(c, {{0.49f, 0.26f}, {0.51f, 0.26f}, {0.3f, 0.7f}});
    checkNear(n.lane(0), {0, 0, 1});
    checkNear(n.lane(1), {1, 1, 1});
    checkNear(n.lane(2), {1, 0, 0});
}

TEST_CASE("image: cubic is a uniform B-spline over 4x4 texels") {
    TempFolder dir;
    writeCorners(dir.file("corners.exr"));
    ImageCall c;
    c.file = dir.file("corners.exr");
    c.filter = "cubic";
    // At the bottom-left centre the weights per axis are 1/6, 4/6, 1/6, 0 on texels -1, 0, 1, 2; periodic
    // over 2 texels: 4/6 on the own column/row, 2/6 on the other. BL 16/36, BR 8/36, TL 8/36, TR 4/36:
    // R = BR + TL = 16/36, G = BR + TR = 12/36, B = BL + BR = 24/36.
    auto r = image(c, {{0.25f, 0.25f}});
    checkNear(r.lane(0), {16.0f / 36, 12.0f / 36, 24.0f / 36});
}

TEST_CASE("image: address modes outside [0, 1]") {
    TempFolder dir;
    writeCorners(dir.file("corners.exr"));
    ImageCall c;
    c.file = dir.file("corners.exr");
    c.fallback = {0.5f, 0.25f, 0.125f};
    // v = 0.25 (bottom row): u = 1.25 is texel 2, u = 1.75 texel 3, u = -0.25 texel -1, u = 0 between -1 and 0.
    std::vector<std::vector<float>> uvs = {{1.25f, 0.25f}, {1.75f, 0.25f}, {-0.25f, 0.25f}, {0.0f, 0.25f}};
    c.uaddress = "periodic";  // 2 -> 0 blue, 3 -> 1 white, -1 -> 1 white, (-1, 0) -> half white, half blue
    auto p = image(c, uvs);
    checkNear(p.lane(0), {0, 0, 1});
    checkNear(p.lane(1), {1, 1, 1});
    checkNear(p.lane(2), {1, 1, 1});
    checkNear(p.lane(3), {0.5f, 0.5f, 1.0f});
    c.uaddress = "clamp";  // 2, 3 -> 1 white; -1, 0 -> 0 blue
    auto cl = image(c, uvs);
    checkNear(cl.lane(0), {1, 1, 1});
    checkNear(cl.lane(1), {1, 1, 1});
    checkNear(cl.lane(2), {0, 0, 1});
    checkNear(cl.lane(3), {0, 0, 1});
    c.uaddress = "mirror";  // period 4: 2 -> 1 white, 3 -> 0 blue, -1 -> 0 blue
    auto m = image(c, uvs);
    checkNear(m.lane(0), {1, 1, 1});
    checkNear(m.lane(1), {0, 0, 1});
    checkNear(m.lane(2), {0, 0, 1});
    checkNear(m.lane(3), {0, 0, 1});
    c.uaddress = "constant";  // outside: the default; at u = 0 half default, half blue
    auto k = image(c, uvs);
    checkNear(k.lane(0), {0.5f, 0.25f, 0.125f});
    checkNear(k.lane(1), {0.5f, 0.25f, 0.125f});
    checkNear(k.lane(2), {0.5f, 0.25f, 0.125f});
    checkNear(k.lane(3), {0.25f, 0.125f, 0.5625f});
    // v modes are independent of u: v = 1.25 wraps to the bottom row (periodic) or clamps to the top (clamp)
    c.uaddress = "periodic";
    c.vaddress = "clamp";
    checkNear(image(c, {{0.25f, 1.25f}}).lane(0), {1, 0, 0});
    c.vaddress = "periodic";
    checkNear(image(c, {{0.25f, 1.25f}}).lane(0), {0, 0, 1});
}

TEST_CASE("image: output types take the first channels - missing ones are 0, alpha 1 - one channel is grey") {
    TempFolder dir;
    writeCorners(dir.file("corners.exr"));
    ImageCall c;
    c.file = dir.file("corners.exr");
    c.filter = "closest";
    c.type = "float";
    c.components = 1;
    c.fallback = {0.0f};
    checkNear(image(c, {{0.25f, 0.75f}}).lane(0), {1.0f});
    c.type = "vector2";
    c.components = 2;
    c.fallback = {0.0f, 0.0f};
    checkNear(image(c, {{0.75f, 0.75f}}).lane(0), {0.0f, 1.0f});
    c.type = "color4";
    c.components = 4;
    c.fallback = {0.0f, 0.0f, 0.0f, 0.0f};
    checkNear(image(c, {{0.25f, 0.25f}}).lane(0), {0.0f, 0.0f, 1.0f, 1.0f});

    writeImage(dir.file("grey.exr"), 1, 1, {"Y"}, {0.3f});
    c.file = dir.file("grey.exr");
    c.type = "color4";
    checkNear(image(c, {{0.5f, 0.5f}}).lane(0), {0.3f, 0.3f, 0.3f, 1.0f});
}

TEST_CASE("image: UDIM tiles picked per lane from the integer parts of uv") {
    TempFolder dir;
    writeImage(dir.file("tile.1001.exr"), 1, 1, {"R", "G", "B"}, {0.25f, 0.25f, 0.25f});
    writeImage(dir.file("tile.1002.exr"), 2, 1, {"R", "G", "B"}, {0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f});
    ImageCall c;
    c.file = dir.file("tile.<UDIM>.exr");
    c.fallback = {9.0f, 9.0f, 9.0f};
    c.filter = "closest";
    auto r = image(c, {{0.5f, 0.5f}, {1.25f, 0.5f}, {1.75f, 0.5f}, {2.5f, 0.5f}, {0.5f, 1.5f}, {-0.5f, 0.5f}});
    CHECK(warnings(r) == 0);
    checkNear(r.lane(0), {0.25f, 0.25f, 0.25f});  // 1001
    checkNear(r.lane(1), {0, 0, 0});              // 1002, left texel
    checkNear(r.lane(2), {1, 1, 1});              // 1002, right texel
    checkNear(r.lane(3), {9, 9, 9});              // 1003: no file
    checkNear(r.lane(4), {9, 9, 9});              // 1011: no file
    checkNear(r.lane(5), {9, 9, 9});              // u < 0: no UDIM tile
}

TEST_CASE("image: the point's uv picks the UDIM tile, the lookup coordinate the texel within it") {
    TempFolder dir;
    // Two tiles of 2x1 texels: 1001 dark left, light right; 1002 red left, green right.
    writeImage(dir.file("tile.1001.exr"), 2, 1, {"R", "G", "B"}, {0.1f, 0.1f, 0.1f, 0.9f, 0.9f, 0.9f});
    writeImage(dir.file("tile.1002.exr"), 2, 1, {"R", "G", "B"}, {1, 0, 0, 0, 1, 0});
    ImageCall c;
    c.file = dir.file("tile.<UDIM>.exr");
    c.fallback = {9.0f, 9.0f, 9.0f};
    c.filter = "closest";
    // uv * 4 as the lookup: point (0.1, 0.5) looks up (0.4, 2): tile 1001 (not 1001 + 0 + 20), left texel;
    // point (1.15, 0.5) looks up (4.6, 2), which is (3.6, 2) from tile 1002's corner, periodic: right texel;
    // point (1.6, 0.2) looks up (6.4, 0.8): tile 1002 at (5.4, 0.8), left texel (not tile 1007).
    const std::vector<std::vector<float>> points = {{0.1f, 0.5f}, {1.15f, 0.5f}, {1.6f, 0.2f}, {2.5f, 0.5f}};
    std::vector<std::vector<float>> lookups;
    for (const auto& p : points) lookups.push_back({4.0f * p[0], 4.0f * p[1]});
    auto r = image(c, lookups, points);
    CHECK(warnings(r) == 0);
    checkNear(r.lane(0), {0.1f, 0.1f, 0.1f});
    checkNear(r.lane(1), {0, 1, 0});
    checkNear(r.lane(2), {1, 0, 0});
    checkNear(r.lane(3), {9, 9, 9});  // the point is in 1003, which has no file, wherever it looks up

    // A lookup far outside the point's tile, at a point in 1001: still 1001, by the address modes.
    checkNear(image(c, {{-3.75f, 7.5f}}, {{0.5f, 0.5f}}).lane(0), {0.1f, 0.1f, 0.1f});
    c.uaddress = "constant";
    checkNear(image(c, {{-3.75f, 7.5f}}, {{0.5f, 0.5f}}).lane(0), {9, 9, 9});
    // Without geometric uv the point is at (0, 0), as <texcoord> gives: tile 1001, right texel.
    c.uaddress = "periodic";
    checkNear(imageIn(c, {{5.75f, 0.5f}}, nullptr).lane(0), {0.9f, 0.9f, 0.9f});
}

TEST_CASE("image: <UVTILE> names are substituted per tile") {
    TempFolder dir;
    writeImage(dir.file("t_u2_v1.exr"), 1, 1, {"R", "G", "B"}, {0.5f, 0.5f, 0.5f});
    ImageCall c;
    c.file = dir.file("t_<UVTILE>.exr");
    c.fallback = {9.0f, 9.0f, 9.0f};
    auto r = image(c, {{1.5f, 0.5f}, {0.5f, 0.5f}});
    checkNear(r.lane(0), {0.5f, 0.5f, 0.5f});
    checkNear(r.lane(1), {9, 9, 9});
}

TEST_CASE("image: a missing file, a garbage file or an unknown layer give the default and one warning") {
    TempFolder dir;
    ImageCall c;
    c.fallback = {0.1f, 0.2f, 0.3f};
    c.file = dir.file("nowhere.png");
    auto missing = image(c, {{0.5f, 0.5f}});
    checkNear(missing.lane(0), {0.1f, 0.2f, 0.3f});
    REQUIRE(warnings(missing) == 1);
    CHECK(missing.diagnostics[0].message.find("nowhere.png") != std::string::npos);

    {
        std::ofstream garbage(dir.file("garbage.png"), std::ios::binary);
        garbage << "\x89PNG\r\n this is not an image at all";
    }
    c.file = dir.file("garbage.png");
    auto bad = image(c, {{0.5f, 0.5f}});
    checkNear(bad.lane(0), {0.1f, 0.2f, 0.3f});
    CHECK(warnings(bad) == 1);

    writeCorners(dir.file("corners.exr"));
    c.file = dir.file("corners.exr");
    c.layer = "specular";
    auto layer = image(c, {{0.5f, 0.5f}});
    checkNear(layer.lane(0), {0.1f, 0.2f, 0.3f});
    REQUIRE(warnings(layer) == 1);
    CHECK(layer.diagnostics[0].message.find("specular") != std::string::npos);

    // An empty filename asks for nothing: the default, silently.
    c.file = "";
    c.layer = "";
    auto none = image(c, {{0.5f, 0.5f}});
    checkNear(none.lane(0), {0.1f, 0.2f, 0.3f});
    CHECK(warnings(none) == 0);
}

TEST_CASE("image: a named layer picks its channels, ordered R, G, B") {
    TempFolder dir;
    writeImage(dir.file("layers.exr"), 1, 1, {"R", "G", "B", "spec.B", "spec.G", "spec.R"}, {1, 1, 1, 0.3f, 0.2f, 0.1f});
    ImageCall c;
    c.file = dir.file("layers.exr");
    c.layer = "spec";
    auto r = image(c, {{0.5f, 0.5f}});
    CHECK(warnings(r) == 0);
    checkNear(r.lane(0), {0.1f, 0.2f, 0.3f});
}

TEST_CASE("image: colour spaces convert the texels once - vectors are not colour-managed") {
    TempFolder dir;
    writeImage(dir.file("half.exr"), 1, 1, {"R", "G", "B"}, {0.5f, 0.5f, 0.5f});
    ImageCall c;
    c.file = dir.file("half.exr");
    c.colorspace = "srgb_texture";
    c.working = "lin_rec709";
    // ((0.5 + 0.055) / 1.055)^2.4 = 0.21404
    checkNear(image(c, {{0.5f, 0.5f}}).lane(0), {0.21404f, 0.21404f, 0.21404f}, 1e-4f);
    c.type = "vector3";
    checkNear(image(c, {{0.5f, 0.5f}}).lane(0), {0.5f, 0.5f, 0.5f});
    c.type = "color3";
    c.working = "srgb_texture";  // the same space: nothing to do
    checkNear(image(c, {{0.5f, 0.5f}}).lane(0), {0.5f, 0.5f, 0.5f});
    c.working = "";  // no working space: nothing to convert to
    checkNear(image(c, {{0.5f, 0.5f}}).lane(0), {0.5f, 0.5f, 0.5f});
    c.working = "lin_rec709";
    c.colorspace = "no_such_space";
    auto unknown = image(c, {{0.5f, 0.5f}});
    checkNear(unknown.lane(0), {0.5f, 0.5f, 0.5f});
    CHECK(warnings(unknown) == 1);
}

TEST_CASE("image: a colour space of the OpenColorIO config $OCIO names converts the filtered colour") {
    TempFolder dir;
    test_ocio::Config config;
    writeCorners(dir.file("corners.exr"));
    ImageCall c;
    c.file = dir.file("corners.exr");
    c.colorspace = "doubled";
    c.working = "lin";
    c.fallback = {0.5f, 0.25f, 0.125f};
    c.uaddress = "constant";
    // Bottom row: blue (0, 0, 1) doubled; halfway between blue and white (0.5, 0.5, 1) doubled; at u = 0
    // (constant) half blue doubled, half the default, which is a working-space value already.
    auto r = image(c, {{0.25f, 0.25f}, {0.5f, 0.25f}, {0.0f, 0.25f}});
    CHECK(warnings(r) == 0);
    checkNear(r.lane(0), {0, 0, 2});
    checkNear(r.lane(1), {1, 1, 2});
    checkNear(r.lane(2), {0.25f, 0.125f, 1.0625f});
}

TEST_CASE("latlongimage: the view direction picks longitude and latitude") {
    TempFolder dir;
    writeCorners(dir.file("corners.exr"));
    const std::string file = dir.file("corners.exr");
    std::vector<PrepareContext::Input> prep = {named("file", "filename", file), named("default", "color3"),
                                               named("viewdir", "vector3"), named("rotation", "float")};
    // +Z: u = 0.5, v = 0.5, the centre: all four texels a quarter each.
    auto front = run("mx_latlongimage", {Input::string(file), {0, 0, 0}, {0, 0, 1}, {0.0f}}, {3}, 1, nullptr, prep, {"color3"});
    checkNear(front.lane(0), {0.5f, 0.5f, 0.5f});
    // +Y: v = 1, the top edge; mirror in v keeps it on the top row: red and green halves.
    auto up = run("mx_latlongimage", {Input::string(file), {0, 0, 0}, {0, 1, 0}, {0.0f}}, {3}, 1, nullptr, prep, {"color3"});
    checkNear(up.lane(0), {0.5f, 0.5f, 0.0f});
    // +X: atan2(1, 0) = pi/2 -> u = -0.25 + 0.5 = 0.25; rotation 90 degrees adds 0.25 -> u = 0.5.
    auto side = run("mx_latlongimage", {Input::string(file), {0, 0, 0}, {1, 0, 0}, {90.0f}}, {3}, 1, nullptr, prep, {"color3"});
    checkNear(side.lane(0), {0.5f, 0.5f, 0.5f}, 1e-4f);
    auto missing = run("mx_latlongimage", {Input::string(dir.file("none.exr")), {0.2f, 0.3f, 0.4f}, {0, 0, 1}, {0.0f}}, {3},
                       1, nullptr, {named("file", "filename", dir.file("none.exr")), named("default", "color3"),
                                    named("viewdir", "vector3"), named("rotation", "float")}, {"color3"});
    checkNear(missing.lane(0), {0.2f, 0.3f, 0.4f});
    CHECK(warnings(missing) == 1);
}

namespace {

std::vector<Input> hextileInputs(const std::string& file, std::vector<float> fallback, std::vector<std::vector<float>> uvs) {
    return {Input::string(file), Input({fallback}), Input(uvs), {1.0f, 1.0f}, {1.0f}, {0.0f, 360.0f},
            {1.0f}, {0.5f, 2.0f}, {1.0f}, {0.0f, 1.0f}, {0.5f}};
}

std::vector<PrepareContext::Input> hextilePrep(const std::string& file, const char* type) {
    return {named("file", "filename", file), named("default", type), named("texcoord", "vector2"), named("tiling", "vector2"),
            named("rotation", "float"), named("rotationrange", "vector2"), named("scale", "float"),
            named("scalerange", "vector2"), named("offset", "float"), named("offsetrange", "vector2"),
            named("falloff", "float")};
}

}  // namespace

TEST_CASE("hextiledimage: weights sum to one, so a uniform image stays uniform - no file gives the default") {
    TempFolder dir;
    writeImage(dir.file("uniform.exr"), 2, 2, {"R", "G", "B", "A"},
               {0.2f, 0.4f, 0.6f, 0.8f, 0.2f, 0.4f, 0.6f, 0.8f, 0.2f, 0.4f, 0.6f, 0.8f, 0.2f, 0.4f, 0.6f, 0.8f});
    const std::string file = dir.file("uniform.exr");
    std::vector<std::vector<float>> uvs = {{0.1f, 0.2f}, {0.7f, 0.3f}, {3.3f, -1.7f}};
    auto in = hextileInputs(file, {0, 0, 0, 0}, uvs);
    in.push_back({0.5f});                                 // falloffcontrast
    in.push_back({0.2722287f, 0.6740818f, 0.0536895f});  // lumacoeffs
    auto prep = hextilePrep(file, "color4");
    prep.push_back(named("falloffcontrast", "float"));
    prep.push_back(named("lumacoeffs", "color3"));
    auto r = run("mx_hextiledimage", in, {4}, 3, nullptr, prep, {"color4"});
    for (int l = 0; l < 3; ++l) checkNear(r.lane(l), {0.2f, 0.4f, 0.6f, 0.8f}, 1e-4f);
    // A falloff other than 0.5 renormalises after the Schlick gain: still uniform.
    in[10] = {0.8f};
    auto g = run("mx_hextiledimage", in, {4}, 3, nullptr, prep, {"color4"});
    for (int l = 0; l < 3; ++l) checkNear(g.lane(l), {0.2f, 0.4f, 0.6f, 0.8f}, 1e-4f);

    in[0] = Input::string(dir.file("missing.exr"));
    in[1] = Input(std::vector<std::vector<float>>{{0.9f, 0.8f, 0.7f, 0.6f}});
    prep[0].text = dir.file("missing.exr");
    auto m = run("mx_hextiledimage", in, {4}, 3, nullptr, prep, {"color4"});
    for (int l = 0; l < 3; ++l) checkNear(m.lane(l), {0.9f, 0.8f, 0.7f, 0.6f}, 1e-4f);
    CHECK(warnings(m) == 1);
}

TEST_CASE("hextiledimage: of a UDIM set, the point's uv picks the tile, whatever the tiling does to the lookup") {
    TempFolder dir;
    writeImage(dir.file("hex.1001.exr"), 1, 1, {"R", "G", "B"}, {0.25f, 0.5f, 0.75f});
    writeImage(dir.file("hex.1002.exr"), 1, 1, {"R", "G", "B"}, {0.5f, 0.25f, 0.125f});
    const std::string file = dir.file("hex.<UDIM>.exr");
    // Tiling 4: the lookups of points in 1001 land in u up to 4, those in 1002 beyond it.
    const std::vector<std::vector<float>> points = {{0.6f, 0.3f}, {1.4f, 0.7f}, {1.9f, 0.1f}};
    auto in = hextileInputs(file, {9, 9, 9}, points);
    in[3] = {4.0f, 4.0f};
    in.push_back({0.5f});
    in.push_back({0.2722287f, 0.6740818f, 0.0536895f});
    auto prep = hextilePrep(file, "color3");
    prep.push_back(named("falloffcontrast", "float"));
    prep.push_back(named("lumacoeffs", "color3"));
    const PointsBatch geometry(points);
    auto r = run("mx_hextiledimage", in, {3}, 3, &geometry.batch, prep, {"color3"});
    CHECK(warnings(r) == 0);
    checkNear(r.lane(0), {0.25f, 0.5f, 0.75f}, 1e-4f);
    checkNear(r.lane(1), {0.5f, 0.25f, 0.125f}, 1e-4f);
    checkNear(r.lane(2), {0.5f, 0.25f, 0.125f}, 1e-4f);
}

TEST_CASE("hextiledimage: a varying image blends three rotated, scaled, offset samples into its range") {
    TempFolder dir;
    writeCorners(dir.file("corners.exr"));
    const std::string file = dir.file("corners.exr");
    std::vector<std::vector<float>> uvs;
    for (int i = 0; i < 16; ++i) uvs.push_back({0.13f * i, 0.07f * i + 0.01f});
    auto in = hextileInputs(file, {0, 0, 0}, uvs);
    in.push_back({0.5f});
    in.push_back({0.2126f, 0.7152f, 0.0722f});
    auto prep = hextilePrep(file, "color3");
    prep.push_back(named("falloffcontrast", "float"));
    prep.push_back(named("lumacoeffs", "color3"));
    auto r = run("mx_hextiledimage", in, {3}, 16, nullptr, prep, {"color3"});
    bool varies = false;
    for (int l = 0; l < 16; ++l) {
        for (float v : r.lane(l)) CHECK((v >= -1e-5f && v <= 1.0f + 1e-5f));
        varies = varies || std::fabs(r.lane(l)[0] - r.lane(0)[0]) > 1e-3f;
    }
    CHECK(varies);
}

TEST_CASE("hextilednormalmap: a flat normal map gives the surface normal") {
    TempFolder dir;
    writeImage(dir.file("flat.exr"), 1, 1, {"R", "G", "B"}, {0.5f, 0.5f, 1.0f});
    const std::string file = dir.file("flat.exr");
    std::vector<std::vector<float>> uvs = {{0.1f, 0.2f}, {0.6f, 0.9f}};
    auto in = hextileInputs(file, {0.5f, 0.5f, 1.0f}, uvs);
    in.push_back({1.0f});                 // strength
    in.push_back({0.0f});                 // flip_g
    in.push_back({0.0f, 0.0f, 1.0f});     // normal
    in.push_back({1.0f, 0.0f, 0.0f});     // tangent
    in.push_back({0.0f, 1.0f, 0.0f});     // bitangent
    auto prep = hextilePrep(file, "vector3");
    for (const char* n : {"strength", "flip_g", "normal", "tangent", "bitangent"}) prep.push_back(named(n, "float"));
    auto r = run("mx_hextilednormalmap", in, {3}, 2, nullptr, prep, {"vector3"});
    checkNear(r.lane(0), {0, 0, 1}, 1e-4f);
    checkNear(r.lane(1), {0, 0, 1}, 1e-4f);

    // A tilted map (x = 1 in tangent space) tilts the result towards the (randomly rotated) tangents: still
    // unit length, no longer +Z.
    writeImage(dir.file("tilted.exr"), 1, 1, {"R", "G", "B"}, {1.0f, 0.5f, 0.5f});
    in[0] = Input::string(dir.file("tilted.exr"));
    prep[0].text = dir.file("tilted.exr");
    auto t = run("mx_hextilednormalmap", in, {3}, 2, nullptr, prep, {"vector3"});
    for (int l = 0; l < 2; ++l) {
        const auto& v = t.lane(l);
        CHECK(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) == doctest::Approx(1.0f).epsilon(1e-4));
        CHECK(v[2] < 0.99f);
    }
}

// A 4x4 ramp, texel (x, y) from the top-left = x + 4y. Its MIP level 1 averages 2x2 blocks: top-left block
// (0 + 1 + 4 + 5) / 4 = 2.5, top-right 4.5, bottom-left 10.5, bottom-right 12.5; level 2 is the mean, 7.5.
// The call of a float image of it, written into `dir`, clamped in v.
ImageCall rampCall(const TempFolder& dir) {
    std::vector<float> pixels;
    for (int i = 0; i < 16; ++i) pixels.push_back(static_cast<float>(i));
    writeImage(dir.file("ramp.exr"), 4, 4, {"Y"}, pixels);
    ImageCall c;
    c.file = dir.file("ramp.exr");
    c.type = "float";
    c.components = 1;
    c.fallback = {-1.0f};
    c.vaddress = "clamp";
    return c;
}

TEST_CASE("image: in a bake, the footprint of a texel picks the MIP level a GPU would") {
    TempFolder dir;
    ImageCall c = rampCall(dir);
    c.uaddress = "clamp";
    // Texel centres of the top-left level-1 texel (uv (0.25, 0.75)) and of the bottom-right one.
    const std::vector<std::vector<float>> centres = {{0.25f, 0.75f}, {0.75f, 0.25f}};
    // One texel of the image per point: level 0, bilinear between the four texels around each centre.
    auto full = imageWithFootprint(c, centres, 0.25f, 0.25f);
    checkNear(full.lane(0), {2.5f}, 1e-4f);  // (0 + 1 + 4 + 5) / 4 from level 0 as well
    // Two texels per point: level 1, at its texel centres exactly those texels.
    auto half = imageWithFootprint(c, {{0.125f, 0.875f}, {0.25f, 0.75f}, {0.75f, 0.25f}}, 0.5f, 0.5f);
    checkNear(half.lane(1), {2.5f}, 1e-4f);
    checkNear(half.lane(2), {12.5f}, 1e-4f);
    // At level 0 the point (0.125, 0.875) is texel 0's centre: 0. The footprint of two texels averages it
    // with its neighbours: level 1's clamped bilinear at a quarter texel from its centre is still 2.5.
    checkNear(half.lane(0), {2.5f}, 1e-4f);
    // Four texels: level 2, the mean.
    auto whole = imageWithFootprint(c, centres, 1.0f, 1.0f);
    checkNear(whole.lane(0), {7.5f}, 1e-4f);
    checkNear(whole.lane(1), {7.5f}, 1e-4f);
    // Without the footprint (mxeval at a point) the same lookups take level 0: at (0.125, 0.875) texel 0.
    checkNear(image(c, {{0.125f, 0.875f}}).lane(0), {0.0f}, 1e-5f);
}

TEST_CASE("image: a footprint long in u and short in v filters along u only (anisotropic)") {
    TempFolder dir;
    ImageCall c = rampCall(dir);
    // At the centre of the top row's texel 1 (uv (0.375, 0.875)), one texel high and the whole row wide: the
    // row's values 0..3, nothing from the rows below (4 and more); an isotropic footprint of the same
    // length would take level 2's 7.5.
    auto r = imageWithFootprint(c, {{0.375f, 0.875f}}, 1.0f, 0.25f);
    CHECK(r.lane(0)[0] >= 0.0f);
    CHECK(r.lane(0)[0] <= 3.0f);
    CHECK(r.lane(0)[0] == doctest::Approx(1.5f).epsilon(0.35));
}

TEST_CASE("image: non-finite coordinates give the default, huge ones wrap by whole periods") {
    TempFolder dir;
    writeImage(dir.file("white.exr"), 1, 1, {"R", "G", "B"}, {1.0f, 1.0f, 1.0f});
    ImageCall c;
    c.file = dir.file("white.exr");
    c.fallback = {0.5f, 0.5f, 0.5f};
    auto r = image(c, {{std::nanf(""), 0.5f}, {1e30f, 0.5f}, {0.5f, -std::numeric_limits<float>::infinity()}});
    checkNear(r.lane(0), {0.5f, 0.5f, 0.5f});
    checkNear(r.lane(1), {1.0f, 1.0f, 1.0f});
    checkNear(r.lane(2), {0.5f, 0.5f, 0.5f});
}
