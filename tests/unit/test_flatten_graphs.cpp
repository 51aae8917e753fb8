// --flatten-graphs: custom nodegraph nodes replaced by their graphs, with unique names and rewired
// connections; every output evaluates the same before and after.
#include <doctest/doctest.h>

#include <cmath>

#include "flatten_helpers.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/library/core_libraries.h"
#include "mxkit/flatten/definitions.h"
#include <functional>
#include <set>
#include "mxkit/resolve/loader.h"

using namespace mxkit;
using namespace flattentest;

namespace {

// A library of custom nodes: `two` has two outputs, and its graph uses studio_tint (a custom node itself).
const std::string kCustomLibrary = mtlx(
    "  <xi:include href=\"studiolib/studiolib_defs.mtlx\" />\n"
    "  <nodedef name=\"ND_two\" node=\"two\">\n"
    "    <input name=\"a\" type=\"color3\" value=\"0.2, 0.3, 0.4\" />\n"
    "    <input name=\"b\" type=\"float\" value=\"2.0\" />\n"
    "    <input name=\"uv\" type=\"vector2\" defaultgeomprop=\"UV0\" />\n"
    "    <output name=\"o1\" type=\"color3\" />\n"
    "    <output name=\"o2\" type=\"float\" />\n"
    "  </nodedef>\n"
    "  <nodegraph name=\"NG_two\" nodedef=\"ND_two\">\n"
    "    <multiply name=\"m\" type=\"color3\">\n"
    "      <input name=\"in1\" type=\"color3\" interfacename=\"a\" />\n"
    "      <input name=\"in2\" type=\"float\" interfacename=\"b\" />\n"
    "    </multiply>\n"
    "    <extract name=\"u\" type=\"float\">\n"
    "      <input name=\"in\" type=\"vector2\" interfacename=\"uv\" />\n"
    "      <input name=\"index\" type=\"integer\" value=\"0\" />\n"
    "    </extract>\n"
    "    <studio_tint name=\"t\" type=\"color3\">\n"
    "      <input name=\"in\" type=\"color3\" nodename=\"m\" />\n"
    "      <input name=\"amount\" type=\"float\" nodename=\"u\" />\n"
    "    </studio_tint>\n"
    "    <output name=\"o1\" type=\"color3\" nodename=\"t\" />\n"
    "    <output name=\"o2\" type=\"float\" interfacename=\"b\" />\n"
    "  </nodegraph>\n");

const std::string kDocument = mtlx(
    "  <xi:include href=\"custom.mtlx\" />\n"
    "  <nodegraph name=\"G\">\n"
    "    <texcoord name=\"tc\" type=\"vector2\" />\n"
    "    <extract name=\"x\" type=\"float\"><input name=\"in\" type=\"vector2\" nodename=\"tc\" /><input name=\"index\" type=\"integer\" value=\"1\" /></extract>\n"
    "    <constant name=\"t_m\" type=\"float\"><input name=\"value\" type=\"float\" value=\"0.25\" /></constant>\n"
    "    <two name=\"t\" type=\"multioutput\"><input name=\"b\" type=\"float\" nodename=\"x\" /></two>\n"
    "    <two name=\"t2\" type=\"multioutput\"><input name=\"a\" type=\"color3\" value=\"1, 0.5, 0.25\" /></two>\n"
    "    <add name=\"sum\" type=\"float\">\n"
    "      <input name=\"in1\" type=\"float\" nodename=\"t\" output=\"o2\" />\n"
    "      <input name=\"in2\" type=\"float\" nodename=\"t2\" output=\"o2\" />\n"
    "    </add>\n"
    "    <add name=\"more\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"sum\" /><input name=\"in2\" type=\"float\" nodename=\"t_m\" /></add>\n"
    "    <output name=\"c\" type=\"color3\" nodename=\"t\" output=\"o1\" />\n"
    "    <output name=\"c2\" type=\"color3\" nodename=\"t2\" output=\"o1\" />\n"
    "    <output name=\"f\" type=\"float\" nodename=\"more\" />\n"
    "  </nodegraph>\n"
    "  <studio_tint name=\"top\" type=\"color3\"><input name=\"in\" type=\"color3\" nodegraph=\"G\" output=\"c\" /></studio_tint>\n"
    "  <output name=\"topout\" type=\"color3\" nodename=\"top\" />\n");

// Every listed output of the flattened document evaluates as the original does, at several points; the
// flattened one with the core (embedded) libraries only.
void checkSameEvaluation(const fs::path& original, const std::vector<fs::path>& paths, const Document& flattened,
                         const std::vector<std::string>& outputs) {
    LoadResult before = loadDocument(original, searchPath(paths));
    REQUIRE(before.document);
    for (const std::string& output : outputs)
        for (std::array<float, 2> uv : {std::array<float, 2>{0.1f, 0.2f}, {0.5f, 0.5f}, {0.93f, 0.07f}, {0.31f, 0.77f}}) {
            std::vector<std::vector<float>> a = evaluate(*before.document, output, embedded(), uv);
            std::vector<std::vector<float>> b = evaluate(flattened, output, embedded(), uv);
            REQUIRE(a.size() == b.size());
            for (std::size_t i = 0; i < a.size(); ++i) {
                REQUIRE(a[i].size() == b[i].size());
                for (std::size_t k = 0; k < a[i].size(); ++k)
                    CHECK_MESSAGE(std::fabs(a[i][k] - b[i][k]) <= 1e-6f, output << " at " << uv[0] << "," << uv[1]);
            }
        }
}

FlattenResult flattenGraphsOf(const fs::path& file, const std::vector<fs::path>& paths) {
    FlattenOptions options;
    options.flattenGraphs = true;
    FlattenResult r = flatten(file, paths, options);
    INFO(errorsOf(r.diagnostics));
    REQUIRE(r.document);
    return r;
}

int countOf(const Element& e, const std::string& category) {
    int n = e.category == category ? 1 : 0;
    for (const Element* c : e.childElements()) n += countOf(*c, category);
    return n;
}

}  // namespace

