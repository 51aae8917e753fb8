// The semantic layer: which nodedef a node resolves to, what a port is connected to, what an unconnected
// port falls back to, and a material's shaders (docs/semantics.md).
#include <doctest/doctest.h>

#include <filesystem>

#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/io/reader.h"
#include "mxkit/lint/context.h"
#include "mxkit/lint/linter.h"
#include "mxkit/model/qualified_name.h"
#include "mxkit/resolve/loader.h"
#include "mxkit/semantics/connections.h"
#include "mxkit/semantics/inheritance.h"
#include "mxkit/semantics/resolution.h"

#include "../resolution_agreement.h"
#include "flatten_helpers.h"

using namespace mxkit;
namespace fs = std::filesystem;
using flattentest::TempTree;
using flattentest::flattenToFile;

namespace {

const LibrarySet& libraries() { return flattentest::embedded(); }

Document parse(const std::string& body) {
    ReadResult r = readDocumentFromString("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n" + body + "</materialx>\n",
                                          "semantics.mtlx");
    REQUIRE(r.document);
    return std::move(*r.document);
}

const Element& child(const Element& parent, std::string_view name) {
    const Element* e = parent.findChild(name);
    REQUIRE_MESSAGE(e, "no element " << name);
    return *e;
}

std::vector<std::vector<float>> evaluate(const Document& doc, const std::string& path, std::array<float, 2> uv = {0.25f, 0.75f}) {
    return flattentest::evaluate(doc, path, libraries(), uv);
}

}  // namespace

TEST_CASE("resolveNodeDef: a node's tokens play no part, for lint and eval alike") {
    Document doc = parse(R"(
  <constant name="c" type="float">
    <input name="value" type="float" value="0.5"/>
    <token name="name" type="string" value="wood"/>
  </constant>
)");
    const Element& node = child(doc.root, "c");
    LibrarySet own;
    NodeDefResolution r = resolveNodeDef(own, libraries(), node);
    REQUIRE(r.nodedef);
    CHECK(r.nodedef->name == "ND_constant_float");
    CHECK(r.via == NodeDefResolution::Via::Signature);

    lint::Definitions lintDefinitions(libraries(), &doc);
    REQUIRE(lintDefinitions.resolveNodeDef(node).nodedef);
    eval::LibraryLookup lookup(doc, libraries());
    std::string why;
    const Element* evalNodedef = lookup.nodedefFor(node, why);
    INFO(why);
    REQUIRE(evalNodedef);
    CHECK(evalNodedef == lintDefinitions.resolveNodeDef(node).nodedef->element);
    CHECK(evaluate(doc, "c") == std::vector<std::vector<float>>{{0.5f}});
}

TEST_CASE("resolveNodeDef: explicit nodedef=, the document's own definitions first, and what fails") {
    Document doc = parse(R"(
  <nodedef name="ND_constant_float" node="constant">
    <input name="value" type="float" value="7"/>
    <output name="out" type="float"/>
  </nodedef>
  <nodedef name="ND_mine" node="mine"><output name="out" type="float"/></nodedef>
  <constant name="ownFirst" type="float"/>
  <multiply name="explicit" type="float" nodedef="ND_multiply_float"/>
  <multiply name="missing" type="float" nodedef="ND_nosuch"/>
  <multiply name="wrongType" type="string"/>
  <mine name="m" type="float"/>
)");
    DocumentDefinitions definitions(doc, libraries());
    std::string why;
    DocumentDefinitions::Found own = definitions.nodedefFor(child(doc.root, "ownFirst"), why);
    REQUIRE(own);
    CHECK(own.set == &definitions.own());
    CHECK(own.nodedef->element->findChild("value")->attribute("value") == "7");

    NodeDefResolution explicitly = definitions.resolve(child(doc.root, "explicit"));
    REQUIRE(explicitly.nodedef);
    CHECK(explicitly.nodedef->name == "ND_multiply_float");
    CHECK(explicitly.via == NodeDefResolution::Via::Explicit);
    CHECK(definitions.nodedefFor(child(doc.root, "explicit"), why).set == &definitions.libraries());

    CHECK_FALSE(definitions.nodedefFor(child(doc.root, "missing"), why));
    CHECK(why.find("ND_nosuch") != std::string::npos);
    CHECK_FALSE(definitions.resolve(child(doc.root, "wrongType")).nodedef);
    CHECK(definitions.resolve(child(doc.root, "m")).nodedef->name == "ND_mine");
}

