// A material bake read back: the baked document's image nodes, evaluated at texel centres, give the values
// the original graphs give there. Float EXR holds them exactly (linear filtering at a texel centre returns
// the texel); 8-bit sRGB PNG within one code value after decoding to the working space.
#include "bake_harness.h"

#include <algorithm>
#include <cmath>

#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/lint/linter.h"
#include "mxkit/semantics/resolution.h"
#include "mxkit/resolve/loader.h"

using namespace mxkit;
using namespace mxkit::bake;
using namespace bakeharness;

namespace {

// Inputs of several types, all in [0, 1] so an 8-bit bake can hold them: a colour from noise, a float
// from sin of the position, a vector3 of the texture coordinate, and one uniform input that folds.
const char* kMaterial = R"(
  <nodegraph name="NG">
    <position name="pos" type="vector3" />
    <multiply name="scaled" type="vector3"><input name="in1" type="vector3" nodename="pos" /><input name="in2" type="float" value="4.0" /></multiply>
    <fractal3d name="noise" type="float"><input name="position" type="vector3" nodename="scaled" /><input name="octaves" type="integer" value="3" /></fractal3d>
    <mix name="col" type="color3">
      <input name="bg" type="color3" value="0.1, 0.3, 0.05" /><input name="fg" type="color3" value="0.8, 0.7, 0.75" />
      <input name="mix" type="float" nodename="noise" />
    </mix>
    <clamp name="col01" type="color3"><input name="in" type="color3" nodename="col" /></clamp>
    <extract name="x" type="float"><input name="in" type="vector3" nodename="scaled" /><input name="index" type="integer" value="0" /></extract>
    <sin name="wave" type="float"><input name="in" type="float" nodename="x" /></sin>
    <multiply name="half_wave" type="float"><input name="in1" type="float" nodename="wave" /><input name="in2" type="float" value="0.5" /></multiply>
    <add name="rough" type="float"><input name="in1" type="float" nodename="half_wave" /><input name="in2" type="float" value="0.5" /></add>
    <texcoord name="uv" type="vector2" />
    <convert name="uv3" type="vector3"><input name="in" type="vector2" nodename="uv" /></convert>
    <constant name="tint" type="color3"><input name="value" type="color3" value="0.5, 0.25, 0.125" /></constant>
    <output name="base_color" type="color3" nodename="col01" />
    <output name="specular_roughness" type="float" nodename="rough" />
    <output name="tangent" type="vector3" nodename="uv3" />
    <output name="specular_color" type="color3" nodename="tint" />
  </nodegraph>
  <standard_surface name="SR" type="surfaceshader">
    <input name="base_color" type="color3" nodegraph="NG" output="base_color" />
    <input name="specular_roughness" type="float" nodegraph="NG" output="specular_roughness" />
    <input name="tangent" type="vector3" nodegraph="NG" output="tangent" />
    <input name="specular_color" type="color3" nodegraph="NG" output="specular_color" />
  </standard_surface>
  <surfacematerial name="M" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="SR" />
  </surfacematerial>
)";

constexpr int kWidth = 12, kHeight = 7;

eval::Program compileOrFail(const Document& doc, const std::string& element, const LibrarySet& libraries) {
    eval::LibraryLookup lookup(doc, libraries);
    eval::CompileResult r = eval::compile(doc, element, "", lookup);
    std::string why;
    for (const Diagnostic& d : r.diagnostics) why += formatDiagnostic(d) + "\n";
    REQUIRE_MESSAGE(r.program, element << ": " << why);
    return std::move(*r.program);
}

// The largest difference, over every texel centre and component, between `baked` and `original`.
float largestDifference(const eval::Program& baked, const eval::Program& original) {
    float worst = 0.0f;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            eval::EvalPoint p = texelCentre(x, y, kWidth, kHeight);
            std::vector<float> a = eval::evaluateAt(baked, p).at(0), b = eval::evaluateAt(original, p).at(0);
            REQUIRE(a.size() == b.size());
            for (std::size_t c = 0; c < a.size(); ++c) worst = std::max(worst, std::fabs(a[c] - b[c]));
        }
    return worst;
}

