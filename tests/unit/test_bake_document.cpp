// Material bakes: which inputs become images and which fold to constants, colour conventions, and the
// baked document (reads back, standard nodes only, image nodes with relative paths and colorspace).
#include "bake_harness.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "mxkit/bake/report.h"
#include "mxkit/eval/colorspace.h"
#include "mxkit/model/value.h"
#include "mxkit/resolve/loader.h"

using namespace mxkit;
using namespace mxkit::bake;
using namespace bakeharness;

namespace {

// The material every bake here bakes: M over the shader SR.
const std::string kMaterialM = R"(
  <surfacematerial name="M" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="SR" />
  </surfacematerial>
)";

const std::string kMaterial = R"(
  <nodegraph name="NG">
    <texcoord name="uv" type="vector2" />
    <extract name="u" type="float"><input name="in" type="vector2" nodename="uv" /><input name="index" type="integer" value="0" /></extract>
    <combine3 name="col" type="color3"><input name="in1" type="float" nodename="u" /><input name="in2" type="float" nodename="u" /><input name="in3" type="float" nodename="u" /></combine3>
    <combine3 name="vec" type="vector3"><input name="in1" type="float" nodename="u" /><input name="in2" type="float" value="0" /><input name="in3" type="float" value="1" /></combine3>
    <constant name="grey" type="color3"><input name="value" type="color3" value="0.5, 0.25, 0.125" /></constant>
    <output name="base_color" type="color3" nodename="col" />
    <output name="specular_color" type="color3" nodename="grey" />
    <output name="normal" type="vector3" nodename="vec" />
  </nodegraph>
  <constant name="rough" type="float"><input name="value" type="float" value="0.4" /></constant>
  <standard_surface name="SR" type="surfaceshader">
    <input name="base_color" type="color3" nodegraph="NG" output="base_color" />
    <input name="specular_color" type="color3" nodegraph="NG" output="specular_color" />
    <input name="normal" type="vector3" nodegraph="NG" output="normal" />
    <input name="specular_roughness" type="float" nodename="rough" />
    <input name="coat" type="float" value="0.3" />
  </standard_surface>
)" + kMaterialM;

BakeResult bakeMaterial(const Document& doc, const fs::path& folder, BakeOptions options = {}) {
    options.output = folder;
    options.width = 8;
    options.height = 4;
    options.threads = 1;
    return bake::bake(doc, standardLibraries(), options);
}

const Element* inputOf(const Element& node, std::string_view name) {
    for (const Element* in : node.childElements("input"))
        if (in->name() == name) return in;
    return nullptr;
}

// The baked document of a material bake that bakes one input (`input` of `material`), read back.
Document bakedWithOneImage(const Document& doc, const fs::path& folder, const std::string& material, const std::string& input) {
    BakeResult r = bakeMaterial(doc, folder);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    REQUIRE(r.outputs.size() == 1);
    CHECK(r.outputs[0].material == material);
    CHECK(r.outputs[0].input == input);
    REQUIRE(r.document);
    ReadResult baked = readDocumentFromFile(*r.document);
    REQUIRE(baked.document);
    return std::move(*baked.document);
}

}  // namespace

