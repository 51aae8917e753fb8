// Document shapes the evaluator's compiler once failed on (issue 14): a nodedef that inherits its inputs, a
// port naming another nodegraph's output by nodename, a string or filename passed on by a dot or a
// constant, and unqualified names inside a namespace.
#include <doctest/doctest.h>

#include <cmath>

#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/io/reader.h"
#include "mxkit/semantics/resolution.h"

#include "flatten_helpers.h"

using namespace mxkit;

namespace {

Document parse(const std::string& body) {
    ReadResult r = readDocumentFromString(flattentest::mtlx(body), "compiler_documents.mtlx");
    REQUIRE(r.document);
    return std::move(*r.document);
}

std::vector<std::vector<float>> evaluate(const Document& doc, const std::string& path) {
    return flattentest::evaluate(doc, path, flattentest::embedded(), {0.25f, 0.75f});
}

// The first error compiling `path`, or "" when it compiles.
std::string compileError(const Document& doc, const std::string& path) {
    eval::LibraryLookup lookup(doc, flattentest::embedded());
    eval::CompileResult compiled = eval::compile(doc, path, "", lookup);
    for (const Diagnostic& d : compiled.diagnostics)
        if (d.severity == Severity::Error) return d.code + ": " + d.message;
    REQUIRE(compiled.program);
    return {};
}

}  // namespace

TEST_CASE("compiler: a nodedef's inherited inputs are its interface, and their defaults apply") {
    // ND_scaled_v2 declares only `gain`, with a default of its own; `in` and `bias`, with their defaults,
    // come from ND_scaled_v1. Its graph reads all three.
    Document doc = parse(R"(
  <nodedef name="ND_scaled_v1" node="scaled" version="1.0">
    <input name="in" type="float" value="2"/>
    <input name="gain" type="float" value="10"/>
    <input name="bias" type="float" value="0.5"/>
    <output name="out" type="float"/>
  </nodedef>
  <nodedef name="ND_scaled_v2" node="scaled" version="2.0" isdefaultversion="true" inherit="ND_scaled_v1">
    <input name="gain" type="float" value="3"/>
    <output name="out" type="float"/>
  </nodedef>
  <nodegraph name="NG_scaled_v2" nodedef="ND_scaled_v2">
    <multiply name="m" type="float">
      <input name="in1" type="float" interfacename="in"/>
      <input name="in2" type="float" interfacename="gain"/>
    </multiply>
    <add name="a" type="float">
      <input name="in1" type="float" nodename="m"/>
      <input name="in2" type="float" interfacename="bias"/>
    </add>
    <output name="out" type="float" nodename="a"/>
  </nodegraph>
  <nodedef name="ND_plus5_float" node="plus5" inherit="ND_add_float">
    <input name="in2" type="float" value="5"/>
    <output name="out" type="float"/>
  </nodedef>
  <nodegraph name="NG_plus5_float" nodedef="ND_plus5_float">
    <add name="a" type="float">
      <input name="in1" type="float" interfacename="in1"/>
      <input name="in2" type="float" interfacename="in2"/>
    </add>
    <output name="out" type="float" nodename="a"/>
  </nodegraph>
  <plus5 name="library_base" type="float" nodedef="ND_plus5_float"><input name="in1" type="float" value="2"/></plus5>
  <scaled name="defaults" type="float" nodedef="ND_scaled_v2"/>
  <scaled name="set" type="float" nodedef="ND_scaled_v2">
    <input name="in" type="float" value="4"/>
    <input name="bias" type="float" value="1"/>
  </scaled>
)");
    CHECK(evaluate(doc, "defaults") == std::vector<std::vector<float>>{{2.0f * 3.0f + 0.5f}});
    CHECK(evaluate(doc, "set") == std::vector<std::vector<float>>{{4.0f * 3.0f + 1.0f}});
    // A document's nodedef inheriting a library's (stdlib's ND_add_float) takes its inputs from there.
    CHECK(evaluate(doc, "library_base") == std::vector<std::vector<float>>{{7.0f}});
    // The inherited inputs in the base's order, the nodedef's own `gain` in place of the base's.
    eval::LibraryLookup lookup(doc, flattentest::embedded());
    const Element* nodedef = lookup.findNodeDef("ND_scaled_v2");
    REQUIRE(nodedef);
    std::vector<std::string> names;
    for (const Element* input : lookup.inputsOf(*nodedef)) names.emplace_back(input->name());
    CHECK(names == std::vector<std::string>{"in", "gain", "bias"});
    CHECK(lookup.inputsOf(*nodedef)[1]->attribute("value") == "3");
}