// Bakes the materials of `source` into `folder` at kWidth x kHeight and reads the baked document back from
// its file.
Document bakeAndReadBack(const Document& source, const fs::path& folder, BakeOptions options) {
    options.output = folder;
    options.width = kWidth;
    options.height = kHeight;
    options.threads = 1;
    BakeResult r = bake::bake(source, standardLibraries(), options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    REQUIRE(r.document);
    ReadResult read = readDocumentFromFile(*r.document);
    REQUIRE(read.document);
    return std::move(*read.document);
}

// Bakes kMaterial with `options`, reads the baked document back from its file and checks every image input
// against the source graph within `tolerance`; returns how many inputs were images.
int checkRoundTrip(BakeOptions options, float tolerance) {
    Scratch scratch;
    Document source = document(kMaterial, (scratch.root / "mat.mtlx").string());
    const Document baked = bakeAndReadBack(source, scratch.root / "out", options);
    const Element* shader = nullptr;
    for (const Element& e : baked.root.children)
        if (e.category == "standard_surface") shader = &e;
    REQUIRE(shader);

    int images = 0;
    for (const Element* in : shader->childElements("input")) {
        const std::string input(in->name());
        const eval::Program original = compileOrFail(source, "NG/" + input, standardLibraries());
        if (std::string_view image = in->attribute("nodename"); !image.empty()) {
            ++images;
            const eval::Program readBack = compileOrFail(baked, std::string(image), standardLibraries());
            const float worst = largestDifference(readBack, original);
            INFO(input << ": largest difference " << worst);
            CHECK(worst <= tolerance);
        } else {
            // Folded: the constant is the graph's value.
            INFO(input);
            REQUIRE(input == "specular_color");
            std::vector<float> expected = eval::evaluateAt(original, {}).at(0);
            CHECK(expected == std::vector<float>{0.5f, 0.25f, 0.125f});
            CHECK(in->attribute("value") == "0.5, 0.25, 0.125");
        }
    }
    return images;
}

}  // namespace

TEST_CASE("bake round trip: a float EXR bake re-evaluates to the original values at texel centres") {
    BakeOptions options;
    options.format = ImageFormat::Exr;
    options.depth = BitDepth::Float;
    CHECK(checkRoundTrip(options, 1e-5f) == 3);
}

TEST_CASE("bake round trip: an 8-bit sRGB PNG bake re-evaluates within one code value") {
    BakeOptions options;
    options.format = ImageFormat::Png;
    options.depth = BitDepth::Uint8;
    // Rounding to 8 bits is off by at most half a code value in the encoded space. Decoding sRGB stretches
    // that by its slope, 2.4/1.055 * ((s + 0.055)/1.055)^1.4, which stays under 2 up to linear 0.8 (the
    // brightest colour of kMaterial): within 1/255 after decoding. Data (the float and vector3) is not
    // encoded: half a code value.
    CHECK(checkRoundTrip(options, 1.0f / 255.0f) == 3);
}

namespace {

fs::path dataFile(const std::string& name) { return fs::path(MXKIT_TEST_DATA) / "bake" / name; }

Document readFixture(const std::string& name) {
    ReadResult read = readDocumentFromFile(dataFile(name));
    REQUIRE(read.document);
    return std::move(*read.document);
}

}  // namespace