TEST_CASE("bake document: graph inputs become images, uniform ones constants, the rest stay") {
    Scratch scratch;
    Document doc = document(kMaterial, (scratch.root / "mat.mtlx").string());
    BakeResult r = bakeMaterial(doc, scratch.root / "out");
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    REQUIRE(r.document);
    CHECK(scratch.files(scratch.root / "out") ==
          std::vector<std::string>{"M_base_color.png", "M_normal.png", "mat_baked.mtlx"});

    int folded = 0;
    for (const BakedOutput& o : r.outputs) {
        if (o.input == "specular_color") {
            CHECK(o.folded);
            CHECK(o.value == "0.5, 0.25, 0.125");
            ++folded;
        }
        if (o.input == "specular_roughness") {
            CHECK(o.folded);
            CHECK(o.value == "0.4");
            ++folded;
        }
        if (o.input == "base_color") CHECK(o.colorspace == "srgb_texture");
        if (o.input == "normal") CHECK(o.colorspace.empty());
    }
    CHECK(folded == 2);

    // Read the baked document back from disk, as a renderer would.
    ReadResult back = readDocumentFromFile(*r.document);
    REQUIRE(back.document);
    CHECK_FALSE(hasErrors(back.diagnostics));
    const Element& root = back.document->root;
    int images = 0;
    for (const Element* e : root.childElements()) {
        CHECK(e->category != "nodegraph");
        CHECK(e->category.find("include") == std::string::npos);
        // Every node resolves to a standard library nodedef.
        NodeDefResolution resolution = standardLibraries().resolveNodeDef(*e);
        CHECK_MESSAGE(resolution.nodedef, e->category << " " << e->name() << ": " << resolution.message);
        if (e->category != "image") continue;
        ++images;
        const Element* file = inputOf(*e, "file");
        REQUIRE(file);
        std::string value(file->attribute("value"));
        CHECK(fs::path(value).is_relative());
        CHECK(fs::exists(r.document->parent_path() / value));
        if (e->type() == "color3") CHECK(file->attribute("colorspace") == "srgb_texture");
        if (e->type() == "vector3") CHECK_FALSE(file->hasAttribute("colorspace"));
    }
    CHECK(images == 2);
    const Element* shader = root.findChild("SR");
    REQUIRE(shader);
    CHECK(inputOf(*shader, "specular_color")->attribute("value") == "0.5, 0.25, 0.125");
    CHECK_FALSE(inputOf(*shader, "specular_color")->hasAttribute("nodegraph"));
    CHECK(inputOf(*shader, "specular_roughness")->attribute("value") == "0.4");
    CHECK(inputOf(*shader, "coat")->attribute("value") == "0.3");
    const Element* base = inputOf(*shader, "base_color");
    REQUIRE(base);
    const Element* image = root.findChild(base->attribute("nodename"));
    REQUIRE(image);
    CHECK(image->category == "image");
    const Element* material = root.findChild("M");
    REQUIRE(material);
    CHECK(inputOf(*material, "surfaceshader")->attribute("nodename") == "SR");
}