TEST_CASE("resolveNodeDef: a namespaced category matches a nodedef carrying that namespace") {
    Document doc = parse(R"(
  <nodedef name="ND_tint" node="tint" namespace="studio"><output name="out" type="color3"/></nodedef>
  <studio:tint name="t" type="color3"/>
  <studio:tint name="wrong" type="float"/>
)");
    DocumentDefinitions definitions(doc, libraries());
    NodeDefResolution r = definitions.resolve(child(doc.root, "t"));
    REQUIRE(r.nodedef);
    CHECK(r.nodedef->element->attribute("namespace") == "studio");
    CHECK_FALSE(definitions.resolve(child(doc.root, "wrong")).nodedef);
}

TEST_CASE("connectionOf: each kind of connection") {
    Document doc = parse(R"(
  <nodegraph name="G">
    <input name="gin" type="float" value="1"/>
    <constant name="k" type="float"/>
    <separate2 name="split" type="multioutput"/>
    <multiply name="m" type="float">
      <input name="in1" type="float" nodename="k"/>
      <input name="in2" type="float" nodename="split" output="outy"/>
    </multiply>
    <add name="a" type="float">
      <input name="in1" type="float" interfacename="gin"/>
      <input name="in2" type="float" output="o"/>
    </add>
    <add name="broken" type="float">
      <input name="in1" type="float" nodename="nosuch"/>
      <input name="in2" type="float" nodename="gin"/>
    </add>
    <output name="o" type="float" nodename="m"/>
    <output name="o2" type="float" nodename="a"/>
  </nodegraph>
  <add name="top" type="float">
    <input name="in1" type="float" nodegraph="G" output="o2"/>
    <input name="in2" type="float" nodegraph="G"/>
  </add>
  <add name="top2" type="float">
    <input name="in1" type="float" nodegraph="NoGraph"/>
    <input name="in2" type="float" nodegraph="G" output="nosuch"/>
  </add>
  <add name="top3" type="float">
    <input name="in1" type="float" value="2"/>
    <input name="in2" type="float" output="docout"/>
  </add>
  <output name="docout" type="float" nodename="top"/>
)");
    const Element& root = doc.root;
    const Element& g = child(root, "G");
    GraphNodes nodes;
    auto of = [&](const Element& graph, std::string_view node, std::string_view input) {
        return connectionOf(child(child(graph, node), input), graph, root, nodes);
    };
    using Kind = Connection::Kind;

    Connection c = of(g, "m", "in1");
    CHECK(c.kind == Kind::Node);
    CHECK(c.node == &child(g, "k"));
    CHECK(c.outputName.empty());
    c = of(g, "m", "in2");
    CHECK(c.kind == Kind::Node);
    CHECK(c.node == &child(g, "split"));
    CHECK(c.outputName == "outy");

    c = of(g, "a", "in1");
    CHECK(c.kind == Kind::Interface);
    CHECK(c.interfaceName == "gin");
    CHECK(compoundInterfaceInput(g, "gin") == &child(g, "gin"));
    CHECK(compoundInterfaceInput(g, "k") == nullptr);
    // output= alone names an output of the document, never one of the enclosing graph (MaterialX's
    // Input::getConnectedOutput asks the document only).
    c = of(g, "a", "in2");
    CHECK(c.kind == Kind::Missing);
    CHECK(std::string_view(c.attribute) == "output");
    CHECK(c.name == "o");

    c = of(g, "broken", "in1");
    CHECK(c.kind == Kind::Missing);
    CHECK(std::string_view(c.attribute) == "nodename");
    CHECK(c.name == "nosuch");
    // An interface input is no node.
    CHECK(of(g, "broken", "in2").kind == Kind::Missing);

    c = of(root, "top", "in1");
    CHECK(c.kind == Kind::GraphOutput);
    CHECK(c.nodeGraph == &g);
    CHECK(c.output == &child(g, "o2"));
    // Without output=, the graph's first output, as MaterialX's Input::getConnectedOutput.
    c = of(root, "top", "in2");
    CHECK(c.kind == Kind::GraphOutput);
    CHECK(c.output == &child(g, "o"));

    c = of(root, "top2", "in1");
    CHECK(c.kind == Kind::Missing);
    CHECK(std::string_view(c.attribute) == "nodegraph");
    c = of(root, "top2", "in2");
    CHECK(c.kind == Kind::Missing);
    CHECK(std::string_view(c.attribute) == "output");
    CHECK(c.nodeGraph == &g);

    CHECK(of(root, "top3", "in1").kind == Kind::None);
    c = of(root, "top3", "in2");
    CHECK(c.kind == Kind::DocumentOutput);
    CHECK(c.output == &child(root, "docout"));
    // A graph's own output is connected by its nodename, not by its name.
    c = connectionOf(child(g, "o"), g, root, nodes);
    CHECK(c.kind == Kind::Node);
    CHECK(c.node == &child(g, "m"));
}