TEST_CASE("flatten graphs: nested and multi-output custom nodes become core nodes with unique names") {
    TempTree tree;
    tree.write("custom.mtlx", kCustomLibrary);
    fs::path in = tree.write("m.mtlx", kDocument);
    FlattenResult r = flattenGraphsOf(in, {examplesLibraries()});
    const Element& root = r.document->root;
    const Element* g = root.findChild("G");
    REQUIRE(g);
    // t, t2 and top, the studio_tint inside each `two`, and the one inside NG_two itself (graphs in the
    // document are flattened too; NG_two is then dropped, unused).
    CHECK(r.graphsFlattened == 6);
    CHECK(countOf(root, "two") == 0);
    CHECK(countOf(root, "studio_tint") == 0);
    // Custom definitions are all unused now.
    CHECK(countOf(root, "nodedef") == 0);
    CHECK(root.childElements("nodegraph").size() == 1);
    // The existing t_m keeps its name; the graph's m in instance t gets the next free one.
    REQUIRE(g->findChild("t_m"));
    CHECK(g->findChild("t_m")->category == "constant");
    REQUIRE(g->findChild("t_m_2"));
    CHECK(g->findChild("t_m_2")->category == "multiply");
    CHECK(g->findChild("t2_m"));
    // Nested: t's studio_tint node "t_t" was flattened into t_t_tinted and t_t_faded.
    CHECK(g->findChild("t_t_tinted"));
    CHECK(g->findChild("t_t_faded"));
    // Interface inputs: t's b is connected to x; t2's a takes its value; t's a takes the nodedef default.
    CHECK(g->findChild("t_m_2")->findChild("in2")->attribute("nodename") == "x");
    CHECK(g->findChild("t_m_2")->findChild("in1")->attribute("value") == "0.2, 0.3, 0.4");
    CHECK(g->findChild("t2_m")->findChild("in1")->attribute("value") == "1, 0.5, 0.25");
    // defaultgeomprop: one texcoord node for the container.
    CHECK(countOf(*g, "texcoord") == 2);  // tc and the one made for UV0
    // Outputs: o2 is the interface input b itself, so sum.in1 is connected to x, and sum.in2 holds t2's 2.0.
    CHECK(g->findChild("sum")->findChild("in1")->attribute("nodename") == "x");
    CHECK(g->findChild("sum")->findChild("in2")->attribute("value") == "2.0");
    CHECK_FALSE(g->findChild("sum")->findChild("in1")->hasAttribute("output"));
    CHECK(g->findChild("c")->attribute("nodename") == "t_t_faded");
    // Every name in the graph is unique.
    std::set<std::string> names;
    for (const Element* c : g->childElements()) CHECK_MESSAGE(names.insert(std::string(c->name())).second, c->name());
    // The top-level instance, connected to a nodegraph output, is flattened at the document root.
    CHECK(root.findChild("top_faded"));
    CHECK(root.findChild("topout")->attribute("nodename") == "top_faded");
}