TEST_CASE("compiler: a document's nodedef inheriting a library's resolves by category, with the base's outputs") {
    // ND_offset_float declares no output and only in2's default: `out` and in1 are stdlib's ND_add_float's.
    // The node sets in1, which only the base declares, and names no nodedef.
    Document doc = parse(R"(
  <nodedef name="ND_offset_float" node="offset" inherit="ND_add_float">
    <input name="in2" type="float" value="5"/>
  </nodedef>
  <nodegraph name="NG_offset_float" nodedef="ND_offset_float">
    <add name="a" type="float">
      <input name="in1" type="float" interfacename="in1"/>
      <input name="in2" type="float" interfacename="in2"/>
    </add>
    <output name="out" type="float" nodename="a"/>
  </nodegraph>
  <offset name="by_category" type="float"><input name="in1" type="float" value="2"/></offset>
)");
    DocumentDefinitions definitions(doc, flattentest::embedded());
    const Element* node = doc.root.findChild("by_category");
    REQUIRE(node);
    NodeDefResolution r = definitions.resolve(*node);
    REQUIRE(r.nodedef);
    CHECK(r.nodedef->name == "ND_offset_float");
    std::vector<std::string> outputs;
    for (const PortDef& o : definitions.allOutputs(*r.nodedef)) outputs.push_back(o.name);
    CHECK(outputs == std::vector<std::string>{"out"});
    CHECK(evaluate(doc, "by_category") == std::vector<std::vector<float>>{{7.0f}});
}

TEST_CASE("compiler: nodename naming a top-level nodegraph reads its output, each graph compiled once") {
    // As TestSuite/stdlib/nodegraphs/cascade_nodegraphs.mtlx writes it: a top-level output and a graph's
    // interface inputs connected to other nodegraphs' outputs.
    Document doc = parse(R"(
  <nodegraph name="up2">
    <constant name="c" type="float"><input name="value" type="float" value="0.25"/></constant>
    <output name="o" type="float" nodename="c"/>
  </nodegraph>
  <nodegraph name="up1">
    <input name="from2" type="float" nodegraph="up2" output="o"/>
    <multiply name="m" type="float">
      <input name="in1" type="float" interfacename="from2"/>
      <input name="in2" type="float" value="4"/>
    </multiply>
    <add name="a" type="float">
      <input name="in1" type="float" interfacename="from2"/>
      <input name="in2" type="float" value="1"/>
    </add>
    <output name="o1" type="float" nodename="m"/>
    <output name="o2" type="float" nodename="a"/>
  </nodegraph>
  <output name="top1" type="float" nodename="up1" output="o1"/>
  <output name="top2" type="float" nodename="up1" output="o2"/>
  <output name="first" type="float" nodename="up1"/>
  <output name="nosuch" type="float" nodename="up3" output="o1"/>
)");
    CHECK(evaluate(doc, "top1") == std::vector<std::vector<float>>{{1.0f}});
    CHECK(evaluate(doc, "top2") == std::vector<std::vector<float>>{{1.25f}});
    CHECK(evaluate(doc, "first") == std::vector<std::vector<float>>{{1.0f}});
    CHECK(compileError(doc, "nosuch").find("eval/connection") == 0);
}