TEST_CASE("bake round trip: a shader of the document's own bakes, and the baked document carries what it needs") {
    Scratch scratch;
    const Document source = readFixture("custom_shader.mtlx");
    BakeOptions options;
    options.format = ImageFormat::Exr;
    options.depth = BitDepth::Float;
    const Document baked = bakeAndReadBack(source, scratch.root / "out", options);
    // The shader's nodedef and graph, and the helper node its graph uses; not what nothing uses, nor the
    // pattern graph that was baked.
    for (const char* name : {"ND_fixture_surface", "NG_fixture_surface", "ND_fixture_boost_color3", "NG_fixture_boost_color3"})
        CHECK_MESSAGE(baked.root.findChild(name), name);
    for (const char* name : {"ND_fixture_unused_float", "NG_fixture_unused_float", "NG_pattern"})
        CHECK_MESSAGE(!baked.root.findChild(name), name);
    // The baked document resolves its shader on its own, against the standard libraries only.
    const Element* shader = baked.root.findChild("SR_fixture");
    REQUIRE(shader);
    std::string why;
    DocumentDefinitions definitions(baked, standardLibraries());
    DocumentDefinitions::Found found = definitions.nodedefFor(*shader, why);
    REQUIRE_MESSAGE(found, why);
    CHECK(found.set == &definitions.own());
    CHECK(definitions.implementationFor(found.nodedef->name, ""));
    // The nodedef's filename default and the shader's filename value name the same file from the baked
    // document's folder.
    for (const Element* label : {baked.root.findChild("ND_fixture_surface")->findChild("label"), shader->findChild("label")}) {
        REQUIRE(label);
        const std::string value(label->attribute("value"));
        CHECK(fs::path(value).is_relative());
        std::error_code ec;
        CHECK_MESSAGE(fs::equivalent(scratch.root / "out" / value, dataFile("textures/label.png"), ec), value);
    }

    int images = 0;
    for (const Element* in : shader->childElements("input")) {
        const std::string input(in->name());
        if (input == "coat") CHECK(in->attribute("value") == "0.25");
        if (input == "coat" || input == "label") continue;
        REQUIRE_MESSAGE(in->hasAttribute("nodename"), input);
        ++images;
        const eval::Program original = compileOrFail(source, "NG_pattern/" + input, standardLibraries());
        const eval::Program readBack = compileOrFail(baked, std::string(in->attribute("nodename")), standardLibraries());
        const float worst = largestDifference(readBack, original);
        INFO(input << ": largest difference " << worst);
        CHECK(worst <= 1e-5f);
    }
    CHECK(images == 2);
}

TEST_CASE("bake round trip: one output of a multi-output node, named by elementOutput") {
    Scratch scratch;
    const Document source = readFixture("multioutput.mtlx");
    BakeOptions options;
    options.element = "parts";
    options.output = scratch.root / "y.exr";
    options.width = kWidth;
    options.height = kHeight;
    options.threads = 1;
    options.depth = BitDepth::Float;

    BakeResult all = bake::bake(source, standardLibraries(), options);
    CHECK(all.status == BakeResult::Status::Failed);
    CHECK(messages(all).find("'parts' has 3 outputs (outx, outy, outz); name one: --node-output outx") != std::string::npos);

    options.elementOutput = "outy";
    BakeResult r = bake::bake(source, standardLibraries(), options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    const Image image = readImage(options.output);
    REQUIRE(image.channels == 1);
    eval::LibraryLookup lookup(source, standardLibraries());
    eval::CompileResult compiled = eval::compile(source, "parts", "outy", lookup);
    REQUIRE(compiled.program);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            eval::EvalPoint p = texelCentre(x, y, kWidth, kHeight);
            CHECK(image.at(x, y, 0) == doctest::Approx(eval::evaluateAt(*compiled.program, p).at(0).at(0)).epsilon(1e-6));
        }
}