TEST_CASE("bake document: 8-bit colour is sRGB-encoded, a normal 0.5 n + 0.5, float colour stays linear") {
    Scratch scratch;
    Document doc = document(kMaterial, (scratch.root / "mat.mtlx").string());
    REQUIRE(bakeMaterial(doc, scratch.root / "png").status == BakeResult::Status::Ok);
    Image colour = readImage(scratch.root / "png" / "M_base_color.png");
    Image normal = readImage(scratch.root / "png" / "M_normal.png");
    for (int x = 0; x < 8; ++x) {
        const float u = (x + 0.5f) / 8.0f;
        const float encoded = eval::encodeTransfer(eval::TransferFunction{eval::TransferFunction::Kind::Srgb}, u);
        CHECK(std::abs(colour.at(x, 1, 0) - encoded) <= 0.6f / 255.0f);
        CHECK(std::abs(normal.at(x, 1, 0) - (0.5f * u + 0.5f)) <= 0.6f / 255.0f);
        CHECK(std::abs(normal.at(x, 1, 2) - 1.0f) <= 0.6f / 255.0f);
    }

    BakeOptions options;
    options.format = ImageFormat::Exr;
    options.depth = BitDepth::Float;
    BakeResult r = bakeMaterial(doc, scratch.root / "exr", options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    Image linear = readImage(scratch.root / "exr" / "M_base_color.exr");
    CHECK(linear.at(3, 0, 0) == doctest::Approx(3.5 / 8.0));
    ReadResult back = readDocumentFromFile(*r.document);
    REQUIRE(back.document);
    const Element* image = back.document->root.findChild("SR_base_color");
    REQUIRE(image);
    CHECK(inputOf(*image, "file")->attribute("colorspace") == "lin_rec709");
}

TEST_CASE("bake document: --no-fold-constants bakes uniform inputs to images") {
    Scratch scratch;
    Document doc = document(kMaterial, (scratch.root / "mat.mtlx").string());
    BakeOptions options;
    options.foldConstants = false;
    BakeResult r = bakeMaterial(doc, scratch.root / "out", options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    for (const BakedOutput& o : r.outputs) CHECK_FALSE(o.folded);
    Image grey = readImage(scratch.root / "out" / "M_specular_color.png");
    const float g = eval::encodeTransfer(eval::TransferFunction{eval::TransferFunction::Kind::Srgb}, 0.25f);
    CHECK(std::abs(grey.at(5, 2, 1) - g) <= 0.6f / 255.0f);
    Image rough = readImage(scratch.root / "out" / "M_specular_roughness.png");
    CHECK(std::abs(rough.at(0, 0, 0) - 0.4f) <= 0.6f / 255.0f);
}

TEST_CASE("bake document: a shader whose nodedef only a non-standard library has is an error, and nothing is written") {
    Scratch scratch;
    LibraryRootOptions roots;
    roots.extraRoots.push_back(fs::path(MXKIT_TEST_DATA).parent_path().parent_path() / "examples/libraries");
    const LibrarySet studio = loadLibraries(roots);
    Document doc = document(std::string(R"(
  <studio_plastic name="SR_plastic" type="surfaceshader">
    <input name="color" type="color3" nodegraph="NG" output="base_color" />
  </studio_plastic>
  <surfacematerial name="M_plastic" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="SR_plastic" />
  </surfacematerial>)") + kMaterial, (scratch.root / "mat.mtlx").string());
    BakeOptions options;
    options.output = scratch.root / "out";
    options.width = options.height = 4;
    BakeResult r = bake::bake(doc, studio, options);
    CHECK(r.status == BakeResult::Status::Failed);
    CHECK(messages(r).find("mat.mtlx:4:3: error: shader 'SR_plastic' uses nodedef 'ND_studio_plastic_surfaceshader' of a "
                           "library that is not standard") != std::string::npos);  // the shader node's line
    CHECK(messages(r).find("XInclude its definitions") != std::string::npos);
    CHECK((!fs::exists(scratch.root / "out") || scratch.files(scratch.root / "out").empty()));
}

TEST_CASE("bake document: a varying integer cannot be baked, and the message says so in English") {
    Scratch scratch;
    Document doc = document(R"(
  <nodegraph name="g">
    <texcoord name="uv" type="vector2" />
    <extract name="u" type="float"><input name="in" type="vector2" nodename="uv" /><input name="index" type="integer" value="0" /></extract>
    <ifgreater name="step" type="integer">
      <input name="value1" type="float" nodename="u" />
      <input name="value2" type="float" value="0.5" />
      <input name="in1" type="integer" value="1" />
      <input name="in2" type="integer" value="2" />
    </ifgreater>
    <output name="out" type="integer" nodename="step" />
  </nodegraph>)", (scratch.root / "int.mtlx").string());
    BakeOptions options;
    options.element = "g/out";
    options.output = scratch.root / "int.png";
    options.width = options.height = 4;
    BakeResult r = bake::bake(doc, standardLibraries(), options);
    CHECK(r.status == BakeResult::Status::Failed);
    CHECK(messages(r).find("'g/out' varies over the surface, but an integer cannot be stored in an image") != std::string::npos);
}

TEST_CASE("bake document: the JSON report lists images with path, size and time, and folded inputs with their value") {
    Scratch scratch;
    Document doc = document(kMaterial, (scratch.root / "mat.mtlx").string());
    BakeResult r = bakeMaterial(doc, scratch.root / "out");
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    ReportContext context{"mat.mtlx", "mxbake test", 1.5, 1};
    nlohmann::json report = nlohmann::json::parse(formatBakeReport(r, context));
    CHECK(report["status"] == "ok");
    CHECK(report["udims"] == "default");
    CHECK(report["baked_document"] == r.document->string());
    REQUIRE(report["images"].size() == 4);
    int images = 0, folded = 0;
    for (const auto& entry : report["images"]) {
        CHECK(entry["material"] == "M");
        if (entry["folded"] == true) {
            ++folded;
            CHECK(entry.contains("value"));
            CHECK_FALSE(entry.contains("path"));
        } else {
            ++images;
            CHECK(fs::exists(entry["path"].get<std::string>()));
            CHECK(entry["width"] == 8);
            CHECK(entry["height"] == 4);
            CHECK(entry["udim"].is_null());
            CHECK(entry["seconds"].get<double>() >= 0.0);
        }
    }
    CHECK(images == 2);
    CHECK(folded == 2);
}

TEST_CASE("bake document: a colour value tagged srgb_texture folds to its working-space value, and the baked input states no other space") {
    Scratch scratch;
    // The document shape that baked 0.5: a tagged value upstream, and a shader input tagged as well.
    Document doc = document(R"(
  <constant name="tagged" type="color3"><input name="value" type="color3" value="0.5, 0.5, 0.5" colorspace="srgb_texture" /></constant>
  <standard_surface name="SR" type="surfaceshader">
    <input name="base_color" type="color3" nodename="tagged" colorspace="srgb_texture" />
  </standard_surface>)" + kMaterialM,
                            (scratch.root / "mat.mtlx").string());
    doc.root.setAttribute("colorspace", "lin_rec709");
    BakeResult r = bakeMaterial(doc, scratch.root / "out");
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    REQUIRE(r.document);
    ReadResult back = readDocumentFromFile(*r.document);
    REQUIRE(back.document);
    CHECK(back.document->root.attribute("colorspace") == "lin_rec709");
    const Element* shader = back.document->root.findChild("SR");
    REQUIRE(shader);
    const Element* base = inputOf(*shader, "base_color");
    REQUIRE(base);
    std::optional<Value> value = parseValue("color3", base->attribute("value")).value;
    REQUIRE(value);
    CHECK(value->floats[0] == doctest::Approx(0.214041).epsilon(1e-4));
    CHECK_FALSE(base->hasAttribute("colorspace"));
}

TEST_CASE("bake document: a colour value the source reads unconverted stays unconverted under the stated working space") {
    Scratch scratch;
    // No colorspace on the root: MaterialX converts nothing, so the tagged value is used as written; the
    // baked document states lin_rec709, under which the tag would convert it.
    Document doc = document(R"(
  <constant name="grey" type="color3"><input name="value" type="color3" value="0.5, 0.5, 0.5" /></constant>
  <standard_surface name="SR" type="surfaceshader" colorspace="srgb_texture">
    <input name="base_color" type="color3" nodename="grey" />
    <input name="specular_color" type="color3" value="0.5, 0.5, 0.5" />
  </standard_surface>)" + kMaterialM,
                            (scratch.root / "mat.mtlx").string());
    BakeResult r = bakeMaterial(doc, scratch.root / "out");
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    REQUIRE(r.document);
    ReadResult back = readDocumentFromFile(*r.document);
    REQUIRE(back.document);
    const Element& root = back.document->root;
    CHECK(root.attribute("colorspace") == "lin_rec709");
    const Element* shader = root.findChild("SR");
    REQUIRE(shader);
    CHECK(shader->attribute("colorspace") == "srgb_texture");
    // Both inputs hold values the source used as they are: each says it is in the working space.
    CHECK(inputOf(*shader, "specular_color")->attribute("colorspace") == "lin_rec709");
    CHECK(inputOf(*shader, "base_color")->attribute("value") == "0.5, 0.5, 0.5");
    CHECK(inputOf(*shader, "base_color")->attribute("colorspace") == "lin_rec709");
}

TEST_CASE("bake document: shader inputs connected through a document output or a nodegraph's first output bake") {
    Scratch scratch;
    Document doc = document(R"(
  <constant name="grey" type="color3"><input name="value" type="color3" value="0.5, 0.5, 0.5" /></constant>
  <output name="greyout" type="color3" nodename="grey" />
  <nodegraph name="NG">
    <texcoord name="uv" type="vector2" />
    <extract name="u" type="float"><input name="in" type="vector2" nodename="uv" /><input name="index" type="integer" value="0" /></extract>
    <output name="rough" type="float" nodename="u" />
  </nodegraph>
  <standard_surface name="SR" type="surfaceshader">
    <input name="base_color" type="color3" output="greyout" />
    <input name="specular_roughness" type="float" nodegraph="NG" />
  </standard_surface>
  <surfacematerial name="M" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="SR" />
  </surfacematerial>)", (scratch.root / "mat.mtlx").string());
    BakeResult r = bakeMaterial(doc, scratch.root / "out");
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    std::vector<std::string> baked;
    for (const BakedOutput& o : r.outputs) baked.push_back(o.input);
    std::sort(baked.begin(), baked.end());
    CHECK(baked == std::vector<std::string>{"base_color", "specular_roughness"});
}

// surfacematerial_with_graph.mtlx of MaterialX's test suite: shaders inside nodegraphs, reached through the
// graphs' outputs.
TEST_CASE("bake document: a shader inside a nodegraph bakes, and the baked material names it at the top level") {
    Scratch scratch;
    Document doc = document(R"(
  <nodegraph name="NG">
    <texcoord name="uv" type="vector2" />
    <extract name="u" type="float"><input name="in" type="vector2" nodename="uv" /><input name="index" type="integer" value="0" /></extract>
    <standard_surface name="SR" type="surfaceshader">
      <input name="specular_roughness" type="float" nodename="u" />
      <input name="base" type="float" value="0.5" />
    </standard_surface>
    <output name="out" type="surfaceshader" nodename="SR" />
  </nodegraph>
  <standard_surface name="SR" type="surfaceshader" />
  <surfacematerial name="M" type="material">
    <input name="surfaceshader" type="surfaceshader" nodegraph="NG" output="out" />
  </surfacematerial>
  <surfacematerial name="M_top" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="SR" />
  </surfacematerial>)", (scratch.root / "mat.mtlx").string());
    Document baked = bakedWithOneImage(doc, scratch.root / "out", "M", "specular_roughness");
    const Element* material = baked.root.findChild("M");
    REQUIRE(material);
    const Element* input = material->findChild("surfaceshader");
    REQUIRE(input);
    CHECK_FALSE(input->hasAttribute("nodegraph"));
    // The nested shader takes another name than the top-level SR, which keeps its own.
    std::string nested(input->attribute("nodename"));
    CHECK(nested != "SR");
    const Element* shader = baked.root.findChild(nested);
    REQUIRE(shader);
    CHECK(shader->findChild("base")->attribute("value") == "0.5");
    CHECK(shader->findChild("specular_roughness")->hasAttribute("nodename"));
    CHECK(baked.root.findChild("M_top")->findChild("surfaceshader")->attribute("nodename") == "SR");
}

TEST_CASE("bake document: a material of the document's own nodedef bakes the shader of its implementation graph") {
    // surfacematerial_definition.mtlx's shape: the material node has no inputs, its nodedef's graph holds a
    // surfacematerial and its shader. The baked document states a surfacematerial of the material's name.
    Scratch scratch;
    Document doc = document(R"(
  <nodedef name="ND_mymaterial" node="mymaterial">
    <output name="out" type="material" />
  </nodedef>
  <nodegraph name="NG_mymaterial" nodedef="ND_mymaterial">
    <texcoord name="uv" type="vector2" />
    <extract name="u" type="float"><input name="in" type="vector2" nodename="uv" /><input name="index" type="integer" value="0" /></extract>
    <standard_surface name="SR" type="surfaceshader">
      <input name="specular_roughness" type="float" nodename="u" />
      <input name="base" type="float" value="0.5" />
    </standard_surface>
    <surfacematerial name="inner" type="material">
      <input name="surfaceshader" type="surfaceshader" nodename="SR" />
    </surfacematerial>
    <output name="out" type="material" nodename="inner" />
  </nodegraph>
  <mymaterial name="M" type="material" />)", (scratch.root / "mat.mtlx").string());
    Document baked = bakedWithOneImage(doc, scratch.root / "out", "M", "specular_roughness");
    const Element* material = baked.root.findChild("M");
    REQUIRE(material);
    CHECK(material->category == "surfacematerial");
    const Element* input = material->findChild("surfaceshader");
    REQUIRE(input);
    const Element* shader = baked.root.findChild(input->attribute("nodename"));
    REQUIRE(shader);
    CHECK(shader->category == "standard_surface");
    CHECK(shader->findChild("base")->attribute("value") == "0.5");
    CHECK(shader->findChild("specular_roughness")->hasAttribute("nodename"));
    CHECK(baked.root.childElements("mymaterial").empty());
    CHECK(baked.root.childElements("nodegraph").empty());
}

TEST_CASE("bake document: a top-level shader's interfacename reads the document's top-level input") {
    // top_level_input.mtlx's shape: the value of the top-level input is the shader's; one connected to a
    // node is baked like any connected input.
    Scratch scratch;
    Document doc = document(R"(
  <input name="tint" type="color3" value="0, 0, 1" />
  <texcoord name="uv" type="vector2" />
  <extract name="u" type="float"><input name="in" type="vector2" nodename="uv" /><input name="index" type="integer" value="0" /></extract>
  <input name="rough" type="float" nodename="u" />
  <standard_surface name="SR" type="surfaceshader">
    <input name="base_color" type="color3" interfacename="tint" />
    <input name="specular_roughness" type="float" interfacename="rough" />
  </standard_surface>)" + kMaterialM, (scratch.root / "mat.mtlx").string());
    Document baked = bakedWithOneImage(doc, scratch.root / "out", "M", "specular_roughness");
    const Element* shader = baked.root.findChild("SR");
    REQUIRE(shader);
    const Element* base = shader->findChild("base_color");
    REQUIRE(base);
    CHECK_FALSE(base->hasAttribute("interfacename"));
    CHECK(base->attribute("value") == "0, 0, 1");
    const Element* rough = shader->findChild("specular_roughness");
    REQUIRE(rough);
    CHECK_FALSE(rough->hasAttribute("interfacename"));
    CHECK(rough->hasAttribute("nodename"));
}

TEST_CASE("bake document: an implementation graph's interfacename reads each material instance, else its nodedef") {
    // tests/data/agreement/material_definition_interface.mtlx: three materials of one nodedef whose graph's
    // shader reads the nodedef's interface. The baked inputs used to be dropped (M_default: the shader's
    // own defaults instead of the nodedef's), and materials with data inputs had no shader at all.
    Scratch scratch;
    LoadResult loaded = loadDocument(fs::path(MXKIT_TEST_DATA) / "agreement" / "material_definition_interface.mtlx", SearchPath{});
    REQUIRE(loaded.document);
    BakeResult r = bakeMaterial(*loaded.document, scratch.root / "out");
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    REQUIRE(r.document);
    // The ramp M_graph's tint is connected to is the one image.
    REQUIRE(r.outputs.size() == 1);
    CHECK(r.outputs[0].material == "M_graph");
    CHECK(r.outputs[0].input == "base_color");
    ReadResult read = readDocumentFromFile(*r.document);
    REQUIRE(read.document);
    const Element& root = read.document->root;
    auto shaderOf = [&](const std::string& material) -> const Element& {
        const Element* m = root.findChild(material);
        REQUIRE(m);
        CHECK(m->category == "surfacematerial");
        const Element* shader = root.findChild(m->findChild("surfaceshader")->attribute("nodename"));
        REQUIRE(shader);
        return *shader;
    };
    const Element& byDefault = shaderOf("M_default");
    const Element& byValue = shaderOf("M_value");
    const Element& byGraph = shaderOf("M_graph");
    CHECK(&byDefault != &byValue);
    CHECK(&byValue != &byGraph);
    CHECK(byDefault.findChild("base_color")->attribute("value") == "0.2, 0.4, 0.6");
    CHECK(byDefault.findChild("specular_roughness")->attribute("value") == "0.3");
    CHECK(byValue.findChild("base_color")->attribute("value") == "0.5, 0.25, 0.125");
    CHECK(byValue.findChild("specular_roughness")->attribute("value") == "0.3");
    CHECK(byGraph.findChild("base_color")->hasAttribute("nodename"));
    CHECK(byGraph.findChild("specular_roughness")->attribute("value") == "0.7");
    for (const Element* s : {&byDefault, &byValue, &byGraph}) {
        CHECK_FALSE(s->findChild("base_color")->hasAttribute("interfacename"));
        CHECK(s->findChild("metalness")->attribute("value") == "0.25");
    }
    CHECK(root.childElements("tinted_material").empty());
    CHECK(root.childElements("nodegraph").empty());
}