TEST_CASE("compiler: a string or filename from a dot or a constant is folded into the input it feeds") {
    // As TestSuite/stdlib/organization/organization.mtlx writes it: a <dot type="filename"> feeding an
    // image's file. The dot's filename is located, and tagged with its colour space, as the image's own
    // input value would be.
    const std::string wood = (std::filesystem::path(MXKIT_TEST_DATA) / "bake/textures/label.png").generic_string();
    std::string body = R"(
  <image name="direct" type="color3">
    <input name="file" type="filename" value="WOOD"/>
    <input name="default" type="color3" value="-1, -1, -1"/>
  </image>
  <image name="viadot" type="color3">
    <input name="file" type="filename" nodename="twice"/>
    <input name="default" type="color3" value="-1, -1, -1"/>
  </image>
  <dot name="once" type="filename"><input name="in" type="filename" nodename="named"/></dot>
  <dot name="twice" type="filename"><input name="in" type="filename" nodename="once"/></dot>
  <constant name="named" type="filename"><input name="value" type="filename" value="WOOD"/></constant>
  <image name="direct_srgb" type="color3">
    <input name="file" type="filename" value="WOOD" colorspace="srgb_texture"/>
  </image>
  <image name="viadot_srgb" type="color3"><input name="file" type="filename" nodename="tagged"/></image>
  <dot name="tagged" type="filename"><input name="in" type="filename" value="WOOD" colorspace="srgb_texture"/></dot>
  <image name="missing" type="float">
    <input name="file" type="filename" nodename="lost"/>
    <input name="default" type="float" value="0.75"/>
  </image>
  <dot name="lost" type="filename"><input name="in" type="filename" value="no_such_image.png"/></dot>
  <image name="bad" type="float"><input name="file" type="filename" nodename="number"/></image>
  <dot name="number" type="filename"><input name="in" type="filename" nodename="k"/></dot>
  <constant name="k" type="float"><input name="value" type="float" value="1"/></constant>
  <output name="text" type="filename" nodename="once"/>
)";
    for (std::size_t at; (at = body.find("WOOD")) != std::string::npos;) body.replace(at, 4, wood);
    Document doc = parse(body);
    doc.root.setAttribute("colorspace", "lin_rec709");
    const std::vector<std::vector<float>> direct = evaluate(doc, "direct");
    CHECK(direct.at(0).at(0) >= 0.0f);  // the image, not its default
    CHECK(evaluate(doc, "viadot") == direct);
    CHECK(evaluate(doc, "viadot_srgb") == evaluate(doc, "direct_srgb"));
    CHECK(evaluate(doc, "direct_srgb") != direct);

    eval::LibraryLookup lookup(doc, flattentest::embedded());
    eval::CompileResult compiled = eval::compile(doc, "missing", "", lookup);
    REQUIRE(compiled.program);
    bool warned = false;
    for (const Diagnostic& d : compiled.diagnostics)
        warned = warned || (d.code == "eval/missing-texture" && d.message.find("no_such_image.png") != std::string::npos);
    CHECK(warned);
    CHECK(eval::evaluateAt(*compiled.program, {}) == std::vector<std::vector<float>>{{0.75f}});
    // Text has no value per point: as an output of its own it is an error, as is a number passed as a filename.
    CHECK(compileError(doc, "text").find("eval/not-data") == 0);
    CHECK(compileError(doc, "bad").find("eval/type") == 0);
}

TEST_CASE("resolveNodeDef: inside a namespace the qualified name is tried first, then the name as written") {
    Document doc = parse(R"(
  <nodedef name="ND_add_float" node="add" namespace="ns">
    <input name="in1" type="float" value="0"/>
    <input name="in2" type="float" value="0"/>
    <output name="out" type="float"/>
  </nodedef>
  <add name="a" type="float"/>
  <add name="b" type="float" nodedef="ND_add_float"/>
  <multiply name="m" type="float"/>
)");
    DocumentDefinitions definitions(doc, flattentest::embedded());
    auto resolved = [&](const char* node, std::string_view ns) {
        NodeDefResolution r = definitions.resolve(*doc.root.findChild(node), {}, ns);
        REQUIRE(r.nodedef);
        return r.nodedef->name;
    };
    // In "ns", <add> and nodedef="ND_add_float" mean the document's ns:ND_add_float; outside it, stdlib's.
    CHECK(resolved("a", "ns") == "ns:ND_add_float");
    CHECK(resolved("b", "ns") == "ns:ND_add_float");
    CHECK(resolved("a", "") == "ND_add_float");
    CHECK(resolved("b", "") == "ND_add_float");
    // A name the namespace does not define falls back to the name as written.
    CHECK(resolved("m", "ns") == "ND_multiply_float");
}

