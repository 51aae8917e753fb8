// The baker's sampling: texel centres, stratified samples, UDIM offsets, and pixels that do not depend on
// the number of threads.
#include "bake_harness.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <set>
#include <thread>

#include "mxkit/bake/tile_renderer.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/library_lookup.h"

using namespace mxkit;
using namespace mxkit::bake;
using namespace bakeharness;

namespace {
BakeResult bakeGraph(const Document& doc, const fs::path& out, int w, int h, BakeOptions options = {}) {
    options.element = "g/out";
    options.output = out;
    options.width = w;
    options.height = h;
    if (options.threads == 0) options.threads = 1;
    return bake::bake(doc, standardLibraries(), options);
}
}  // namespace

TEST_CASE("bake: each texel holds the value at its centre, the top row near v = 1") {
    Scratch scratch;
    Document doc = document(kTexcoordGraph);
    BakeOptions options;
    options.depth = BitDepth::Float;
    BakeResult r = bakeGraph(doc, scratch.root / "uv.exr", 4, 2, options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    Image image = readImage(scratch.root / "uv.exr");
    REQUIRE(image.width == 4);
    REQUIRE(image.height == 2);
    REQUIRE(image.channels == 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) {
            CHECK(image.at(x, y, 0) == doctest::Approx((x + 0.5) / 4.0));
            CHECK(image.at(x, y, 1) == doctest::Approx(1.0 - (y + 0.5) / 2.0));
        }
    CHECK(image.at(0, 0, 1) == doctest::Approx(0.75));  // the top scanline is the high-v one
    CHECK(image.at(0, 1, 1) == doctest::Approx(0.25));
}

TEST_CASE("bake: samplePoint stratifies a texel evenly and adds the UDIM tile's offset") {
    RenderRequest request;
    request.grid = TileGrid{4, 2};
    request.samples = 2;
    float u = 0, v = 0;
    samplePoint(request, 0, 0, 0, 0, u, v);
    CHECK(u == doctest::Approx(0.0625));
    CHECK(v == doctest::Approx(1.0 - 0.125));
    samplePoint(request, 0, 0, 1, 1, u, v);
    CHECK(u == doctest::Approx(0.1875));
    CHECK(v == doctest::Approx(1.0 - 0.375));
    request.udimU = 2;
    request.udimV = 1;
    request.samples = 1;
    samplePoint(request, 3, 1, 0, 0, u, v);
    CHECK(u == doctest::Approx(2.875));
    CHECK(v == doctest::Approx(1.25));
}

TEST_CASE("bake: --samples N averages N x N stratified samples per texel") {
    // u * u over one texel: the centre gives 0.25; the mean of 2x2 samples (u = 0.25, 0.75) gives 0.3125.
    Scratch scratch;
    Document doc = document(R"(
  <nodegraph name="g">
    <texcoord name="uv" type="vector2" />
    <multiply name="sq" type="vector2"><input name="in1" type="vector2" nodename="uv" /><input name="in2" type="vector2" nodename="uv" /></multiply>
    <output name="out" type="vector2" nodename="sq" />
  </nodegraph>)");
    BakeOptions options;
    options.depth = BitDepth::Float;
    BakeResult one = bakeGraph(doc, scratch.root / "one.exr", 1, 1, options);
    REQUIRE_MESSAGE(one.status == BakeResult::Status::Ok, messages(one));
    options.samples = 2;
    BakeResult four = bakeGraph(doc, scratch.root / "four.exr", 1, 1, options);
    REQUIRE_MESSAGE(four.status == BakeResult::Status::Ok, messages(four));
    CHECK(readImage(scratch.root / "one.exr").at(0, 0, 0) == doctest::Approx(0.25));
    CHECK(readImage(scratch.root / "four.exr").at(0, 0, 0) == doctest::Approx(0.3125));
    CHECK(readImage(scratch.root / "four.exr").at(0, 0, 1) == doctest::Approx(0.3125));
}

TEST_CASE("bake: with --samples N each sample's texture lookup filters over its own cell, not the texel") {
    // A 16 x 16 checker of 2 x 2-texel cells, 0 and 1, baked at 8 x 8: each baked texel covers one cell.
    // One sample per texel has a footprint of 2 image texels: MIP level 1 (8 x 8, each texel one cell's
    // average, 0 or 1) at its texel centre, the cell's value. 2 x 2 samples sit at the image's texel centres
    // (2X + 0.5, 2X + 1.5), each with a footprint of one image texel: level 0 at its texel centres, the
    // cell's value again — as sharp as one sample. With the texel's footprint instead, each sample would read
    // level 1 a quarter texel off its centre: 0.75² + 0.25² = 0.625 of the cell's value and 0.375 of its
    // neighbours', so a 1 would bake as 0.625.
    // 4 x 4 samples, half an image texel apart, magnify level 0: per axis the samples at 2X + 0.25 and
    // 2X + 1.75 take a quarter of the texel across the cell's edge, those at 2X + 0.75 and 2X + 1.25 none, so
    // the weight inside the cell averages w = 0.875 per axis. The diagonal neighbour has the cell's value:
    // a 1 bakes as w² + (1 - w)² = 0.78125, a 0 as 2 w (1 - w) = 0.21875.
    Scratch scratch;
    std::vector<float> checker;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) checker.push_back(static_cast<float>((x / 2 + y / 2) % 2));
    mxkit::image::WriteSpec spec;
    spec.width = spec.height = 16;
    spec.channels = 1;
    spec.channelNames = {"Y"};
    spec.depth = mxkit::image::PixelDepth::Float;
    std::string error;
    auto writer = mxkit::image::openImageWriter(scratch.root / "checker.exr", spec, error);
    REQUIRE_MESSAGE(writer, error);
    REQUIRE(writer->writeRows(0, 16, checker.data()));
    REQUIRE_MESSAGE(writer->close(), writer->error());
    Document doc = document(R"(
  <nodegraph name="g">
    <image name="tex" type="float"><input name="file" type="filename" value="checker.exr" /></image>
    <output name="out" type="float" nodename="tex" />
  </nodegraph>)", (scratch.root / "checker.mtlx").string());
    BakeOptions options;
    options.depth = BitDepth::Float;
    for (int samples : {1, 2, 4}) {
        CAPTURE(samples);
        options.samples = samples;
        const fs::path out = scratch.root / ("baked" + std::to_string(samples) + ".exr");
        BakeResult r = bakeGraph(doc, out, 8, 8, options);
        REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
        const auto baked = readImage(out);
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) {
                CAPTURE(x);
                CAPTURE(y);
                const float cell = static_cast<float>((x + y) % 2);
                const float expected = samples < 4 ? cell : (cell == 1.0f ? 0.78125f : 0.21875f);
                CHECK(baked.at(x, y, 0) == doctest::Approx(expected).epsilon(1e-3));
            }
    }
}

