// The compiler and runtime on a tiny library with test kernels of its own, so that these tests pin the
// compiler's behaviour (binding, defaults, folding, graph expansion, errors) independently of stdlib.
#include <doctest/doctest.h>

#include <map>

#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/runtime.h"
#include "mxkit/io/reader.h"

using namespace mxkit;
using namespace mxkit::eval;

namespace {

void testAdd(const KernelCall& call) {
    const InPort& a = call.in(0);
    const InPort& b = call.in(1);
    const OutPort& o = call.out();
    for (int c = 0; c < o.components; ++c)
        for (int i = 0; i < call.count; ++i) o.component(c)[i] = a.component(c)[i] + b.component(b.components == 1 ? 0 : c)[i];
}
void testUv(const KernelCall& call) {
    for (int c = 0; c < 2; ++c)
        for (int i = 0; i < call.count; ++i) call.out().component(c)[i] = call.geometry->texcoord[c * kBatchSize + i];
}
int scaleCalls = 0;
void testScale(const KernelCall& call) {  // out = in * factor, with the factor decoded from a string at prepare
    ++scaleCalls;
    float f = *static_cast<const float*>(call.state);
    for (int c = 0; c < call.out().components; ++c)
        for (int i = 0; i < call.count; ++i) call.out().component(c)[i] = call.in(0).component(c)[i] * f;
}
std::shared_ptr<const void> prepareScale(const PrepareContext& ctx) {
    const PrepareContext::Input* mode = ctx.find("mode");
    return std::make_shared<float>(mode && mode->text == "double" ? 2.0f : 1.0f);
}
void testSplit(const KernelCall& call) {  // two outputs: the components of a vector2
    for (int i = 0; i < call.count; ++i) {
        call.out(0).data[i] = call.in(0).component(0)[i];
        call.out(1).data[i] = call.in(0).component(1)[i];
    }
}
const KernelDefinition kKernels[] = {
    {"test_add", &testAdd},
    {"test_uv", &testUv, nullptr, true},
    {"test_scale", &testScale, &prepareScale},
    {"test_split", &testSplit},
};
const KernelRegistration kRegistration(kKernels, std::size(kKernels));

const char* kLibrary = R"(<?xml version="1.0"?>
<materialx version="1.39">
  <nodedef name="ND_tadd_float" node="tadd"><input name="in1" type="float" value="0"/><input name="in2" type="float" value="0"/><output name="out" type="float"/></nodedef>
  <nodedef name="ND_tadd_vector2" node="tadd"><input name="in1" type="vector2" value="0,0"/><input name="in2" type="vector2" value="0,0"/><output name="out" type="vector2"/></nodedef>
  <nodedef name="ND_tadd_vector2FA" node="tadd"><input name="in1" type="vector2" value="0,0"/><input name="in2" type="float" value="0"/><output name="out" type="vector2"/></nodedef>
  <nodedef name="ND_texcoord_vector2" node="texcoord"><input name="index" type="integer" value="0" uniform="true"/><output name="out" type="vector2"/></nodedef>
  <nodedef name="ND_tscale_vector2" node="tscale"><input name="in" type="vector2" defaultgeomprop="UV0"/><input name="mode" type="string" value="single" uniform="true"/><output name="out" type="vector2"/></nodedef>
  <nodedef name="ND_tsplit" node="tsplit"><input name="in" type="vector2" value="0,0"/><output name="outx" type="float"/><output name="outy" type="float"/></nodedef>
  <nodedef name="ND_twice_float" node="twice"><input name="in" type="float" value="1"/><output name="out" type="float"/></nodedef>
  <nodedef name="ND_nothing_float" node="nothing"><output name="out" type="float"/></nodedef>
  <implementation name="IM_tadd_float_cpu" nodedef="ND_tadd_float" target="cpu" function="test_add"/>
  <implementation name="IM_tadd_vector2_cpu" nodedef="ND_tadd_vector2" target="cpu" function="test_add"/>
  <implementation name="IM_tadd_vector2FA_cpu" nodedef="ND_tadd_vector2FA" target="cpu" function="test_add"/>
  <implementation name="IM_texcoord_vector2_cpu" nodedef="ND_texcoord_vector2" target="cpu" function="test_uv"/>
  <implementation name="IM_tscale_vector2_cpu" nodedef="ND_tscale_vector2" target="cpu" function="test_scale"/>
  <implementation name="IM_tsplit_cpu" nodedef="ND_tsplit" target="cpu" function="test_split"/>
  <nodegraph name="NG_twice_float" nodedef="ND_twice_float">
    <tadd name="sum" type="float"><input name="in1" type="float" interfacename="in"/><input name="in2" type="float" interfacename="in"/></tadd>
    <output name="out" type="float" nodename="sum"/>
  </nodegraph>
</materialx>)";

