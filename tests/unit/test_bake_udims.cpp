// UDIM tiles: numbering, --udims lists, the document's udimset, tiles found on disk, the uv range a
// tile's image covers, and what a tile's image of a <UDIM> texture reads.
#include "bake_harness.h"

#include "mxkit/bake/udims.h"
#include "mxkit/eval/colorspace.h"

using namespace mxkit;
using namespace mxkit::bake;
using namespace bakeharness;

TEST_CASE("udims: tile 1001 + i + 10 j starts at u = i, v = j") {
    CHECK(udimTile(1001)->u == 0);
    CHECK(udimTile(1001)->v == 0);
    CHECK(udimTile(1002)->u == 1);
    CHECK(udimTile(1010)->u == 9);
    CHECK(udimTile(1011)->u == 0);
    CHECK(udimTile(1011)->v == 1);
    CHECK(udimTile(1023)->u == 2);
    CHECK(udimTile(1023)->v == 2);
    CHECK_FALSE(udimTile(1000));
    CHECK(udimTile(1020)->u == 9);  // the last tile of the second row
    CHECK(udimTile(1020)->v == 1);
    CHECK_FALSE(udimTile(10001));
    CHECK(udimTile(1100)->v == 9);  // the last tile textures are read from
    CHECK_FALSE(udimTile(1101));    // beyond it a lookup would read nothing
}

TEST_CASE("udims: lists are sorted and checked") {
    std::string error;
    auto tiles = parseUdimList("1012, 1001,1002,1001", error);
    REQUIRE(tiles);
    REQUIRE(tiles->size() == 3);
    CHECK((*tiles)[0].udim == 1001);
    CHECK((*tiles)[2].udim == 1012);
    CHECK_FALSE(parseUdimList("1001,,1002", error));
    CHECK_FALSE(parseUdimList("1001,abc", error));
    CHECK(error.find("abc") != std::string::npos);
    CHECK_FALSE(parseUdimList("999", error));
}

TEST_CASE("udims: auto takes the udimset geomprop, else files on disk, else 1001") {
    Scratch scratch;
    SearchPath none;
    Document withSet = document(R"(
  <geominfo name="gi1"><geomprop name="udimset" type="stringarray" value="1002,1011" /></geominfo>)");
    UdimPlan plan = autoUdims(withSet, none);
    REQUIRE(plan.tiles.size() == 2);
    CHECK(plan.tiles[0].udim == 1002);
    CHECK(plan.tiles[1].udim == 1011);
    CHECK(plan.source == "udimset");
    CHECK(plan.tiled());

    fs::create_directories(scratch.root / "tex");
    for (const char* f : {"wood.1003.png", "wood.1001.png", "wood.1001.exr", "other.1005.png"})
        std::ofstream(scratch.root / "tex" / f) << "x";
    Document withFiles = document(R"(
  <image name="img" type="color3"><input name="file" type="filename" value="tex/wood.<UDIM>.png" /></image>)",
                                  (scratch.root / "doc.mtlx").string());
    plan = autoUdims(withFiles, none);
    REQUIRE(plan.tiles.size() == 2);
    CHECK(plan.tiles[0].udim == 1001);
    CHECK(plan.tiles[1].udim == 1003);
    CHECK(plan.source == "files on disk");

    plan = autoUdims(document(kTexcoordGraph), none);
    REQUIRE(plan.tiles.size() == 1);
    CHECK(plan.tiles[0].udim == 1001);
    CHECK_FALSE(plan.tiled());
}