TEST_CASE("connectionOf: nodegraph= names a nodegraph nested in the port's graph first, then a top-level one") {
    // MaterialX's PortElement::getConnectedOutput looks in the scope of the port's node (its graph) before
    // the document root.
    Document doc = parse(R"(
  <nodegraph name="inner">
    <constant name="top_k" type="float"/>
    <output name="o" type="float" nodename="top_k"/>
  </nodegraph>
  <nodegraph name="outer">
    <nodegraph name="inner">
      <constant name="nested_k" type="float"/>
      <output name="o" type="float" nodename="nested_k"/>
    </nodegraph>
    <add name="a" type="float">
      <input name="in1" type="float" nodegraph="inner" output="o"/>
    </add>
    <output name="out" type="float" nodename="a"/>
  </nodegraph>
  <add name="b" type="float">
    <input name="in1" type="float" nodegraph="inner" output="o"/>
  </add>
)");
    const Element& root = doc.root;
    const Element& outer = child(root, "outer");
    GraphNodes nodes;
    Connection c = connectionOf(child(child(outer, "a"), "in1"), outer, root, nodes);
    REQUIRE(c.kind == Connection::Kind::GraphOutput);
    CHECK(c.nodeGraph == &child(outer, "inner"));
    CHECK(c.output == &child(child(outer, "inner"), "o"));
    c = connectionOf(child(child(root, "b"), "in1"), root, root, nodes);
    REQUIRE(c.kind == Connection::Kind::GraphOutput);
    CHECK(c.nodeGraph == &child(root, "inner"));
}

TEST_CASE("connectionOf: a compound nodegraph's input names a node around the graph, else one of its own") {
    // MaterialX's Input::getConnectedNode ends with PortElement::getConnectedNode, which looks among the
    // nodes of the graph holding the port: for a nodegraph's own input, the nodegraph itself.
    Document doc = parse(R"(
  <constant name="outside" type="float"/>
  <nodegraph name="G">
    <input name="from_outside" type="float" nodename="outside"/>
    <input name="from_inside" type="float" nodename="inside"/>
    <input name="nowhere" type="float" nodename="nosuch"/>
    <constant name="inside" type="float"/>
    <constant name="outside" type="float"/>
    <output name="o" type="float" nodename="inside"/>
  </nodegraph>
)");
    const Element& root = doc.root;
    const Element& g = child(root, "G");
    GraphNodes nodes;
    Connection c = connectionOf(child(g, "from_outside"), root, root, nodes, nullptr, &g);
    REQUIRE(c.kind == Connection::Kind::Node);
    CHECK(c.node == &child(root, "outside"));
    c = connectionOf(child(g, "from_inside"), root, root, nodes, nullptr, &g);
    REQUIRE(c.kind == Connection::Kind::Node);
    CHECK(c.node == &child(g, "inside"));
    CHECK(connectionOf(child(g, "nowhere"), root, root, nodes, nullptr, &g).kind == Connection::Kind::Missing);
    // Without the nodegraph, only the nodes around it.
    CHECK(connectionOf(child(g, "from_inside"), root, root, nodes).kind == Connection::Kind::Missing);
}