TEST_CASE("flatten graphs: every output evaluates the same before and after") {
    TempTree tree;
    tree.write("custom.mtlx", kCustomLibrary);
    fs::path in = tree.write("m.mtlx", kDocument);
    FlattenResult r = flattenGraphsOf(in, {examplesLibraries()});
    checkSameEvaluation(in, {examplesLibraries()}, *r.document, {"G/c", "G/c2", "G/f", "topout"});
}

TEST_CASE("flatten graphs: the studiolib brick wall evaluates the same, and needs only the core libraries") {
    fs::path in = examplesLibraries() / "studiolib/studiolib_mtls.mtlx";
    FlattenResult r = flattenGraphsOf(in, {});
    const Element& root = r.document->root;
    // studio_plastic is a shader node implemented by a graph too: it is flattened into a standard_surface.
    CHECK(countOf(root, "studio_plastic") == 0);
    CHECK(countOf(root, "nodedef") == 0);
    // Every remaining node resolves among the core libraries alone.
    FlattenDefinitions defs(*r.document, embedded());
    std::function<void(const Element&)> check = [&](const Element& e) {
        for (const Element* c : e.childElements()) {
            if (c->category == "nodegraph") {
                check(*c);
                continue;
            }
            if (c->category == "input" || c->category == "output") continue;
            std::string why;
            FlattenDefinitions::Found found = defs.nodedefFor(*c, why);
            CHECK_MESSAGE(found.nodedef, c->name() << ": " << why);
            if (found.nodedef) CHECK_MESSAGE(defs.isCore(found), c->name());
        }
    };
    check(root);
    checkSameEvaluation(in, {}, *r.document, {"NG_brickwall_pattern/base_color"});
}

TEST_CASE("flatten graphs: a graph that instantiates its own nodedef is an error, not a hang") {
    TempTree tree;
    fs::path in = tree.write("m.mtlx", mtlx(
        "  <nodedef name=\"ND_loop\" node=\"loop\"><output name=\"out\" type=\"float\" /></nodedef>\n"
        "  <nodegraph name=\"NG_loop\" nodedef=\"ND_loop\"><loop name=\"again\" type=\"float\" /><output name=\"out\" type=\"float\" nodename=\"again\" /></nodegraph>\n"
        "  <loop name=\"l\" type=\"float\" />\n"));
    FlattenOptions options;
    options.flattenGraphs = true;
    FlattenResult r = flatten(in, {}, options);
    CHECK_FALSE(r.document);
    bool found = false;
    for (const Diagnostic& d : r.diagnostics)
        if (d.code == "flatten/recursive") {
            found = true;
            CHECK(d.location.line >= 3);
        }
    CHECK(found);
}

TEST_CASE("flatten graphs: a custom node with only a native implementation is kept with its definitions") {
    TempTree tree;
    tree.write("src/f.glsl", "void f() {}");
    fs::path in = tree.write("src/m.mtlx", mtlx(
        "  <nodedef name=\"ND_native\" node=\"native\"><output name=\"out\" type=\"float\" /></nodedef>\n"
        "  <implementation name=\"IM_native\" nodedef=\"ND_native\" file=\"f.glsl\" function=\"f\" target=\"genglsl\" />\n"
        "  <native name=\"n\" type=\"float\" />\n"));
    FlattenOptions options;
    options.flattenGraphs = true;
    FlattenResult r = flatten(in, {}, options);
    REQUIRE(r.document);
    CHECK(r.document->root.findChild("n"));
    CHECK(r.document->root.findChild("ND_native"));
    CHECK(r.document->root.findChild("IM_native"));
    bool warned = false;
    for (const Diagnostic& d : r.diagnostics) warned = warned || d.code == "flatten/no-graph";
    CHECK(warned);
}