TEST_CASE("bake round trip: a derivative node equals evaluation at the bake's resolution, not at another") {
    Scratch scratch;
    const Document source = readFixture("heighttonormal.mtlx");
    constexpr int kSide = 8;
    BakeOptions options;
    options.element = "NG_bumps/out";
    options.output = scratch.root / "normal.exr";
    options.width = options.height = kSide;
    options.threads = 1;
    options.depth = BitDepth::Float;
    BakeResult r = bake::bake(source, standardLibraries(), options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    const Image image = readImage(options.output);
    REQUIRE(image.channels == 3);
    const eval::Program program = compileOrFail(source, "NG_bumps/out", standardLibraries());

    float atBakeResolution = 0.0f, atDefault = 0.0f;
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
            eval::EvalPoint p = texelCentre(x, y, kSide, kSide);
            const std::vector<float> fine = eval::evaluateAt(program, p).at(0);  // 1024, the default
            p.resolution = {kSide, kSide};
            const std::vector<float> coarse = eval::evaluateAt(program, p).at(0);
            for (int c = 0; c < 3; ++c) {
                atBakeResolution = std::max(atBakeResolution, std::fabs(image.at(x, y, c) - coarse[c]));
                atDefault = std::max(atDefault, std::fabs(image.at(x, y, c) - fine[c]));
            }
        }
    CHECK(atBakeResolution <= 1e-5f);
    CHECK(atDefault > 1e-2f);  // the step matters: the test would pass by accident otherwise
}

TEST_CASE("bake round trip: definitions a document XIncludes from a core library are not carried") {
    Scratch scratch;
    SearchPath searchPath;
    for (const fs::path& root : standardLibraries().roots()) searchPath.addLibraryRoot(root);
    // The custom shader's graph uses stdlib's multiply, which the document now holds a copy of.
    ReadResult read = readDocumentFromString(
        "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
        "  <xi:include href=\"stdlib/stdlib_defs.mtlx\" />\n  <xi:include href=\"" +
            dataFile("custom_shader.mtlx").generic_string() + "\" />\n</materialx>\n",
        (scratch.root / "core.mtlx").string());
    REQUIRE(read.document);
    LoadResult loaded = expandIncludes(std::move(*read.document), searchPath);
    REQUIRE_FALSE(hasErrors(loaded.diagnostics));
    REQUIRE(loaded.document->root.findChild("ND_multiply_color3FA"));
    BakeOptions options;
    options.searchPath = &searchPath;
    const Document baked = bakeAndReadBack(*loaded.document, scratch.root / "out", options);
    CHECK(baked.root.findChild("ND_fixture_surface"));
    CHECK(baked.root.findChild("NG_fixture_boost_color3"));
    CHECK_FALSE(baked.root.findChild("ND_multiply_color3FA"));
}

namespace {

// Material M of the standard_surface 'ss' inside nodegraph G, with G's interface and ss's inputs.
std::string graphShader(const std::string& interface, const std::string& inputs) {
    return R"(
  <nodegraph name="G">)" + interface + R"(
    <standard_surface name="ss" type="surfaceshader">)" + inputs + R"(
    </standard_surface>
    <output name="out" type="surfaceshader" nodename="ss" />
  </nodegraph>
  <surfacematerial name="M" type="material">
    <input name="surfaceshader" type="surfaceshader" nodegraph="G" output="out" />
  </surfacematerial>
)";
}

}  // namespace