TEST_CASE("qualifyName: the definition index and qualifiedName qualify names alike, as MaterialX does") {
    // One rule (model/qualified_name.h) for both: the index that files definitions under their qualified
    // names and the semantic layer that asks for them.
    CHECK(qualifyName("ns", "x") == "ns:x");
    CHECK(qualifyName("ns", "ns:x") == "ns:x");
    CHECK(qualifyName("ns", "other:x") == "ns:other:x");  // getQualifiedName qualifies another's name again
    CHECK(qualifyName("", "x") == "x");
    CHECK(qualifyName("ns", "") == "");
    Document doc = parse(R"(
  <nodedef name="ND_a" node="a" namespace="ns"><output name="out" type="float"/></nodedef>
  <nodedef name="ns:ND_b" node="ns:b" namespace="ns"><output name="out" type="float"/></nodedef>
  <nodedef name="ND_c" node="other:c" namespace="ns" inherit="other:ND_base"><output name="out" type="float"/></nodedef>
)");
    LibrarySet set;
    set.addBorrowedDocument(doc);
    std::size_t checked = 0;
    for (const Element* nodedef : doc.root.childElements("nodedef")) {
        const NodeDef* record = set.nodeDefOf(*nodedef);
        REQUIRE(record);
        const ElementPath path{&doc.root, nodedef};
        CHECK(record->name == qualifiedName(path, nodedef->name()));
        CHECK(record->node == qualifiedName(path, nodedef->attribute("node")));
        CHECK(record->inherit == qualifiedName(path, nodedef->attribute("inherit")));
        CHECK(set.nodeDef(qualifiedName(path, nodedef->name())) == record);
        ++checked;
    }
    CHECK(checked == 3);
    CHECK(set.nodeDef("ns:ND_c")->node == "ns:other:c");
}

TEST_CASE("connectionOf: attributes taken in MaterialX's Input::getConnectedNode order") {
    Document doc = parse(R"(
  <nodegraph name="G">
    <constant name="k" type="float"/>
    <output name="o" type="float" nodename="k"/>
  </nodegraph>
  <constant name="c" type="float"/>
  <separate2 name="split" type="multioutput"/>
  <nodegraph name="C">
    <input name="wired" type="float" nodename="c"/>
    <input name="held" type="float" value="1"/>
    <constant name="inner" type="float"/>
    <add name="a" type="float">
      <input name="in1" type="float" nodename="inner" interfacename="wired"/>
      <input name="in2" type="float" nodename="inner" interfacename="held"/>
    </add>
    <output name="out" type="float" nodename="a"/>
  </nodegraph>
  <add name="both" type="float">
    <input name="in1" type="float" nodename="c" nodegraph="G"/>
    <input name="in2" type="float" nodename="c" nodegraph="NoGraph"/>
  </add>
  <add name="shadowed" type="float">
    <input name="in1" type="float" nodename="split" output="outx"/>
    <input name="in2" type="float" nodename="split" output="outy"/>
  </add>
  <output name="outx" type="float" nodename="c"/>
)");
    const Element& root = doc.root;
    GraphNodes nodes;
    auto of = [&](const Element& graph, std::string_view node, std::string_view input) {
        return connectionOf(child(child(graph, node), input), graph, root, nodes);
    };
    using Kind = Connection::Kind;
    // nodegraph= before nodename; a nodegraph= naming nothing yields to the nodename.
    Connection c = of(root, "both", "in1");
    CHECK(c.kind == Kind::GraphOutput);
    CHECK(c.output == &child(child(root, "G"), "o"));
    c = of(root, "both", "in2");
    CHECK(c.kind == Kind::Node);
    CHECK(c.node == &child(root, "c"));
    // An output of the document named by output= comes before the nodename's node, which declares no
    // <output> of that name.
    c = of(root, "shadowed", "in1");
    CHECK(c.kind == Kind::DocumentOutput);
    CHECK(c.output == &child(root, "outx"));
    c = of(root, "shadowed", "in2");
    CHECK(c.kind == Kind::Node);
    CHECK(c.outputName == "outy");
    // An interface input wired outward comes before the nodename; one holding a value does not.
    const Element& compound = child(root, "C");
    CHECK(of(compound, "a", "in1").kind == Kind::Interface);
    c = of(compound, "a", "in2");
    CHECK(c.kind == Kind::Node);
    CHECK(c.node == &child(compound, "inner"));
}

