// A bake that cannot be done says why and leaves the disk as it was: absurd sizes refused up front,
// existing files untouched, no temporary files left behind.
#include "bake_harness.h"

#include <nlohmann/json.hpp>

#include "mxkit/bake/report.h"
#include "mxkit/eval/texture.h"

using namespace mxkit;
using namespace mxkit::bake;
using namespace bakeharness;

TEST_CASE("bake failures: an absurd size is refused up front with the memory it would need") {
    auto problem = checkImageSize(1000000, 1000000);
    REQUIRE(problem);
    CHECK(problem->find("1000000x1000000") != std::string::npos);
    CHECK(problem->find("TiB") != std::string::npos);
    CHECK(checkImageSize(40000, 40000));  // under the side limit, over the memory limit
    CHECK_FALSE(checkImageSize(8192, 8192));
    CHECK(checkImageSize(0, 16));
    CHECK(checkImageSize(16, -1));

    Scratch scratch;
    BakeOptions options;
    options.element = "g/out";
    options.output = scratch.root / "huge.png";
    options.width = options.height = 1000000;
    BakeResult r = bake::bake(document(kTexcoordGraph), standardLibraries(), options);
    CHECK(r.status == BakeResult::Status::Usage);
    CHECK(scratch.files(scratch.root).empty());
}

TEST_CASE("bake failures: a graph that fails to compile leaves an existing image intact") {
    Scratch scratch;
    const fs::path target = scratch.root / "out.png";
    std::ofstream(target, std::ios::binary) << "the previous bake";
    Document doc = document(R"(
  <nodegraph name="g">
    <no_such_node name="n" type="color3" />
    <output name="out" type="color3" nodename="n" />
  </nodegraph>)", (scratch.root / "broken.mtlx").string());
    BakeOptions options;
    options.element = "g/out";
    options.output = target;
    options.width = options.height = 16;
    BakeResult r = bake::bake(doc, standardLibraries(), options);
    CHECK(r.status == BakeResult::Status::Failed);
    CHECK(messages(r).find("broken.mtlx:5:5: error:") != std::string::npos);  // the unknown node's line
    CHECK(fileBytes(target) == "the previous bake");
    CHECK(scratch.files(scratch.root) == std::vector<std::string>{"out.png"});
}

TEST_CASE("bake failures: one failing input of a material writes none of its images") {
    Scratch scratch;
    fs::create_directories(scratch.root / "out");
    std::ofstream(scratch.root / "out" / "M_base_color.png", std::ios::binary) << "old";
    Document doc = document(R"(
  <nodegraph name="NG">
    <texcoord name="uv" type="vector2" />
    <extract name="u" type="float"><input name="in" type="vector2" nodename="uv" /><input name="index" type="integer" value="0" /></extract>
    <combine3 name="col" type="color3"><input name="in1" type="float" nodename="u" /><input name="in2" type="float" nodename="u" /><input name="in3" type="float" nodename="u" /></combine3>
    <no_such_node name="bad" type="float" />
    <output name="base_color" type="color3" nodename="col" />
    <output name="broken" type="float" nodename="bad" />
  </nodegraph>
  <standard_surface name="SR" type="surfaceshader">
    <input name="base_color" type="color3" nodegraph="NG" output="base_color" />
    <input name="specular_roughness" type="float" nodegraph="NG" output="broken" />
  </standard_surface>
  <surfacematerial name="M" type="material"><input name="surfaceshader" type="surfaceshader" nodename="SR" /></surfacematerial>)",
                            (scratch.root / "m.mtlx").string());
    BakeOptions options;
    options.output = scratch.root / "out";
    options.width = options.height = 16;
    BakeResult r = bake::bake(doc, standardLibraries(), options);
    CHECK(r.status == BakeResult::Status::Failed);
    CHECK(fileBytes(scratch.root / "out" / "M_base_color.png") == "old");
    CHECK(scratch.files(scratch.root / "out") == std::vector<std::string>{"M_base_color.png"});
}

TEST_CASE("bake failures: an unwritable destination fails cleanly") {
    Scratch scratch;
    fs::create_directories(scratch.root / "taken.png");  // a folder where the image should go
    BakeOptions options;
    options.element = "g/out";
    options.output = scratch.root / "taken.png";
    options.width = options.height = 8;
    BakeResult r = bake::bake(document(kTexcoordGraph), standardLibraries(), options);
    CHECK(r.status == BakeResult::Status::Failed);
    CHECK(fs::is_directory(scratch.root / "taken.png"));
    CHECK(scratch.files(scratch.root) == std::vector<std::string>{"taken.png"});
}

TEST_CASE("bake failures: bad options are usage errors") {
    Scratch scratch;
    Document doc = document(kTexcoordGraph);
    BakeOptions options;
    options.element = "g/out";
    options.output = scratch.root / "a.png";
    options.samples = 0;
    CHECK(bake::bake(doc, standardLibraries(), options).status == BakeResult::Status::Usage);
    options.samples = 1;
    options.depth = BitDepth::Half;  // PNG holds 8 or 16 bits
    CHECK(bake::bake(doc, standardLibraries(), options).status == BakeResult::Status::Usage);
    options.depth.reset();
    options.output = scratch.root / "a.bmpx";
    CHECK(bake::bake(doc, standardLibraries(), options).status == BakeResult::Status::Usage);
    options.output = scratch.root / "a.png";
    options.element = "nothing/here";
    CHECK(bake::bake(doc, standardLibraries(), options).status == BakeResult::Status::Usage);
    CHECK(scratch.files(scratch.root).empty());
}