// A shader inside a nodegraph whose inputs read the graph's interface: at the baked document's top level
// there is no interface, so each input takes what the interface input holds (its value, or the bake of what
// it is connected to), or goes when it holds nothing. The baked document lints clean and evaluates as the
// source does.
TEST_CASE("bake round trip: a nodegraph shader's interface inputs become their values and bakes") {
    Scratch scratch;
    Document source = document(R"(
  <texcoord name="uv" type="vector2" />
  <extract name="u" type="float"><input name="in" type="vector2" nodename="uv" /><input name="index" type="integer" value="0" /></extract>
)" + graphShader(R"(
    <input name="col" type="color3" value="0.2, 0.4, 0.6" />
    <input name="rough" type="float" nodename="u" />
    <input name="metal" type="float" />)", R"(
      <input name="base_color" type="color3" interfacename="col" />
      <input name="specular_roughness" type="float" interfacename="rough" />
      <input name="metalness" type="float" interfacename="metal" />)"),
                               (scratch.root / "ng.mtlx").string());
    source.root.setAttribute("colorspace", "lin_rec709");
    BakeOptions options;
    options.format = ImageFormat::Exr;
    options.depth = BitDepth::Float;
    const Document baked = bakeAndReadBack(source, scratch.root / "out", options);

    const Element* shader = baked.root.findChild("ss");
    REQUIRE(shader);
    const Element* base = shader->findChild("base_color");
    REQUIRE(base);
    CHECK_FALSE(base->hasAttribute("interfacename"));
    CHECK(base->attribute("value") == "0.2, 0.4, 0.6");
    CHECK_FALSE(base->hasAttribute("colorspace"));  // the working space, as in the source
    CHECK_FALSE(shader->findChild("metalness"));    // nothing there: the nodedef default applies, as before
    const Element* rough = shader->findChild("specular_roughness");
    REQUIRE(rough);
    CHECK_FALSE(rough->hasAttribute("interfacename"));
    REQUIRE(rough->hasAttribute("nodename"));
    const eval::Program readBack = compileOrFail(baked, std::string(rough->attribute("nodename")), standardLibraries());
    CHECK(largestDifference(readBack, compileOrFail(source, "u", standardLibraries())) <= 1e-5f);

    lint::LintOptions lintOptions;
    lintOptions.useConfig = false;
    lintOptions.environmentSearchPath = false;
    lint::Linter linter(lintOptions);
    lint::FileLint result = linter.lintFile(baked.path());
    REQUIRE_FALSE(result.fatal);
    for (const lint::Finding& f : result.findings) {
        INFO(formatDiagnostic(f.diagnostic));
        CHECK(f.diagnostic.severity != Severity::Error);
    }
}

TEST_CASE("bake round trip: a nodegraph shader input reading an interface input with only a defaultgeomprop is an error") {
    Scratch scratch;
    Document source = document(graphShader(R"(
    <input name="n" type="vector3" defaultgeomprop="Nworld" />)", R"(
      <input name="normal" type="vector3" interfacename="n" />)"),
                               (scratch.root / "ng.mtlx").string());
    BakeOptions options;
    options.output = scratch.root / "out";
    options.width = kWidth;
    options.height = kHeight;
    BakeResult r = bake::bake(source, standardLibraries(), options);
    CHECK(r.status == BakeResult::Status::Failed);
    CHECK(messages(r).find("input 'normal' reads interface input 'n' of nodegraph 'G', which has only a defaultgeomprop") != std::string::npos);
    CHECK_FALSE(r.document);
    CHECK_FALSE(fs::exists(scratch.root / "out" / "ng_baked.mtlx"));
}

namespace {

// A world-space normal leaning with the position of the bake quad, and a colour read by two inputs.
const char* kNormalMaterial = R"(
  <nodegraph name="NG">
    <position name="pos" type="vector3" />
    <multiply name="lean" type="vector3"><input name="in1" type="vector3" nodename="pos" /><input name="in2" type="vector3" value="0.6, -0.4, 0" /></multiply>
    <add name="tilted" type="vector3"><input name="in1" type="vector3" nodename="lean" /><input name="in2" type="vector3" value="0, 0, 1" /></add>
    <normalize name="n" type="vector3"><input name="in" type="vector3" nodename="tilted" /></normalize>
    <texcoord name="uv" type="vector2" />
    <extract name="u" type="float"><input name="in" type="vector2" nodename="uv" /><input name="index" type="integer" value="0" /></extract>
    <combine3 name="col" type="color3"><input name="in1" type="float" nodename="u" /><input name="in2" type="float" value="0.5" /><input name="in3" type="float" nodename="u" /></combine3>
    <output name="normal" type="vector3" nodename="n" />
    <output name="color" type="color3" nodename="col" />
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

const Element& shaderIn(const Document& doc) {
    const Element* shader = doc.root.findChild("SR");
    REQUIRE(shader);
    return *shader;
}

}  // namespace

