// A material bake read back: the baked document's image nodes, evaluated at texel centres, give the values
// the original graphs give there. Float EXR holds them exactly (linear filtering at a texel centre returns
// the texel); 8-bit sRGB PNG within one code value after decoding to the working space.
#include "bake_harness.h"

#include <algorithm>
#include <cmath>

#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"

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
            eval::EvalPoint p;
            p.uv = {(static_cast<float>(x) + 0.5f) / kWidth, 1.0f - (static_cast<float>(y) + 0.5f) / kHeight};
            std::vector<float> a = eval::evaluateAt(baked, p).at(0), b = eval::evaluateAt(original, p).at(0);
            REQUIRE(a.size() == b.size());
            for (std::size_t c = 0; c < a.size(); ++c) worst = std::max(worst, std::fabs(a[c] - b[c]));
        }
    return worst;
}

// Bakes kMaterial with `options`, reads the baked document back from its file and checks every image input
// against the source graph within `tolerance`; returns how many inputs were images.
int checkRoundTrip(BakeOptions options, float tolerance) {
    Scratch scratch;
    Document source = document(kMaterial, (scratch.root / "mat.mtlx").string());
    options.output = scratch.root / "out";
    options.width = kWidth;
    options.height = kHeight;
    options.threads = 1;
    BakeResult r = bake::bake(source, standardLibraries(), options);
    REQUIRE_MESSAGE(r.status == BakeResult::Status::Ok, messages(r));
    REQUIRE(r.document);

    ReadResult read = readDocumentFromFile(*r.document);
    REQUIRE(read.document);
    const Document& baked = *read.document;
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