TEST_CASE("connectionOf: a library's nodegraph is one of the document's when the libraries are given") {
    const Element* libraryGraph = nullptr;
    for (const Element* e : libraries().elements("nodegraph"))
        if (e->childElements("output").size() == 1) {
            libraryGraph = e;
            break;
        }
    REQUIRE(libraryGraph);
    Document doc = parse("  <add name=\"a\" type=\"float\"><input name=\"in1\" type=\"float\" nodegraph=\"" +
                         std::string(libraryGraph->name()) + "\"/></add>\n");
    GraphNodes nodes;
    const Element& port = child(child(doc.root, "a"), "in1");
    CHECK(connectionOf(port, doc.root, doc.root, nodes).kind == Connection::Kind::Missing);
    Connection c = connectionOf(port, doc.root, doc.root, nodes, &libraries());
    CHECK(c.kind == Connection::Kind::GraphOutput);
    CHECK(c.nodeGraph == libraryGraph);
}

TEST_CASE("defaultOf and geometricProperty: what an unconnected port falls back to") {
    Document doc = parse(R"(
  <nodedef name="ND_d" node="d">
    <input name="v" type="float" value="0.5" defaultgeomprop="UV0"/>
    <input name="g" type="vector2" defaultgeomprop="UV0"/>
    <input name="n" type="float"/>
    <output name="out" type="float"/>
  </nodedef>
  <geompropdef name="uv1" type="vector2" geomprop="texcoord" index="1"/>
)");
    const Element& nd = child(doc.root, "ND_d");
    PortDefault d = defaultOf(child(nd, "v"));
    CHECK(d.kind == PortDefault::Kind::Value);  // a value comes before a defaultgeomprop
    CHECK(d.text == "0.5");
    d = defaultOf(child(nd, "g"));
    CHECK(d.kind == PortDefault::Kind::GeomProp);
    CHECK(d.text == "UV0");
    CHECK(defaultOf(child(nd, "n")).kind == PortDefault::Kind::Nothing);

    GeometricProperty p = geometricProperty("UV0", nullptr);
    CHECK(p.category == "texcoord");
    CHECK(p.index == "0");
    p = geometricProperty("Nworld", nullptr);
    CHECK(p.category == "normal");
    CHECK(p.space == "world");
    p = geometricProperty("Bobject", nullptr);
    CHECK(p.category == "bitangent");
    CHECK(p.space == "object");
    p = geometricProperty("uv1", &child(doc.root, "uv1"));
    CHECK(p.category == "texcoord");
    CHECK(p.index == "1");
    CHECK(geometricProperty("Xworld", nullptr).category.empty());
    CHECK(geometricProperty("uv1", nullptr).category.empty());

    Element node = makeGeometricNode(geometricProperty("Pobject", nullptr), "vector3", "pos");
    CHECK(node.category == "position");
    CHECK(node.type() == "vector3");
    REQUIRE(node.findChild("space"));
    CHECK(node.findChild("space")->attribute("value") == "object");
    CHECK_FALSE(node.findChild("index"));
}

// defaultgeomprop.mtlx of MaterialX's test suite: "'checkerboard1/out' has no output".
TEST_CASE("compiler: a compound nodegraph input with only a defaultgeomprop reads that geometric property") {
    Document doc = parse(R"(
  <nodegraph name="G">
    <input name="texcoord" type="vector2" defaultgeomprop="UV0"/>
    <input name="scale" type="vector2" value="2, 3"/>
    <multiply name="m" type="vector2">
      <input name="in1" type="vector2" interfacename="texcoord"/>
      <input name="in2" type="vector2" interfacename="scale"/>
    </multiply>
    <output name="out" type="vector2" nodename="m"/>
  </nodegraph>
)");
    std::vector<std::vector<float>> v = evaluate(doc, "G/out", {0.25f, 0.75f});
    REQUIRE(v.size() == 1);
    REQUIRE(v[0].size() == 2);
    CHECK(v[0][0] == doctest::Approx(0.5f));
    CHECK(v[0][1] == doctest::Approx(2.25f));
}