TEST_CASE("bake round trip: a normal input bakes to an encoded tangent-space map that a normalmap node decodes") {
    for (BitDepth depth : {BitDepth::Uint8, BitDepth::Float}) {
        Scratch scratch;
        Document source = document(kNormalMaterial, (scratch.root / "mat.mtlx").string());
        BakeOptions options;
        options.format = depth == BitDepth::Uint8 ? ImageFormat::Png : ImageFormat::Exr;
        options.depth = depth;
        const Document baked = bakeAndReadBack(source, scratch.root / "out", options);
        const Element* normal = shaderIn(baked).findChild("normal");
        REQUIRE(normal);
        const Element* decode = baked.root.findChild(normal->attribute("nodename"));
        REQUIRE(decode);
        CHECK(decode->category == "normalmap");
        const Element* image = baked.root.findChild(decode->findChild("in")->attribute("nodename"));
        REQUIRE(image);
        CHECK(image->category == "image");
        CHECK_FALSE(image->findChild("file")->hasAttribute("colorspace"));  // data, not colour

        // Encoded: 0.5 n + 0.5, so the leaning normal's negative components fit an unsigned image.
        const Image pixels = readImage(scratch.root / "out" / (std::string("M_normal.") + (depth == BitDepth::Uint8 ? "png" : "exr")));
        const eval::Program original = compileOrFail(source, "NG/normal", standardLibraries());
        const std::vector<float> corner = eval::evaluateAt(original, texelCentre(0, kHeight - 1, kWidth, kHeight)).at(0);
        CHECK(corner[0] < -0.1f);
        CHECK(pixels.at(0, kHeight - 1, 0) == doctest::Approx(0.5f * corner[0] + 0.5f).epsilon(depth == BitDepth::Float ? 1e-6 : 0.01));

        // Decoded on the bake quad (tangent +X, bitangent +Y, normal +Z), the map gives the original normal.
        const eval::Program readBack = compileOrFail(baked, std::string(decode->name()), standardLibraries());
        const float worst = largestDifference(readBack, original);
        INFO("largest difference " << worst);
        CHECK(worst <= (depth == BitDepth::Float ? 1e-5f : 2.5f / 255.0f));
    }
}

TEST_CASE("bake round trip: inputs connected to one output share one image and one image node") {
    Scratch scratch;
    Document source = document(kNormalMaterial, (scratch.root / "mat.mtlx").string());
    BakeOptions options;
    options.output = scratch.root / "out";
    options.width = kWidth;
    options.height = kHeight;
    options.threads = 1;
    BakeResult r = bake::bake(source, standardLibraries(), options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    CHECK(scratch.files(scratch.root / "out") == std::vector<std::string>{"M_base_color.png", "M_normal.png", "mat_baked.mtlx"});
    int images = 0;
    for (const BakedOutput& o : r.outputs) images += o.folded ? 0 : 1;
    CHECK(images == 2);
    ReadResult back = readDocumentFromFile(*r.document);
    REQUIRE(back.document);
    const Element& shader = shaderIn(*back.document);
    CHECK(shader.findChild("subsurface_color")->attribute("nodename") == shader.findChild("base_color")->attribute("nodename"));
    CHECK(back.document->root.findChild(shader.findChild("base_color")->attribute("nodename"))->category == "image");
}

TEST_CASE("bake round trip: a value an 8-bit image cannot hold is refused with a message, not clipped") {
    Scratch scratch;
    // The position of the quad runs over [-1, 1]: half of it is negative.
    Document source = document(R"(
  <nodegraph name="g">
    <position name="p" type="vector3" />
    <output name="out" type="vector3" nodename="p" />
  </nodegraph>)");
    BakeOptions options;
    options.element = "g/out";
    options.output = scratch.root / "p.png";
    options.width = options.height = 4;
    options.threads = 1;
    BakeResult r = bake::bake(source, standardLibraries(), options);
    CHECK(r.status == BakeResult::Status::Failed);
    INFO(messages(r));
    CHECK(messages(r).find("bake/range") != std::string::npos);
    CHECK(messages(r).find("texel (0, 0) channel 0 is -0.75, which 8-bit pixels cannot hold") != std::string::npos);
    CHECK(scratch.files(scratch.root).empty());
    // Float holds it.
    options.output = scratch.root / "p.exr";
    CHECK(bake::bake(source, standardLibraries(), options).status == BakeResult::Status::Ok);
}