TEST_CASE("bake: the same pixels, bit for bit, with 1 and 2 threads") {
    // The pixels as decoded, not the files: TIFF and OpenEXR files carry the time they were written
    // (OpenImageIO's DateTime), and two bakes a second apart differ there.
    Scratch scratch;
    ReadResult marble = readDocumentFromFile(fs::path(MXKIT_TEST_DATA) / ".." / ".." / "examples" / "materials" / "marble.mtlx");
    REQUIRE(marble.document);
    for (const char* ext : {"png", "exr", "tif"}) {
        std::vector<Image> images;
        for (int threads : {1, 2}) {
            BakeOptions options;
            options.element = "NG_marble/base_color";
            options.output = scratch.root / (std::to_string(threads) + "." + ext);
            options.width = 150;  // not a multiple of the tile size: edge tiles too
            options.height = 70;
            options.threads = threads;
            BakeResult r = bake::bake(*marble.document, standardLibraries(), options);
            REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
            images.push_back(readImage(options.output));
        }
        INFO(ext);
        REQUIRE(images[0].width == 150);
        REQUIRE(images[0].height == 70);
        CHECK(images[0].channels == images[1].channels);
        REQUIRE(images[0].pixels.size() == images[1].pixels.size());
        CHECK(std::memcmp(images[0].pixels.data(), images[1].pixels.data(), images[0].pixels.size() * sizeof(float)) == 0);
        // Not a flat image, which any thread count would get right.
        CHECK(std::any_of(images[0].pixels.begin(), images[0].pixels.end(),
                          [&](float p) { return p != images[0].pixels.front(); }));
    }
}