TEST_CASE("compiler: struct values, their typedef defaults, and inline sourcecode reading a member") {
    // As TestSuite/stdlib/structs/struct_texcoordGroup.mtlx: nodedefs implemented for the shading languages
    // only, by sourcecode that reads a member of a struct input; the CPU reads the same member.
    Document doc = parse(R"(
  <typedef name="pair">
    <member name="a" type="float" value="0.25"/>
    <member name="b" type="vector2" value="0.5, 0.75"/>
  </typedef>
  <typedef name="nest">
    <member name="p" type="pair"/>
    <member name="q" type="float" value="4"/>
  </typedef>
  <nodedef name="ND_pick_pb" node="pick_pb">
    <input name="in" type="nest"/>
    <output name="out" type="vector2"/>
  </nodedef>
  <implementation name="IM_pick_pb_genglsl" nodedef="ND_pick_pb" target="genglsl" sourcecode="{{in}}.p.b"/>
  <nodedef name="ND_pick_q" node="pick_q">
    <input name="in" type="nest" value="{{1;2,3};5}"/>
    <output name="out" type="float"/>
  </nodedef>
  <implementation name="IM_pick_q_genosl" nodedef="ND_pick_q" target="genosl" sourcecode=" {{in}}.q "/>
  <nodedef name="ND_pick_bad" node="pick_bad">
    <input name="in" type="nest"/>
    <output name="out" type="float"/>
  </nodedef>
  <implementation name="IM_pick_bad_genglsl" nodedef="ND_pick_bad" target="genglsl" sourcecode="{{in}}.zz"/>
  <pick_pb name="defaults" type="vector2"/>
  <pick_pb name="given" type="vector2"><input name="in" type="nest" value="{{1;2,3};5}"/></pick_pb>
  <pick_q name="q" type="float"/>
  <pick_bad name="bad" type="float"/>
)");
    // A member with no default of its own takes its type's members' defaults.
    CHECK(evaluate(doc, "defaults") == std::vector<std::vector<float>>{{0.5f, 0.75f}});
    CHECK(evaluate(doc, "given") == std::vector<std::vector<float>>{{2.0f, 3.0f}});
    CHECK(evaluate(doc, "q") == std::vector<std::vector<float>>{{5.0f}});
    CHECK(compileError(doc, "bad").find("member 'zz'") != std::string::npos);
}

TEST_CASE("compiler: a document without a colorspace works in lin_rec709, as MaterialX's renderers and baker do") {
    // The specification's default colorspace is "none", but MaterialX's viewer, graph editor and
    // TextureBaker all target lin_rec709 (GenOptions::targetColorSpaceOverride): a tagged value or image is
    // decoded there. The found case: srgb_texture image inputs in documents with no colorspace
    // (TestSuite/stdlib/units/texture_units.mtlx) baked 0% within 1/255 of MaterialX's baker.
    const std::string label = (std::filesystem::path(MXKIT_TEST_DATA) / "bake/textures/label.png").generic_string();
    std::string body = R"(
  <constant name="tagged" type="color3"><input name="value" type="color3" value="0.5, 0.5, 0.5" colorspace="srgb_texture"/></constant>
  <constant name="untagged" type="color3"><input name="value" type="color3" value="0.5, 0.5, 0.5"/></constant>
  <constant name="unmanaged" type="color3"><input name="value" type="color3" value="0.5, 0.5, 0.5" colorspace="none"/></constant>
  <image name="srgb_image" type="color3"><input name="file" type="filename" value="LABEL" colorspace="srgb_texture"/></image>
  <image name="raw_image" type="color3"><input name="file" type="filename" value="LABEL"/></image>
)";
    for (std::size_t at; (at = body.find("LABEL")) != std::string::npos;) body.replace(at, 5, label);
    Document doc = parse(body);
    REQUIRE(doc.root.attribute("colorspace").empty());
    CHECK(evaluate(doc, "tagged").at(0).at(0) == doctest::Approx(0.21404114f).epsilon(1e-4));
    CHECK(evaluate(doc, "untagged").at(0).at(0) == doctest::Approx(0.5f));
    CHECK(evaluate(doc, "unmanaged").at(0).at(0) == doctest::Approx(0.5f));
    const std::vector<std::vector<float>> decoded = evaluate(doc, "srgb_image");
    const std::vector<std::vector<float>> raw = evaluate(doc, "raw_image");
    REQUIRE(raw.at(0).size() == 3);
    for (std::size_t k = 0; k < 3; ++k) {
        const float c = raw[0][k];
        const float linear = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
        CHECK(decoded[0][k] == doctest::Approx(linear).epsilon(1e-3));
    }
    // The same document stating lin_rec709 gives the same values.
    doc.root.setAttribute("colorspace", "lin_rec709");
    CHECK(evaluate(doc, "srgb_image") == decoded);
}