TEST_CASE("compiler: a compound nodegraph input with no value leaves the input reading it to its nodedef default") {
    // ND_image_color3's texcoord defaults to UV0, multiply's in2 to 1: an interface input with nothing of
    // its own gives way to those.
    Document doc = parse(R"(
  <nodegraph name="G">
    <input name="factor" type="float"/>
    <input name="uv" type="vector2"/>
    <multiply name="m" type="float">
      <input name="in1" type="float" value="0.5"/>
      <input name="in2" type="float" interfacename="factor"/>
    </multiply>
    <extract name="e" type="float">
      <input name="in" type="vector2" interfacename="uv"/>
      <input name="index" type="integer" value="1"/>
    </extract>
    <output name="out" type="float" nodename="m"/>
    <output name="v" type="float" nodename="e"/>
  </nodegraph>
)");
    CHECK(evaluate(doc, "G/out") == std::vector<std::vector<float>>{{0.5f}});
    // extract's "in" has no defaultgeomprop: its default is zero.
    CHECK(evaluate(doc, "G/v") == std::vector<std::vector<float>>{{0.0f}});
}

TEST_CASE("compiler: a compound nodegraph input names a node around the graph, else one of the graph's own") {
    Document doc = parse(R"(
  <constant name="k" type="float"><input name="value" type="float" value="2"/></constant>
  <nodegraph name="G">
    <input name="outside" type="float" nodename="k"/>
    <input name="inside" type="float" nodename="own"/>
    <constant name="own" type="float"><input name="value" type="float" value="0.25"/></constant>
    <constant name="k" type="float"><input name="value" type="float" value="7"/></constant>
    <add name="a" type="float">
      <input name="in1" type="float" interfacename="outside"/>
      <input name="in2" type="float" interfacename="inside"/>
    </add>
    <output name="out" type="float" nodename="a"/>
  </nodegraph>
)");
    CHECK(evaluate(doc, "G/out") == std::vector<std::vector<float>>{{2.25f}});
}

TEST_CASE("compiler: an input with output= alone reads the document's output of that name") {
    Document doc = parse(R"(
  <constant name="k" type="float"><input name="value" type="float" value="0.25"/></constant>
  <output name="kout" type="float" nodename="k"/>
  <add name="a" type="float">
    <input name="in1" type="float" output="kout"/>
    <input name="in2" type="float" value="1"/>
  </add>
  <add name="bad" type="float"><input name="in1" type="float" output="nosuch"/></add>
)");
    CHECK(evaluate(doc, "a") == std::vector<std::vector<float>>{{1.25f}});
    eval::LibraryLookup lookup(doc, libraries());
    eval::CompileResult bad = eval::compile(doc, "bad", "", lookup);
    CHECK_FALSE(bad.program);
    REQUIRE_FALSE(bad.diagnostics.empty());
    CHECK(bad.diagnostics.front().code == "eval/connection");
    CHECK(bad.diagnostics.front().message.find("nosuch") != std::string::npos);
}

// A nodegraph nested in a compound graph, and one nested in a functional graph (tests/data/agreement, which
// the corpus agreement tests also lint, flatten and bake): each compiled inside the graph holding it, so that
// its own inputs read that graph's interface. They used to compile in a scope of their own: "interfacename
// 'gain' names no input of the document".
TEST_CASE("compiler: a nodegraph nested in another compiles inside it, its inputs reading the outer interface") {
    LoadResult loaded = loadDocument(fs::path(MXKIT_TEST_DATA) / "agreement" / "nested_nodegraph.mtlx", SearchPath{});
    REQUIRE(loaded.document);
    const Document& doc = *loaded.document;
    // inner: gain 0.25 * 2 + bias 0.125 + ramp (u); outer adds gain again.
    CHECK(evaluate(doc, "outer/inner/out", {0.25f, 0.75f})[0][0] == doctest::Approx(0.875f));
    CHECK(evaluate(doc, "outer/out", {0.25f, 0.75f})[0][0] == doctest::Approx(1.125f));
    // tint is srgb_texture in a lin_rec709 document: converted where the outer graph holds it.
    std::vector<float> color = evaluate(doc, "outer/color_out", {0.25f, 0.75f})[0];
    REQUIRE(color.size() == 3);
    CHECK(color[0] == doctest::Approx(0.214041f * 0.875f).epsilon(1e-4));
    CHECK(color[2] == doctest::Approx(0.522522f * 0.875f).epsilon(1e-4));
    // In a functional graph: the instance's value (0.75), else the nodedef's default (0.5), halved and added.
    CHECK(evaluate(doc, "scaled")[0][0] == doctest::Approx(1.125f));
    CHECK(evaluate(doc, "scaled_default")[0][0] == doctest::Approx(0.75f));
    CHECK(evaluate(doc, "NG_nested_scale/half/out")[0][0] == doctest::Approx(0.25f));
    // A path through a nested graph names no element that is not there.
    eval::LibraryLookup lookup(doc, libraries());
    eval::CompileResult missing = eval::compile(doc, "outer/inner/nosuch", "", lookup);
    CHECK_FALSE(missing.program);
    REQUIRE_FALSE(missing.diagnostics.empty());
    CHECK(missing.diagnostics.front().message.find("nodegraph 'outer/inner' has no element 'nosuch'") != std::string::npos);
    eval::CompileResult notGraph = eval::compile(doc, "outer/sum/in1", "", lookup);
    CHECK_FALSE(notGraph.program);
}