TEST_CASE("bake: on 2 threads every tile of a many-tile image lands in its place") {
    Document doc = document(kTexcoordGraph);
    Scratch scratch;
    BakeOptions options;
    options.depth = BitDepth::Float;
    options.threads = 2;
    BakeResult r = bakeGraph(doc, scratch.root / "big.exr", 300, 200, options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    Image image = readImage(scratch.root / "big.exr");
    for (int y : {0, 63, 64, 199})
        for (int x : {0, 64, 255, 299}) {
            CHECK(image.at(x, y, 0) == doctest::Approx((x + 0.5) / 300.0));
            CHECK(image.at(x, y, 1) == doctest::Approx(1.0 - (y + 0.5) / 200.0));
        }
}

TEST_CASE("bake: finishTile runs on the rendering threads, once per tile, before the tile reaches the sink") {
    Document doc = document(kTexcoordGraph);
    eval::LibraryLookup lookup(doc, standardLibraries());
    eval::CompileResult compiled = eval::compile(doc, "g/out", "", lookup);
    REQUIRE(compiled.program);
    RenderRequest request;
    request.program = &*compiled.program;
    request.grid = TileGrid{300, 200};
    request.threads = 2;
    std::mutex mutex;
    std::set<std::thread::id> finishers;
    int finished = 0;
    request.finishTile = [&](Tile& tile) {
        for (float& t : tile.texels) t += 10.0f;
        std::lock_guard<std::mutex> lock(mutex);
        finishers.insert(std::this_thread::get_id());
        ++finished;
    };
    int seen = 0;
    const bool ok = renderTiles(request, [&](const Tile& tile) {
        ++seen;
        // Texel (0, 0) of the tile, finished: its uv plus 10.
        CHECK(tile.texels[0] == doctest::Approx((tile.x + 0.5) / 300.0 + 10.0));
        CHECK(tile.texels[1] == doctest::Approx(1.0 - (tile.y + 0.5) / 200.0 + 10.0));
        return true;
    });
    CHECK(ok);
    CHECK(seen == request.grid.count());
    CHECK(finished == request.grid.count());
    CHECK(finishers.count(std::this_thread::get_id()) == 0);
}

TEST_CASE("bake: the default geometry is MaterialX's quad, --geometry uv the unit square, both at texel centres") {
    Document doc = document(R"(
  <nodegraph name="g">
    <position name="p" type="vector3" />
    <normal name="n" type="vector3" />
    <tangent name="t" type="vector3" />
    <bitangent name="b" type="vector3" />
    <output name="out" type="vector3" nodename="p" />
    <output name="frame_n" type="vector3" nodename="n" />
    <output name="frame_t" type="vector3" nodename="t" />
    <output name="frame_b" type="vector3" nodename="b" />
  </nodegraph>)");
    Scratch scratch;
    BakeOptions options;
    options.depth = BitDepth::Float;
    for (BakeGeometry geometry : {BakeGeometry::Quad, BakeGeometry::Uv}) {
        options.geometry = geometry;
        BakeResult r = bakeGraph(doc, scratch.root / "p.exr", 4, 2, options);
        REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
        Image image = readImage(scratch.root / "p.exr");
        REQUIRE(image.channels == 3);
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 4; ++x) {
                const double u = (x + 0.5) / 4.0, v = 1.0 - (y + 0.5) / 2.0;
                INFO("texel " << x << "," << y << (geometry == BakeGeometry::Quad ? " quad" : " uv"));
                CHECK(image.at(x, y, 0) == doctest::Approx(geometry == BakeGeometry::Quad ? 2 * u - 1 : u));
                CHECK(image.at(x, y, 1) == doctest::Approx(geometry == BakeGeometry::Quad ? 2 * v - 1 : v));
                CHECK(image.at(x, y, 2) == 0.0f);
            }
    }
    // The frame of the quad, whichever geometry.
    const std::pair<const char*, std::array<float, 3>> frames[] = {
        {"g/frame_n", {0, 0, 1}}, {"g/frame_t", {1, 0, 0}}, {"g/frame_b", {0, 1, 0}}};
    for (const auto& [output, axis] : frames) {
        options.element = output;
        options.output = scratch.root / "f.exr";
        options.width = options.height = 2;
        options.threads = 1;
        options.foldConstants = false;
        BakeResult r = bake::bake(doc, standardLibraries(), options);
        REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
        Image image = readImage(scratch.root / "f.exr");
        INFO(output);
        for (int c = 0; c < 3; ++c) CHECK(image.at(1, 1, c) == axis[static_cast<std::size_t>(c)]);
    }
}