// A lookup over one document: nodedefs by name or by category and types, implementations by nodedef.
class TestLookup : public DefinitionLookup {
public:
    explicit TestLookup(const Document& lib) : lib_(lib) {}
    const Element* nodedefFor(const Element& node, std::string& why) const override {
        if (std::string_view nd = node.attribute("nodedef"); !nd.empty()) return findNodeDef(nd);
        for (const Element* nd : lib_.root.childElements("nodedef")) {
            if (nd->attribute("node") != node.category) continue;
            std::vector<const Element*> outs = nd->childElements("output");
            if (node.type() != "multioutput" && (outs.size() != 1 || outs[0]->type() != node.type())) continue;
            bool inputsMatch = true;
            for (const Element* in : node.childElements("input")) {
                const Element* ndIn = nd->findChild(in->name());
                if (!ndIn || (!in->type().empty() && ndIn->type() != in->type())) inputsMatch = false;
            }
            if (inputsMatch) return nd;
        }
        why = "none matches";
        return nullptr;
    }
    const Element* findNodeDef(std::string_view name) const override {
        const Element* e = lib_.root.findChild(name);
        return e && e->category == "nodedef" ? e : nullptr;
    }
    std::optional<Implementation> implementationFor(const Element& nodedef, std::string_view) const override {
        for (const Element& e : lib_.root.children) {
            if (!e.isElement() || e.attribute("nodedef") != nodedef.name()) continue;
            Implementation impl;
            if (e.category == "nodegraph") impl.nodegraph = &e;
            else impl.function = std::string(e.attribute("function"));
            impl.element = &e;
            return impl;
        }
        return std::nullopt;
    }

private:
    const Document& lib_;
};

struct Fixture {
    Document lib;
    Document doc;
    explicit Fixture(const std::string& body) {
        lib = *readDocumentFromString(kLibrary, "lib.mtlx").document;
        ReadResult r = readDocumentFromString("<materialx version=\"1.39\">" + body + "</materialx>", "doc.mtlx");
        REQUIRE(r.document);
        doc = *r.document;
    }
    CompileResult compile(const std::string& path, const std::string& output = {}, bool fold = true) {
        TestLookup lookup(lib);
        CompileOptions options;
        options.foldConstants = fold;
        return eval::compile(doc, path, output, lookup, options);
    }
};

std::string firstError(const CompileResult& r) {
    for (const Diagnostic& d : r.diagnostics)
        if (d.severity == Severity::Error) return formatDiagnostic(d);
    return {};
}

}  // namespace

TEST_CASE("compiler: values, defaults and connections - constants fold to no instruction") {
    Fixture f(R"(<tadd name="a" type="float"><input name="in1" type="float" value="1.5"/></tadd>
                 <tadd name="b" type="float"><input name="in1" type="float" nodename="a"/><input name="in2" type="float" value="2"/></tadd>)");
    CompileResult r = f.compile("b");
    REQUIRE_MESSAGE(r.program, firstError(r));
    CHECK(r.program->instructions.empty());
    CHECK_FALSE(r.program->readsGeometry);
    CHECK(r.program->constantValue(0) == std::vector<float>{3.5f});
    CHECK(evaluateAt(*r.program, {})[0] == std::vector<float>{3.5f});

    CompileResult unfolded = f.compile("b", {}, false);
    REQUIRE(unfolded.program);
    CHECK(unfolded.program->instructions.size() == 2);
    CHECK(evaluateAt(*unfolded.program, {})[0] == std::vector<float>{3.5f});
}

TEST_CASE("compiler: defaultgeomprop connects the geometry - a varying node is not folded") {
    Fixture f(R"(<tscale name="s" type="vector2"><input name="mode" type="string" value="double"/></tscale>)");
    CompileResult r = f.compile("s");
    REQUIRE_MESSAGE(r.program, firstError(r));
    CHECK(r.program->readsGeometry);
    REQUIRE(r.program->instructions.size() == 2);  // texcoord, then the scale
    EvalPoint p;
    p.uv = {0.25f, 0.75f};
    CHECK(evaluateAt(*r.program, p)[0] == std::vector<float>{0.5f, 1.5f});
}

TEST_CASE("compiler: a nodegraph implementation is expanded inline, interface inputs bound per instance") {
    Fixture f(R"(<twice name="t1" type="float"><input name="in" type="float" value="4"/></twice>
                 <twice name="t2" type="float"/>
                 <tadd name="sum" type="float"><input name="in1" type="float" nodename="t1"/><input name="in2" type="float" nodename="t2"/></tadd>)");
    CompileResult r = f.compile("sum", {}, false);
    REQUIRE_MESSAGE(r.program, firstError(r));
    CHECK(r.program->instructions.size() == 3);  // t1's sum, t2's sum, the final sum
    CHECK(evaluateAt(*r.program, {})[0] == std::vector<float>{10.0f});  // 4+4 + 1+1
}