TEST_CASE("core libraries: stdlib, pbrlib and bxdf, by folder") {
    CHECK(isCoreLibraryFile("libraries/stdlib/stdlib_defs.mtlx"));
    CHECK(isCoreLibraryFile("/x/pbrlib/genglsl/pbrlib_genglsl_impl.mtlx"));
    CHECK(isCoreLibraryFile("bxdf/standard_surface.mtlx"));
    CHECK_FALSE(isCoreLibraryFile("studiolib/studiolib_defs.mtlx"));
    CHECK_FALSE(isCoreLibraryFile("stdlib_defs.mtlx"));
    CHECK_FALSE(isCoreLibraryFile("targets/genglsl.mtlx"));
}

TEST_CASE("flatten graphs: the instance's tokens name the graph's files, found beside the library") {
    TempTree tree;
    tree.write("lib/maps/oak.png", "oak");
    tree.write("lib/maps/pine.png", "pine");
    tree.write("lib/woodlib.mtlx", mtlx(
        "  <nodedef name=\"ND_wood\" node=\"wood\">\n"
        "    <token name=\"species\" type=\"string\" value=\"pine\" />\n"
        "    <output name=\"out\" type=\"color3\" />\n"
        "  </nodedef>\n"
        "  <nodegraph name=\"NG_wood\" nodedef=\"ND_wood\">\n"
        "    <image name=\"img\" type=\"color3\"><input name=\"file\" type=\"filename\" value=\"maps/[species].png\" /></image>\n"
        "    <output name=\"out\" type=\"color3\" nodename=\"img\" />\n"
        "  </nodegraph>\n"));
    fs::path in = tree.write("doc/m.mtlx", mtlx(
        "  <xi:include href=\"../lib/woodlib.mtlx\" />\n"
        "  <wood name=\"w1\" type=\"color3\"><token name=\"species\" type=\"string\" value=\"oak\" /></wood>\n"
        "  <wood name=\"w2\" type=\"color3\" />\n"));
    FlattenOptions options;
    options.flattenGraphs = true;
    FlattenResult r = flatten(in, {}, options);
    INFO(errorsOf(r.diagnostics));
    REQUIRE(r.document);
    CHECK_FALSE(hasErrors(r.diagnostics));
    for (const Diagnostic& d : r.diagnostics) CHECK_MESSAGE(d.code != "flatten/missing-file", formatDiagnostic(d));
    std::string text = flattenToFile(in, tree / "doc/flat.mtlx", {}, options);
    CHECK(text.find("value=\"../lib/maps/oak.png\"") != std::string::npos);
    CHECK(text.find("value=\"../lib/maps/pine.png\"") != std::string::npos);
    CHECK(text.find("[species]") == std::string::npos);
}

TEST_CASE("flatten graphs: a defaultgeomprop naming a library's geompropdef becomes the node it declares") {
    // nprlib's facingratio defaults its viewdirection input to Vworld, a <geompropdef> of nprlib (not one of
    // the P/N/T/B names), which declares a viewdirection node in world space.
    TempTree tree;
    fs::path in = tree.write("m.mtlx", mtlx("  <facingratio name=\"f\" type=\"float\" />\n"
                                            "  <output name=\"out\" type=\"float\" nodename=\"f\" />\n"));
    FlattenResult r = flattenGraphsOf(in, {});
    const Element& root = r.document->root;
    CHECK(countOf(root, "facingratio") == 0);
    REQUIRE(countOf(root, "viewdirection") == 1);
    const Element* view = nullptr;
    for (const Element* e : root.childElements("viewdirection")) view = e;
    REQUIRE(view);
    REQUIRE(view->findChild("space"));
    CHECK(view->findChild("space")->attribute("value") == "world");
    CHECK(countOf(root, "normal") == 1);  // Nworld, the normal input's default
}
