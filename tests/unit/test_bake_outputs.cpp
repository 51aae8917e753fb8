// What a bake writes besides its images: coverage masks (--coverage-mask), the contact sheet (--preview) and
// the report's outputs (tiles, coverage, time, shared images), and the bad options for them.

#include "bake_harness.h"

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "mesh_harness.h"
#include "mxkit/bake/preview.h"
#include "mxkit/bake/report.h"
#include "mxkit/eval/colorspace.h"
#include "mxkit/image/image_io.h"
#include "mxkit/mesh/uv_raster.h"

using namespace mxkit;
using namespace mxkit::bake;
using namespace bakeharness;

namespace {

// A colour that varies with u, read by two inputs (one image), and a normal: two images per tile.
const char* kMaterial = R"(
  <nodegraph name="NG">
    <texcoord name="uv" type="vector2" />
    <extract name="u" type="float"><input name="in" type="vector2" nodename="uv" /><input name="index" type="integer" value="0" /></extract>
    <multiply name="u4" type="float"><input name="in1" type="float" nodename="u" /><input name="in2" type="float" value="0.4" /></multiply>
    <combine3 name="col" type="color3"><input name="in1" type="float" nodename="u4" /><input name="in2" type="float" value="0.5" /><input name="in3" type="float" value="0.25" /></combine3>
    <combine3 name="n" type="vector3"><input name="in1" type="float" value="0" /><input name="in2" type="float" value="0" /><input name="in3" type="float" value="1" /></combine3>
    <multiply name="lean" type="vector3"><input name="in1" type="vector3" nodename="n" /><input name="in2" type="float" nodename="u4" /></multiply>
    <output name="color" type="color3" nodename="col" />
    <output name="normal" type="vector3" nodename="lean" />
  </nodegraph>
  <standard_surface name="SR" type="surfaceshader">
    <input name="base_color" type="color3" nodegraph="NG" output="color" />
    <input name="subsurface_color" type="color3" nodegraph="NG" output="color" />
    <input name="normal" type="vector3" nodegraph="NG" output="normal" />
  </standard_surface>
  <surfacematerial name="M" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="SR" />
  </surfacematerial>
)";

constexpr int kWidth = 8, kHeight = 4;

BakeResult bakeMaterial(const fs::path& source, const fs::path& folder, BakeOptions options = {}) {
    const Document doc = document(kMaterial, source.string());
    options.output = folder;
    options.width = kWidth;
    options.height = kHeight;
    options.threads = 1;
    return bake::bake(doc, standardLibraries(), options);
}

// sRGB encoding of a linear value, as the display shows it.
float srgb(float linear) { return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f; }

// Sheet pixel (x, y) inside cell (line, column) of a sheet of 256-texel cells with a 4-texel gap.
float sheetAt(const Image& sheet, int line, int column, int x, int y, int c, int band) {
    return sheet.at(4 + column * (kPreviewCellSize + 4) + x, 4 + line * (kPreviewCellSize + band + 4) + y, c);
}

}  // namespace