TEST_CASE("compiler: compound nodegraphs, graph outputs, multi-output nodes and FA variants") {
    Fixture f(R"(<nodegraph name="g">
                   <input name="offset" type="float" value="0.5"/>
                   <texcoord name="uv" type="vector2"/>
                   <tadd name="shift" type="vector2"><input name="in1" type="vector2" nodename="uv"/><input name="in2" type="float" interfacename="offset"/></tadd>
                   <tsplit name="parts" type="multioutput"><input name="in" type="vector2" nodename="shift"/></tsplit>
                   <output name="u" type="float" nodename="parts" output="outx"/>
                   <output name="v" type="float" nodename="parts" output="outy"/>
                 </nodegraph>)");
    CompileResult r = f.compile("g");
    REQUIRE_MESSAGE(r.program, firstError(r));
    REQUIRE(r.program->outputs.size() == 2);
    EvalPoint p;
    p.uv = {0.25f, 0.125f};
    auto values = evaluateAt(*r.program, p);
    CHECK(values[0] == std::vector<float>{0.75f});
    CHECK(values[1] == std::vector<float>{0.625f});
    CompileResult one = f.compile("g/v");
    REQUIRE(one.program);
    CHECK(evaluateAt(*one.program, p)[0] == std::vector<float>{0.625f});
}

TEST_CASE("compiler: errors name the element and its line") {
    SUBCASE("a cycle") {
        Fixture f("\n<tadd name=\"a\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"b\"/></tadd>\n"
                  "<tadd name=\"b\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"a\"/></tadd>");
        CompileResult r = f.compile("a");
        CHECK_FALSE(r.program);
        CHECK(firstError(r).find("doc.mtlx:2:1: error: node 'a' is part of a cycle") == 0);
    }
    SUBCASE("no nodedef") {
        Fixture f("<mystery name=\"m\" type=\"float\"/>");
        CHECK(firstError(f.compile("m")).find("no nodedef for <mystery> 'm'") != std::string::npos);
    }
    SUBCASE("no implementation") {
        Fixture f("<nothing name=\"n\" type=\"float\"/>");
        CHECK(firstError(f.compile("n")).find("has no implementation for target 'cpu'") != std::string::npos);
    }
    SUBCASE("a connection to nothing") {
        Fixture f("<tadd name=\"a\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"ghost\"/></tadd>");
        CHECK(firstError(f.compile("a")).find("connects to 'ghost', which is not a node") != std::string::npos);
    }
    SUBCASE("a type mismatch") {
        Fixture f("<texcoord name=\"uv\" type=\"vector2\"/><tadd name=\"a\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"uv\"/></tadd>");
        CHECK(firstError(f.compile("a")).find("is float but is connected to a vector2 output") != std::string::npos);
    }
    SUBCASE("a bad value") {
        Fixture f("<tadd name=\"a\" type=\"float\"><input name=\"in1\" type=\"float\" value=\"banana\"/></tadd>");
        CHECK(firstError(f.compile("a")).find("bad float value 'banana'") != std::string::npos);
    }
    SUBCASE("nothing of that name") {
        Fixture f("<tadd name=\"a\" type=\"float\"/>");
        CHECK(firstError(f.compile("zz")).find("no element 'zz'") != std::string::npos);
    }
    SUBCASE("a deep chain hits the depth limit, not the stack") {
        std::string body = "<tadd name=\"n0\" type=\"float\"/>";
        for (int i = 1; i < 5000; ++i)
            body += "<tadd name=\"n" + std::to_string(i) + "\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"n" +
                    std::to_string(i - 1) + "\"/></tadd>";
        Fixture f(body);
        CHECK(firstError(f.compile("n4999")).find("deeper than 2000 nodes") != std::string::npos);
    }
}

TEST_CASE("runtime: a batch of points gives each lane its own value") {
    Fixture f(R"(<texcoord name="uv" type="vector2"/><tadd name="a" type="vector2"><input name="in1" type="vector2" nodename="uv"/><input name="in2" type="vector2" value="1, 2"/></tadd>)");
    CompileResult r = f.compile("a");
    REQUIRE(r.program);
    std::vector<EvalPoint> points(kBatchSize);
    for (int i = 0; i < kBatchSize; ++i) points[i].uv = {float(i), float(2 * i)};
    GeometryBuffers buffers;
    REQUIRE(buffers.fill(points.data(), kBatchSize) == kBatchSize);
    Runtime runtime(*r.program);
    GeometryBatch g = buffers.batch();
    runtime.run(g, kBatchSize);
    const float* out = runtime.output(0);
    for (int i = 0; i < kBatchSize; ++i) {
        CHECK(out[i] == float(i) + 1.0f);
        CHECK(out[kBatchSize + i] == float(2 * i) + 2.0f);
    }
}