TEST_CASE("udims: each tile's image covers its own uv range") {
    Scratch scratch;
    Document doc = document(kTexcoordGraph);
    BakeOptions options;
    options.element = "g/out";
    options.output = scratch.root / "uv.<UDIM>.exr";
    options.width = 4;
    options.height = 4;
    options.depth = BitDepth::Float;
    options.udims = std::vector<int>{1001, 1012};
    options.threads = 1;
    BakeResult r = bake::bake(doc, standardLibraries(), options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    Image a = readImage(scratch.root / "uv.1001.exr");
    Image b = readImage(scratch.root / "uv.1012.exr");
    CHECK(a.at(0, 0, 0) == doctest::Approx(0.125));
    CHECK(a.at(0, 0, 1) == doctest::Approx(0.875));
    CHECK(b.at(0, 0, 0) == doctest::Approx(1.125));  // 1012: u in [1, 2), v in [1, 2)
    CHECK(b.at(0, 0, 1) == doctest::Approx(1.875));
    CHECK(b.at(3, 3, 0) == doctest::Approx(1.875));
    CHECK(b.at(3, 3, 1) == doctest::Approx(1.125));

    // Without <UDIM> in the file name there is nowhere to put the tiles.
    options.output = scratch.root / "uv.exr";
    r = bake::bake(doc, standardLibraries(), options);
    CHECK(r.status == BakeResult::Status::Usage);
    CHECK_FALSE(fs::exists(options.output));
}

TEST_CASE("udims: a shard bakes every N-th image tile") {
    Scratch scratch;
    Document doc = document(kTexcoordGraph);
    BakeOptions options;
    options.element = "g/out";
    // EXR: the texture coordinates of tiles beyond 1001 exceed 1, which 8-bit pixels cannot hold.
    options.output = scratch.root / "uv.<UDIM>.exr";
    options.width = options.height = 8;
    options.udims = std::vector<int>{1001, 1002, 1003};
    options.threads = 1;
    options.shardIndex = 1;
    options.shardCount = 2;
    BakeResult r = bake::bake(doc, standardLibraries(), options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    CHECK(scratch.files(scratch.root) == std::vector<std::string>{"uv.1002.exr"});
    options.shardIndex = 0;
    r = bake::bake(doc, standardLibraries(), options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    CHECK(scratch.files(scratch.root) == std::vector<std::string>{"uv.1001.exr", "uv.1002.exr", "uv.1003.exr"});
    options.shardIndex = 2;
    CHECK(bake::bake(doc, standardLibraries(), options).status == BakeResult::Status::Usage);
}

TEST_CASE("udims: the tiled_checker example bakes each tile's own checker, four times over") {
    // examples/packages/sources/tiled_checker.mtlx looks its <UDIM> checker up at uv * 4: the point's uv picks
    // the tile, so a 64x64 bake of tile T shows checker.T.png (16x16) four times, one texel per pixel.
    const fs::path source = fs::path(MXKIT_TEST_DATA).parent_path().parent_path() / "examples/packages/sources";
    ReadResult read = readDocumentFromFile(source / "tiled_checker.mtlx");
    REQUIRE(read.document);
    Scratch scratch;
    BakeOptions options;
    options.element = "NG_tiled_checker/base_color";
    options.output = scratch.root / "checker.<UDIM>.exr";
    options.width = 64;
    options.height = 64;
    options.depth = BitDepth::Float;
    options.udims = std::vector<int>{1001, 1002};
    options.threads = 1;
    BakeResult r = bake::bake(*read.document, standardLibraries(), options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    // The file is srgb_texture; the float bake holds the working space's (lin_rec709, the document naming
    // none) values.
    const eval::ColorTransformResult decode = eval::colorTransform("srgb_texture", "lin_rec709");
    REQUIRE(decode);
    for (const std::string tile : {"1001", "1002"}) {
        CAPTURE(tile);
        const Image texture = readImage(source / "textures" / ("checker." + tile + ".png"));
        const Image baked = readImage(scratch.root / ("checker." + tile + ".exr"));
        REQUIRE(texture.width == 16);
        REQUIRE(baked.width == 64);
        // The texels inside a 4x4 check, where the filter footprint stays within one colour.
        int compared = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                if (x % 4 == 0 || x % 4 == 3 || y % 4 == 0 || y % 4 == 3) continue;
                CAPTURE(x);
                CAPTURE(y);
                float expected[3];
                for (int c = 0; c < 3; ++c) expected[c] = texture.at(x % 16, y % 16, c);
                eval::applyColorTransform(*decode.transform, expected, expected, 3, 1, 1);
                for (int c = 0; c < 3; ++c) REQUIRE(baked.at(x, y, c) == doctest::Approx(expected[c]).epsilon(0.002));
                ++compared;
            }
        CHECK(compared == 64 * 64 / 4);
    }
}