TEST_CASE("bake outputs: --coverage-mask on the flat quad writes one all-covered 8-bit mask per tile, and the report lists them per output") {
    Scratch scratch;
    BakeOptions options;
    options.coverageMask = true;
    options.udims = std::vector<int>{1001, 1002};
    BakeResult r = bakeMaterial(scratch.root / "mat.mtlx", scratch.root / "out", options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    CHECK(scratch.files(scratch.root / "out") ==
          std::vector<std::string>{"M_base_color.1001.png", "M_base_color.1002.png", "M_normal.1001.png", "M_normal.1002.png",
                                   "mat_baked.mtlx", "mat_coverage.1001.png", "mat_coverage.1002.png"});
    REQUIRE(r.masks.size() == 2);
    CHECK(r.masks[0].udim == 1001);
    CHECK(r.masks[1].udim == 1002);
    for (const BakedOutput& m : r.masks) {
        CHECK(m.coverage == 1.0);
        const Image mask = readImage(m.path);
        CHECK(mask.channels == 1);
        CHECK(mask.width == kWidth);
        for (float v : mask.pixels) CHECK(v == 1.0f);
        image::ReadResult raw = image::readImage(m.path);
        REQUIRE(raw.image);
        CHECK(raw.image->bitsPerChannel == 8);
    }
    // The baked document reads no mask: it is for the pipeline, not the material.
    CHECK(fileBytes(*r.document).find("coverage") == std::string::npos);

    // The report: per output its tiles with their coverage, its time, and the inputs sharing it.
    nlohmann::json report = nlohmann::json::parse(formatBakeReport(r, ReportContext{"mat.mtlx", "mxbake test", 1.0, 1}));
    REQUIRE(report["outputs"].size() == 2);
    const nlohmann::json& color = report["outputs"][0];
    CHECK(color["input"] == "base_color");
    CHECK(color["shared_by"] == nlohmann::json::array({"subsurface_color"}));
    REQUIRE(color["tiles"].size() == 2);
    double sum = 0.0;
    for (std::size_t i = 0; i < 2; ++i) {
        CHECK(color["tiles"][i]["udim"] == (i == 0 ? 1001 : 1002));
        CHECK(color["tiles"][i]["coverage"] == 1.0);
        CHECK(fs::exists(color["tiles"][i]["path"].get<std::string>()));
        sum += color["tiles"][i]["seconds"].get<double>();
    }
    CHECK(color["seconds"].get<double>() == doctest::Approx(sum));
    CHECK(report["outputs"][1]["input"] == "normal");
    CHECK(report["outputs"][1]["shared_by"].empty());
    REQUIRE(report["coverage_masks"].size() == 2);
    CHECK(report["coverage_masks"][1]["udim"] == 1002);
    CHECK(report["preview"].is_null());
    // The flat list keeps one entry per image, with its coverage.
    for (const auto& entry : report["images"]) CHECK(entry["coverage"] == 1.0);
}

TEST_CASE("bake outputs: a mesh's coverage mask is 1 exactly where a triangle covers the texel centre, before padding") {
    Scratch scratch;
    meshharness::writeObj(meshharness::cube(), scratch.root / "cube.obj");
    mesh::MeshReadResult read = mesh::readMesh(scratch.root / "cube.obj");
    REQUIRE(read.mesh);
    const Document doc = document(R"(
  <nodegraph name="g">
    <texcoord name="uv" type="vector2" />
    <extract name="u" type="float"><input name="in" type="vector2" nodename="uv" /><input name="index" type="integer" value="0" /></extract>
    <output name="out" type="float" nodename="u" />
  </nodegraph>)");
    BakeOptions options;
    options.element = "g/out";
    options.output = scratch.root / "cube.tif";
    options.width = options.height = 64;
    options.depth = BitDepth::Float;
    options.mesh = &*read.mesh;
    options.coverageMask = true;
    BakeResult r = bake::bake(doc, standardLibraries(), options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    REQUIRE(r.masks.size() == 1);
    CHECK(r.masks[0].path == scratch.root / "cube_coverage.tif");
    const mesh::TexelMap map = mesh::rasterizeUv(*read.mesh, {0, 0}, 64, 64, 4);
    const Image mask = readImage(scratch.root / "cube_coverage.tif");
    const Image baked = readImage(scratch.root / "cube.tif");
    REQUIRE(mask.channels == 1);
    std::size_t covered = 0, padded = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const mesh::TexelState state = map.state[map.index(x, y)];
            CHECK(mask.at(x, y, 0) == (state == mesh::TexelState::Covered ? 1.0f : 0.0f));
            covered += state == mesh::TexelState::Covered;
            // Padding texels have values in the image, but are not covered.
            if (state == mesh::TexelState::Padding && baked.at(x, y, 0) > 0.0f) ++padded;
        }
    CHECK(covered > 0);
    CHECK(covered < 64u * 64u);
    CHECK(padded > 0);
    const double fraction = double(covered) / (64.0 * 64.0);
    CHECK(r.masks[0].coverage == doctest::Approx(fraction));
    REQUIRE(r.outputs.size() == 1);
    CHECK(r.outputs[0].coverage == doctest::Approx(fraction));
}

TEST_CASE("bake outputs: a coverage mask in a format that cannot hold it exactly is a usage error, and nothing is written") {
    for (ImageFormat format : {ImageFormat::Exr, ImageFormat::Jpeg}) {
        Scratch scratch;
        BakeOptions options;
        options.coverageMask = true;
        options.format = format;
        BakeResult r = bakeMaterial(scratch.root / "mat.mtlx", scratch.root / "out", options);
        CHECK(r.status == BakeResult::Status::Usage);
        CHECK(messages(r).find("--coverage-mask writes exact 8-bit single-channel images") != std::string::npos);
        CHECK_FALSE(fs::exists(scratch.root / "out"));
    }
}

TEST_CASE("bake outputs: --preview is a contact sheet of every output's tiles, then the masks, shown as sRGB") {
    Scratch scratch;
    BakeOptions options;
    options.coverageMask = true;
    options.udims = std::vector<int>{1001, 1002};
    options.format = ImageFormat::Tiff;
    options.depth = BitDepth::Float;
    options.preview = scratch.root / "out" / "preview.png";  // in the folder the bake makes
    BakeResult r = bakeMaterial(scratch.root / "mat.mtlx", scratch.root / "out", options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    REQUIRE(r.preview);
    CHECK(*r.preview == options.preview);
    const Image sheet = readImage(options.preview);
    const int band = r.previewLabelled ? image::kSheetLabelHeight : 0;
    // Lines: base_color (two tiles), normal (two tiles), the masks; 256-texel cells, the 8x4 images 256x128.
    CHECK(sheet.width == 4 + 2 * (kPreviewCellSize + 4));
    CHECK(sheet.height == 4 + 3 * (kPreviewCellSize + band + 4));
    CHECK(sheet.channels == 3);
    // base_color tile 1002, texel (5, 1): float linear in the file, sRGB on the sheet (32 sheet texels a texel).
    const Image linear = readImage(scratch.root / "out" / "M_base_color.1002.tif");
    for (int c = 0; c < 3; ++c)
        CHECK(sheetAt(sheet, 0, 1, 5 * 32 + 16, 1 * 32 + 16, c, band) == doctest::Approx(srgb(linear.at(5, 1, c))).epsilon(0.01));
    // The normal map is shown encoded, as stored (0.5 n + 0.5), not converted.
    const Image normal = readImage(scratch.root / "out" / "M_normal.1001.tif");
    CHECK(sheetAt(sheet, 1, 0, 3 * 32 + 16, 2 * 32 + 16, 2, band) == doctest::Approx(normal.at(3, 2, 2)).epsilon(0.01));
    // The masks: white where covered (everywhere on the quad); below the 128-texel picture, background.
    CHECK(sheetAt(sheet, 2, 1, 100, 60, 0, band) == 1.0f);
    CHECK(sheetAt(sheet, 2, 1, 100, 200, 0, band) == doctest::Approx(0.1).epsilon(0.05));
    if (r.previewLabelled) {
        // Some label ink in the band under the first cell.
        bool ink = false;
        for (int y = kPreviewCellSize; y < kPreviewCellSize + band; ++y)
            for (int x = 0; x < 100; ++x) ink = ink || sheetAt(sheet, 0, 0, x, y, 0, band) > 0.5f;
        CHECK(ink);
    }
    // The report names it.
    nlohmann::json report = nlohmann::json::parse(formatBakeReport(r, ReportContext{"mat.mtlx", "mxbake test", 1.0, 1}));
    CHECK(report["preview"] == options.preview.string());
}

TEST_CASE("bake outputs: a failed bake writes no preview and no mask") {
    Scratch scratch;
    // The quad's negative positions cannot go into an 8-bit image.
    const Document doc = document(R"(
  <nodegraph name="g">
    <position name="p" type="vector3" />
    <output name="out" type="vector3" nodename="p" />
  </nodegraph>)");
    BakeOptions options;
    options.element = "g/out";
    options.output = scratch.root / "p.png";
    options.width = options.height = 4;
    options.coverageMask = true;
    options.preview = scratch.root / "preview.png";
    BakeResult r = bake::bake(doc, standardLibraries(), options);
    CHECK(r.status == BakeResult::Status::Failed);
    CHECK_FALSE(r.preview);
    CHECK(r.masks.empty());
    CHECK(scratch.files(scratch.root).empty());
}

TEST_CASE("bake outputs: bad --preview paths are usage errors, and nothing is written") {
    Scratch scratch;
    scratch.write("afile", "x");
    fs::create_directories(scratch.root / "folder.png");
    struct Case {
        fs::path preview;
        std::string message;
        int shards = 1;
    };
    const Case cases[] = {
        {scratch.root / "missing" / "p.png", "the folder '" + (scratch.root / "missing").string() + "' does not exist"},
        {scratch.root / "afile" / "p.png", "does not exist"},
        {scratch.root / "p.jpg", "must name a .png file"},
        {scratch.root / "folder.png", "is a folder"},
        {scratch.root / "out" / "M_base_color.png", "is where M.base_color is written"},
        {scratch.root / "out" / "." / "mat_coverage.png", "is where the coverage mask is written"},
        {scratch.root / "p.png", "a shard writes only part of it", 2},
        {"/proc/mxkit-preview.png", "cannot be written"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.preview);
        BakeOptions options;
        options.coverageMask = true;
        options.preview = c.preview;
        options.shardCount = c.shards;
        BakeResult r = bakeMaterial(scratch.root / "mat.mtlx", scratch.root / "out", options);
        CHECK(r.status == BakeResult::Status::Usage);
        CHECK_MESSAGE(messages(r).find(c.message) != std::string::npos, messages(r));
        CHECK(scratch.files(scratch.root) == std::vector<std::string>{"afile", "folder.png"});
        CHECK(scratch.files(scratch.root / "folder.png").empty());
    }
}