TEST_CASE("flatten --flatten-graphs: a nodegraph nested in a functional graph goes with the graph's nodes") {
    TempTree tree;
    const fs::path source = fs::path(MXKIT_TEST_DATA) / "agreement" / "nested_nodegraph.mtlx";
    FlattenOptions options;
    options.flattenGraphs = true;
    const std::string text = flattenToFile(source, tree / "flat.mtlx", {}, options);
    // One renamed copy per instance, its input bound as the instance binds it.
    CHECK(text.find("<nodegraph name=\"scaled_half\">") != std::string::npos);
    CHECK(text.find("<nodegraph name=\"scaled_default_half\">") != std::string::npos);
    LoadResult flat = loadDocument(tree / "flat.mtlx", SearchPath{});
    REQUIRE(flat.document);
    CHECK(evaluate(*flat.document, "scaled_out")[0][0] == doctest::Approx(1.125f));
    CHECK(evaluate(*flat.document, "outer/out", {0.25f, 0.75f})[0][0] == doctest::Approx(1.125f));
}

// vector_math.mtlx's "0.5.0": no number (mxlint's spec/invalid-value), but MaterialX's reader takes each
// component's leading number, so its tools evaluate it as 0.5; mxkit's evaluator reads it alike, and warns.
TEST_CASE("compiler: a component with trailing characters is read as MaterialX reads it, with a warning") {
    Document doc = parse(R"(
  <constant name="c" type="vector2"><input name="value" type="vector2" value="0.5.0, 2" /></constant>
  <constant name="none" type="float"><input name="value" type="float" value="x0.5" /></constant>
)");
    CHECK(evaluate(doc, "c") == std::vector<std::vector<float>>{{0.5f, 2.0f}});
    eval::LibraryLookup lookup(doc, libraries());
    eval::CompileResult c = eval::compile(doc, "c", "", lookup);
    REQUIRE_FALSE(c.diagnostics.empty());
    CHECK(c.diagnostics.front().severity == Severity::Warning);
    CHECK(c.diagnostics.front().message.find("read as '0.5, 2'") != std::string::npos);
    // No leading number at all: an error, as before.
    eval::CompileResult none = eval::compile(doc, "none", "", lookup);
    CHECK_FALSE(none.program);
    lint::LintOptions options;
    options.useConfig = false;
    lint::Linter linter(options);
    bool reported = false;
    for (const lint::Finding& f : linter.lintText("value.mtlx", R"(<?xml version="1.0"?>
<materialx version="1.39">
  <constant name="c" type="vector2"><input name="value" type="vector2" value="0.5.0, 2" /></constant>
</materialx>
)").findings)
        reported = reported || f.diagnostic.code == "spec/invalid-value";
    CHECK(reported);
}

TEST_CASE("materialShaders: through nodename and nodegraph outputs, each shader once") {
    Document doc = parse(R"(
  <standard_surface name="s1" type="surfaceshader"/>
  <nodegraph name="G">
    <standard_surface name="inner" type="surfaceshader"/>
    <output name="o" type="surfaceshader" nodename="inner"/>
  </nodegraph>
  <surfacematerial name="m1" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="s1"/>
    <input name="backsurfaceshader" type="surfaceshader" nodename="s1"/>
    <input name="displacementshader" type="displacementshader" nodename="nosuch"/>
  </surfacematerial>
  <surfacematerial name="m2" type="material">
    <input name="surfaceshader" type="surfaceshader" nodegraph="G" output="o"/>
  </surfacematerial>
)");
    std::vector<const Element*> unresolved;
    std::vector<MaterialShader> shaders = materialShaders(child(doc.root, "m1"), doc.root, &unresolved);
    REQUIRE(shaders.size() == 1);
    CHECK(shaders[0].shader == &child(doc.root, "s1"));
    CHECK(shaders[0].graph == &doc.root);
    CHECK(shaders[0].input == &child(child(doc.root, "m1"), "surfaceshader"));
    REQUIRE(unresolved.size() == 1);
    CHECK(unresolved[0]->name() == "displacementshader");

    shaders = materialShaders(child(doc.root, "m2"), doc.root);
    REQUIRE(shaders.size() == 1);
    CHECK(shaders[0].shader == &child(child(doc.root, "G"), "inner"));
    CHECK(shaders[0].graph == &child(doc.root, "G"));
}

TEST_CASE("materialShaders: a material of the document's own nodedef has its implementation graph's shaders") {
    // surfacematerial_definition.mtlx's shape: the material node has no inputs; its nodegraph's material
    // output reaches a surfacematerial, whose shader is the material's (MaterialX's getShaderNodes).
    Document doc = parse(R"(
  <nodedef name="ND_mymaterial" node="mymaterial">
    <output name="out" type="material"/>
  </nodedef>
  <nodegraph name="NG_mymaterial" nodedef="ND_mymaterial">
    <standard_surface name="front" type="surfaceshader"/>
    <surfacematerial name="inner" type="material">
      <input name="surfaceshader" type="surfaceshader" nodename="front"/>
    </surfacematerial>
    <output name="out" type="material" nodename="inner"/>
  </nodegraph>
  <mymaterial name="m" type="material"/>
  <output name="out" type="material" nodename="m"/>
  <mymaterial name="set" type="material">
    <input name="unknown" type="float" value="1"/>
  </mymaterial>
)");
    DocumentDefinitions definitions(doc, libraries(), DocumentDefinitions::Borrow{});
    const Element& graph = child(doc.root, "NG_mymaterial");
    // Without the definitions there is no graph to look into.
    CHECK(materialShaders(child(doc.root, "m"), doc.root).empty());
    std::vector<MaterialShader> shaders = materialShaders(child(doc.root, "m"), doc.root, nullptr, &definitions);
    REQUIRE(shaders.size() == 1);
    CHECK(shaders[0].shader == &child(graph, "front"));
    CHECK(shaders[0].graph == &graph);
    CHECK(shaders[0].material == &child(graph, "inner"));
    CHECK(shaders[0].materialGraph == &graph);
    CHECK(shaders[0].input == &child(child(graph, "inner"), "surfaceshader"));
    // A material node with an input of its own is read by its inputs alone, as MaterialX does.
    CHECK(materialShaders(child(doc.root, "set"), doc.root, nullptr, &definitions).empty());
    // A material-typed output stands for the material behind it.
    shaders = materialShaders(child(doc.root, "out"), doc.root, nullptr, &definitions);
    REQUIRE(shaders.size() == 1);
    CHECK(shaders[0].shader == &child(graph, "front"));
    CHECK(shaders[0].material == &child(graph, "inner"));
    // The inner material node, asked in its own graph, names the same shader.
    shaders = materialShaders(child(graph, "inner"), doc.root, nullptr, nullptr, &graph);
    REQUIRE(shaders.size() == 1);
    CHECK(shaders[0].shader == &child(graph, "front"));
}

TEST_CASE("lint, eval and flatten resolve every node of tests/data to the same nodedef") {
    SearchPath searchPath;
    for (const std::filesystem::path& root : libraries().roots()) searchPath.addLibraryRoot(root);
    test::AgreementCount count;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(MXKIT_TEST_DATA))
        if (entry.is_regular_file() && entry.path().extension() == ".mtlx")
            test::checkResolutionAgreement(entry.path(), searchPath, libraries(), count);
    MESSAGE(count.documents << " documents, " << count.nodes << " nodes, " << count.resolved << " resolved");
    CHECK(count.documents > 50);
    CHECK(count.resolved > 400);
    for (const std::string& d : count.disagreements) FAIL_CHECK(d);
}