TEST_CASE("bake: a height of the quad's position differentiates as the same height of the texture coordinates") {
    // On the quad the position moves 2 units per unit of uv: the neighbouring texel heighttonormal differences
    // against must be that far along the tangent and bitangent, or position-driven normals come out flatter.
    Document doc = document(R"(
  <nodegraph name="g">
    <position name="p" type="vector3" />
    <dotproduct name="ph" type="float">
      <input name="in1" type="vector3" nodename="p" />
      <input name="in2" type="vector3" value="0.3, 0.7, 0" />
    </dotproduct>
    <heighttonormal name="fromPosition" type="vector3">
      <input name="in" type="float" nodename="ph" />
      <input name="scale" type="float" value="1" />
    </heighttonormal>
    <texcoord name="tc" type="vector2" />
    <convert name="tc3" type="vector3">
      <input name="in" type="vector2" nodename="tc" />
    </convert>
    <multiply name="twice" type="vector3">
      <input name="in1" type="vector3" nodename="tc3" />
      <input name="in2" type="float" value="2" />
    </multiply>
    <subtract name="quad" type="vector3">
      <input name="in1" type="vector3" nodename="twice" />
      <input name="in2" type="float" value="1" />
    </subtract>
    <dotproduct name="th" type="float">
      <input name="in1" type="vector3" nodename="quad" />
      <input name="in2" type="vector3" value="0.3, 0.7, 0" />
    </dotproduct>
    <heighttonormal name="fromTexcoord" type="vector3">
      <input name="in" type="float" nodename="th" />
      <input name="scale" type="float" value="1" />
    </heighttonormal>
    <output name="out" type="vector3" nodename="fromPosition" />
    <output name="expected" type="vector3" nodename="fromTexcoord" />
  </nodegraph>)");
    Scratch scratch;
    BakeOptions options;
    options.depth = BitDepth::Float;
    options.foldConstants = false;
    BakeResult r = bakeGraph(doc, scratch.root / "fromPosition.exr", 8, 8, options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    options.element = "g/expected";
    options.output = scratch.root / "expected.exr";
    options.width = options.height = 8;
    options.threads = 1;
    r = bake::bake(doc, standardLibraries(), options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    Image got = readImage(scratch.root / "fromPosition.exr"), expected = readImage(scratch.root / "expected.exr");
    // The normal tilts: the test would pass trivially on a flat result.
    CHECK(std::abs(expected.at(3, 3, 0) - 0.5f) > 1e-3f);
    for (int y : {0, 3, 7})
        for (int x : {0, 4, 7})
            for (int c = 0; c < 3; ++c) CHECK(got.at(x, y, c) == doctest::Approx(expected.at(x, y, c)).epsilon(1e-4));
}

TEST_CASE("bake: on the quad each UDIM tile spans [-1, 1] in position, as MaterialX draws one quad per tile") {
    CHECK(bakePosition(BakeGeometry::Quad, 2.25f, 1.75f, 2, 1) == std::array<float, 3>{-0.5f, 0.5f, 0.0f});
    CHECK(bakePosition(BakeGeometry::Uv, 2.25f, 1.75f, 2, 1) == std::array<float, 3>{2.25f, 1.75f, 0.0f});
}

TEST_CASE("bake: a single-output bake of a uniform graph writes its image, filled with the constant") {
    Document doc = document(R"(
  <nodegraph name="g">
    <constant name="c" type="color3"><input name="value" type="color3" value="0.25, 0.5, 1.0" /></constant>
    <output name="out" type="color3" nodename="c" />
  </nodegraph>)");
    Scratch scratch;
    BakeOptions options;
    options.depth = BitDepth::Float;
    BakeResult r = bakeGraph(doc, scratch.root / "c.exr", 3, 2, options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    REQUIRE(r.outputs.size() == 1);
    CHECK_FALSE(r.outputs[0].folded);
    CHECK(r.outputs[0].path == scratch.root / "c.exr");
    Image image = readImage(scratch.root / "c.exr");
    REQUIRE(image.width == 3);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) {
            CHECK(image.at(x, y, 0) == 0.25f);
            CHECK(image.at(x, y, 1) == 0.5f);
            CHECK(image.at(x, y, 2) == 1.0f);
        }
}

TEST_CASE("bake: a single-output bake of a uniform integer reports its value, and unfolded the type is the problem") {
    Document doc = document(R"(
  <nodegraph name="g">
    <constant name="c" type="integer"><input name="value" type="integer" value="3" /></constant>
    <output name="out" type="integer" nodename="c" />
  </nodegraph>)");
    Scratch scratch;
    BakeResult folded = bakeGraph(doc, scratch.root / "i.exr", 2, 2);
    REQUIRE_MESSAGE(folded.status == BakeResult::Status::Ok, messages(folded));
    REQUIRE(folded.outputs.size() == 1);
    CHECK(folded.outputs[0].folded);
    CHECK(folded.outputs[0].value == "3");
    BakeOptions options;
    options.foldConstants = false;
    BakeResult r = bakeGraph(doc, scratch.root / "i.exr", 2, 2, options);
    CHECK(r.status == BakeResult::Status::Failed);
    CHECK(messages(r).find("'g/out' is an integer, which cannot be stored in an image") != std::string::npos);
    CHECK_FALSE(fs::exists(scratch.root / "i.exr"));
}