TEST_CASE("bake failures: a material whose shader input names no node says so and writes nothing") {
    Scratch scratch;
    Document doc = document(R"(
  <surfacematerial name="M2" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="nosuch" />
  </surfacematerial>)", (scratch.root / "noshader.mtlx").string());
    BakeOptions options;
    options.output = scratch.root / "out";
    options.width = options.height = 8;
    BakeResult r = bake::bake(doc, standardLibraries(), options);
    CHECK(r.status == BakeResult::Status::Failed);
    INFO(messages(r));
    CHECK(messages(r).find("noshader.mtlx:5:5: error: material 'M2': its input 'surfaceshader' names no shader node [bake/no-shader]") !=
          std::string::npos);
    CHECK(scratch.files(scratch.root).empty());
}

namespace {
// A material whose base_color and coat_color read one image file that is not there (its file input: line 6, column 7).
const char* kMissingTexture = R"(
  <nodegraph name="NG">
    <image name="tex" type="color3">
      <input name="file" type="filename" value="nothere.png" />
    </image>
    <output name="base_color" type="color3" nodename="tex" />
  </nodegraph>
  <standard_surface name="SR" type="surfaceshader">
    <input name="base_color" type="color3" nodegraph="NG" output="base_color" />
    <input name="coat_color" type="color3" nodegraph="NG" output="base_color" />
  </standard_surface>
  <surfacematerial name="M" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="SR" />
  </surfacematerial>
)";
}  // namespace

TEST_CASE("bake failures: a texture that cannot be read is an error at its node, and nothing is written") {
    Scratch scratch;
    Document doc = document(kMissingTexture, (scratch.root / "mat.mtlx").string());
    BakeOptions options;
    options.output = scratch.root / "out";
    options.width = options.height = 4;
    options.threads = 1;
    BakeResult r = bake::bake(doc, standardLibraries(), options);
    CHECK(r.status == BakeResult::Status::Failed);
    INFO(messages(r));
    CHECK(messages(r).find("mat.mtlx:6:7: error: image 'nothere.png' is not found") != std::string::npos);
    CHECK(messages(r).find("--allow-missing") != std::string::npos);
    CHECK(messages(r).find("using the default value") == std::string::npos);
    REQUIRE(r.missing.size() == 1);  // once, though two inputs read it
    CHECK(r.missing[0].location.str().find("mat.mtlx:6:7") != std::string::npos);
    CHECK(r.outputs.empty());
    CHECK_FALSE(r.document);
    CHECK((!fs::exists(scratch.root / "out") || scratch.files(scratch.root / "out").empty()));

    // --allow-missing: the default value is baked (folded: the image is uniform) and the file still reported.
    options.allowMissing = true;
    BakeResult allowed = bake::bake(doc, standardLibraries(), options);
    REQUIRE_MESSAGE(allowed.status == BakeResult::Status::Ok, messages(allowed));
    REQUIRE(allowed.missing.size() == 1);
    CHECK(allowed.missing[0].severity == Severity::Warning);
    CHECK(messages(allowed).find("warning: image 'nothere.png' is not found") != std::string::npos);
    CHECK(allowed.document);
}

TEST_CASE("bake failures: a texture file that is not an image, read through a library graph, is an error at "
          "the user's input, and the report lists it") {
    Scratch scratch;
    std::ofstream(scratch.root / "garbage.png", std::ios::binary) << "not a PNG at all";
    Document doc = document(R"(
  <nodegraph name="g">
    <tiledimage name="tex" type="color3">
      <input name="file" type="filename" value="garbage.png" />
      <input name="uvtiling" type="vector2" value="2, 2" />
    </tiledimage>
    <output name="out" type="color3" nodename="tex" />
  </nodegraph>)", (scratch.root / "mat.mtlx").string());
    BakeOptions options;
    options.element = "g/out";
    options.output = scratch.root / "out.png";
    options.width = options.height = 4;
    options.threads = 1;
    BakeResult r = bake::bake(doc, standardLibraries(), options);
    CHECK(r.status == BakeResult::Status::Failed);
    INFO(messages(r));
    // The file input's line in the user's document (the image node reading it is in NG_tiledimage).
    CHECK(messages(r).find("mat.mtlx:6:7: error: cannot read image '") != std::string::npos);
    CHECK(messages(r).find("[bake/missing-texture]") != std::string::npos);
    REQUIRE(r.missing.size() == 1);
    CHECK(r.missing[0].code == eval::kMissingTextureCode);
    CHECK_FALSE(fs::exists(scratch.root / "out.png"));

    // The report's entry: the file and why, at the input, without what the evaluator would do instead.
    const auto report = nlohmann::json::parse(formatBakeReport(r, ReportContext{"mat.mtlx", "mxbake", 0.0, 1}));
    REQUIRE(report["missing"].size() == 1);
    const std::string message = report["missing"][0]["message"];
    CHECK(message.find("garbage.png") != std::string::npos);
    CHECK(message.find("using the default value") == std::string::npos);
    CHECK(report["missing"][0]["location"].get<std::string>().find("mat.mtlx:6:7") != std::string::npos);
    CHECK(report["status"] == "failed");

    options.allowMissing = true;
    BakeResult allowed = bake::bake(doc, standardLibraries(), options);
    REQUIRE_MESSAGE(allowed.status == BakeResult::Status::Ok, messages(allowed));
    CHECK(messages(allowed).find("mat.mtlx:6:7: warning: cannot read image '") != std::string::npos);
    CHECK(messages(allowed).find("[eval/missing-texture]") != std::string::npos);
    REQUIRE(allowed.missing.size() == 1);
}
