#include <doctest/doctest.h>

#include "temp_tree.h"

#include <fstream>
#include <string>

#include "mxkit/resolve/loader.h"

using namespace mxkit;
namespace fs = std::filesystem;

namespace {

using mxkit_test::TempTree;

// A document whose body is the given lines, one per line, starting on line 2.
std::string mtlx(const std::string& body, const std::string& rootAttributes = {}) {
    return "<materialx version=\"1.39\"" + rootAttributes + ">\n" + body + "</materialx>\n";
}
std::string include(const std::string& href) { return "  <xi:include href=\"" + href + "\"/>\n"; }
std::string nodedef(const std::string& name) { return "  <nodedef name=\"" + name + "\" node=\"n\"/>\n"; }

const Diagnostic* find(const LoadResult& r, const std::string& code) {
    for (const Diagnostic& d : r.diagnostics)
        if (d.code == code) return &d;
    return nullptr;
}

std::size_t count(const LoadResult& r, const std::string& code) {
    std::size_t n = 0;
    for (const Diagnostic& d : r.diagnostics) n += d.code == code;
    return n;
}

std::string fileOf(const SourceLocation& location) { return fs::path(location.path()).filename().string(); }

// Which of several same-named files an include picked: each names its nodedef after its folder.
std::string pickedFrom(const LoadResult& r) {
    for (const Element* e : r.document->root.childElements("nodedef")) return std::string(e->name());
    return "(none)";
}

}  // namespace

TEST_CASE("nested includes bring elements in, each located in its own file") {
    TempTree t;
    t.write("a.mtlx", mtlx(nodedef("ND_a") + include("b.mtlx")));
    t.write("b.mtlx", mtlx("\n" + nodedef("ND_b") + include("sub/c.mtlx")));
    t.write("sub/c.mtlx", mtlx("\n\n" + nodedef("ND_c")));
    LoadResult r = loadDocument(t / "a.mtlx", SearchPath());
    REQUIRE(r.document);
    CHECK(r.diagnostics.empty());
    const Element& root = r.document->root;
    CHECK(root.childElements("xi:include").empty());
    const Element* a = root.findChild("ND_a");
    const Element* b = root.findChild("ND_b");
    const Element* c = root.findChild("ND_c");
    REQUIRE(a);
    REQUIRE(b);
    REQUIRE(c);
    CHECK(fileOf(a->location) == "a.mtlx");
    CHECK(a->location.line == 2);
    CHECK(fileOf(b->location) == "b.mtlx");
    CHECK(b->location.line == 3);
    CHECK(fileOf(c->location) == "c.mtlx");
    CHECK(c->location.line == 4);
    // Elements keep the order the includes give them.
    std::vector<const Element*> order = root.childElements("nodedef");
    REQUIRE(order.size() == 3);
    CHECK(order[0] == a);
    CHECK(order[1] == b);
    CHECK(order[2] == c);
    CHECK(r.files.size() == 3);
}

TEST_CASE("an include is looked up beside the including file, then --path, MATERIALX_SEARCH_PATH, libraries") {
    TempTree t;
    // sub/b.mtlx includes "x.mtlx": its own folder comes first, not the top document's.
    t.write("doc/a.mtlx", mtlx(include("sub/b.mtlx")));
    t.write("doc/sub/b.mtlx", mtlx(include("x.mtlx")));
    const char* folders[] = {"doc/sub", "p1", "p2", "e1", "e2", "lib1", "lib2"};
    for (const char* folder : folders) t.write(std::string(folder) + "/x.mtlx", mtlx(nodedef(folder)));
    t.write("doc/x.mtlx", mtlx(nodedef("top document's folder")));  // never the right answer here

    SearchPath sp;
    sp.addPath(t / "p1");
    sp.addPath(t / "p2");
    sp.addEnvironment((t / "e1").string() + SearchPath::environmentSeparator() + (t / "e2").string());
    sp.addLibraryRoot(t / "lib1");
    sp.addLibraryRoot(t / "lib2");
    REQUIRE(sp.entries().size() == 6);
    CHECK(sp.entries()[2].origin == "MATERIALX_SEARCH_PATH");
    CHECK(sp.entries()[3].directory == t / "e2");

    // Remove the winner each time: the next one in order takes over.
    for (const char* expected : folders) {
        CAPTURE(expected);
        LoadResult r = loadDocument(t / "doc/a.mtlx", sp);
        REQUIRE(r.document);
        CHECK(r.diagnostics.empty());
        CHECK(pickedFrom(r) == expected);
        fs::remove(t / (std::string(expected) + "/x.mtlx"));
    }
    LoadResult none = loadDocument(t / "doc/a.mtlx", sp);
    CHECK(find(none, "xinclude/unresolved"));
}

TEST_CASE("MATERIALX_SEARCH_PATH entries split on the separator, skipping empty ones") {
    SearchPath sp;
    std::string sep(1, SearchPath::environmentSeparator());
    sp.addEnvironment(sep + "one" + sep + sep + "two" + sep);
    std::vector<SearchPathEntry> entries = sp.entries();
    REQUIRE(entries.size() == 2);
    CHECK(entries[0].directory == "one");
    CHECK(entries[1].directory == "two");
    SearchPath empty;
    empty.addEnvironment("");
    CHECK(empty.entries().empty());
}

TEST_CASE("a missing include is an error at the include element") {
    TempTree t;
    t.write("a.mtlx", mtlx(nodedef("ND_a") + "    <xi:include href=\"nowhere.mtlx\"/>\n"));
    LoadResult r = loadDocument(t / "a.mtlx", SearchPath());
    REQUIRE(r.document);
    const Diagnostic* d = find(r, "xinclude/unresolved");
    REQUIRE(d);
    CHECK(d->severity == Severity::Error);
    CHECK(fileOf(d->location) == "a.mtlx");
    CHECK(d->location.line == 3);
    CHECK(d->location.column == 5);  // of the element's "<"
    CHECK(d->message.find("nowhere.mtlx") != std::string::npos);
    CHECK(r.document->root.findChild("ND_a"));
}

TEST_CASE("an include without href is an error") {
    TempTree t;
    t.write("a.mtlx", mtlx("  <xi:include/>\n"));
    LoadResult r = loadDocument(t / "a.mtlx", SearchPath());
    REQUIRE(r.document);
    const Diagnostic* d = find(r, "xinclude/missing-href");
    REQUIRE(d);
    CHECK(d->severity == Severity::Error);
    CHECK(d->location.line == 2);
    CHECK(r.document->root.childElements().empty());
}

TEST_CASE("a document that includes itself is a cycle") {
    TempTree t;
    t.write("a.mtlx", mtlx(nodedef("ND_a") + include("a.mtlx")));
    LoadResult r = loadDocument(t / "a.mtlx", SearchPath());
    REQUIRE(r.document);
    const Diagnostic* d = find(r, "xinclude/cycle");
    REQUIRE(d);
    CHECK(d->severity == Severity::Error);
    CHECK(d->message.find("a.mtlx -> a.mtlx") != std::string::npos);
    CHECK(d->location.line == 3);
    CHECK(r.document->root.childElements("nodedef").size() == 1);
}

TEST_CASE("a three-file cycle names the chain and points at each include") {
    TempTree t;
    t.write("a.mtlx", mtlx(include("b.mtlx")));
    t.write("b.mtlx", mtlx("\n" + include("c.mtlx")));
    t.write("c.mtlx", mtlx("\n\n" + include("a.mtlx") + nodedef("ND_c")));
    LoadResult r = loadDocument(t / "a.mtlx", SearchPath());
    REQUIRE(r.document);
    REQUIRE(count(r, "xinclude/cycle") == 1);
    const Diagnostic* d = find(r, "xinclude/cycle");
    CHECK(d->message.find("a.mtlx -> b.mtlx -> c.mtlx -> a.mtlx") != std::string::npos);
    CHECK(fileOf(d->location) == "c.mtlx");
    CHECK(d->location.line == 4);
    REQUIRE(d->related.size() == 2);
    CHECK(fileOf(d->related[0].location) == "a.mtlx");
    CHECK(d->related[0].location.line == 2);
    CHECK(fileOf(d->related[1].location) == "b.mtlx");
    CHECK(d->related[1].location.line == 3);
    // What the cycle does not repeat is still brought in.
    CHECK(r.document->root.findChild("ND_c"));
}

TEST_CASE("a file included twice is taken once, with a note") {
    TempTree t;
    t.write("a.mtlx", mtlx(include("b.mtlx") + include("c.mtlx") + include("b.mtlx")));
    t.write("b.mtlx", mtlx(nodedef("ND_b")));
    t.write("c.mtlx", mtlx(include("b.mtlx") + nodedef("ND_c")));
    LoadResult r = loadDocument(t / "a.mtlx", SearchPath());
    REQUIRE(r.document);
    CHECK_FALSE(hasErrors(r.diagnostics));
    CHECK(r.document->root.childElements("nodedef").size() == 2);
    CHECK(count(r, "xinclude/repeated") == 2);
    const Diagnostic* d = find(r, "xinclude/repeated");
    REQUIRE(d);
    CHECK(d->severity == Severity::Note);
    CHECK(fileOf(d->location) == "c.mtlx");
}

TEST_CASE("includes nested deeper than the limit are an error") {
    TempTree t;
    for (int i = 0; i < 5; ++i)
        t.write("f" + std::to_string(i) + ".mtlx",
                mtlx(nodedef("ND_" + std::to_string(i)) + (i < 4 ? include("f" + std::to_string(i + 1) + ".mtlx") : "")));
    LoadOptions options;
    options.maxIncludeDepth = 3;
    LoadResult r = loadDocument(t / "f0.mtlx", SearchPath(), options);
    REQUIRE(r.document);
    const Diagnostic* d = find(r, "xinclude/too-deep");
    REQUIRE(d);
    CHECK(d->severity == Severity::Error);
    CHECK(fileOf(d->location) == "f3.mtlx");
    // Three levels of includes are allowed: f1, f2 and f3 come in, f4 does not.
    CHECK(r.document->root.findChild("ND_3"));
    CHECK_FALSE(r.document->root.findChild("ND_4"));

    LoadResult unlimited = loadDocument(t / "f0.mtlx", SearchPath());
    CHECK(unlimited.diagnostics.empty());
    CHECK(unlimited.document->root.childElements("nodedef").size() == 5);
}

TEST_CASE("a syntax error in an included file is reported there, with where it was included") {
    TempTree t;
    t.write("a.mtlx", mtlx(nodedef("ND_a") + include("bad.mtlx")));
    t.write("bad.mtlx", "<materialx version=\"1.39\">\n  <nodedef name=\"x\">\n  <oops\n</materialx>\n");
    LoadResult r = loadDocument(t / "a.mtlx", SearchPath());
    REQUIRE(r.document);
    const Diagnostic* d = nullptr;
    for (const Diagnostic& x : r.diagnostics)
        if (x.severity == Severity::Error) d = &x;
    REQUIRE(d);
    CHECK(fileOf(d->location) == "bad.mtlx");
    CHECK(d->location.line >= 3);
    REQUIRE(d->related.size() == 1);
    CHECK(d->related[0].message == "included from here");
    CHECK(fileOf(d->related[0].location) == "a.mtlx");
    CHECK(d->related[0].location.line == 3);
    CHECK(r.document->root.findChild("ND_a"));
}

TEST_CASE("an included root's colorspace, namespace, fileprefix and geomprefix go to its children that lack them") {
    TempTree t;
    t.write("a.mtlx", mtlx(include("b.mtlx"), " colorspace=\"acescg\" fileprefix=\"top/\""));
    t.write("b.mtlx", mtlx("  <!-- a comment -->\n" + nodedef("ND_plain") +
                               "  <nodedef name=\"ND_own\" node=\"n\" colorspace=\"srgb_texture\" fileprefix=\"own/\"/>\n",
                           " colorspace=\"lin_rec709\" namespace=\"ns\" fileprefix=\"maps/\" geomprefix=\"/b\""));
    LoadResult r = loadDocument(t / "a.mtlx", SearchPath());
    REQUIRE(r.document);
    CHECK(r.diagnostics.empty());
    const Element& root = r.document->root;
    CHECK(root.attribute("colorspace") == "acescg");
    CHECK_FALSE(root.hasAttribute("namespace"));
    const Element* plain = root.findChild("ND_plain");
    const Element* own = root.findChild("ND_own");
    REQUIRE(plain);
    REQUIRE(own);
    CHECK(plain->attribute("colorspace") == "lin_rec709");
    CHECK(plain->attribute("namespace") == "ns");
    CHECK(plain->attribute("fileprefix") == "maps/");
    CHECK(plain->attribute("geomprefix") == "/b");
    CHECK(own->attribute("colorspace") == "srgb_texture");
    CHECK(own->attribute("namespace") == "ns");
    CHECK(own->attribute("fileprefix") == "own/");
    CHECK(root.attribute("fileprefix") == "top/");
    CHECK_FALSE(root.hasAttribute("geomprefix"));
    REQUIRE(!root.children.empty());
    CHECK(root.children.front().isComment());
    CHECK(root.children.front().attributes.empty());
}

TEST_CASE("any prefix bound to the XInclude namespace marks includes") {
    TempTree t;
    t.write("a.mtlx", mtlx("  <inc:include href=\"b.mtlx\"/>\n  <xi:include href=\"nowhere.mtlx\"/>\n",
                           " xmlns:inc=\"http://www.w3.org/2001/XInclude\""));
    t.write("b.mtlx", mtlx(nodedef("ND_b")));
    LoadResult r = loadDocument(t / "a.mtlx", SearchPath());
    REQUIRE(r.document);
    CHECK(r.document->xincludePrefix == "inc");
    CHECK(r.document->root.findChild("ND_b"));
    CHECK(r.document->root.childElements("inc:include").empty());
    // With the namespace bound to inc, xi:include is just an unknown element, not an include.
    CHECK(r.document->root.childElements("xi:include").size() == 1);
    CHECK_FALSE(find(r, "xinclude/unresolved"));
}

TEST_CASE("an included file's elements are read with its own XInclude prefix, not the includer's") {
    TempTree t;
    t.write("a.mtlx", mtlx(include("b.mtlx")));
    // Below the root as well as at it, since an include may stand anywhere.
    t.write("b.mtlx", mtlx("  <inc:include href=\"c.mtlx\"/>\n  <xi:include href=\"nowhere.mtlx\"/>\n"
                           "  <nodegraph name=\"g\"><xi:include href=\"nowhere.mtlx\"/></nodegraph>\n",
                           " xmlns:inc=\"http://www.w3.org/2001/XInclude\""));
    t.write("c.mtlx", mtlx(nodedef("ND_c")));
    LoadResult r = loadDocument(t / "a.mtlx", SearchPath());
    REQUIRE(r.document);
    CHECK(r.document->root.findChild("ND_c"));
    // In b.mtlx, xi: is not bound to XInclude: its xi:include is an unknown element, kept as it is.
    CHECK_FALSE(find(r, "xinclude/unresolved"));
    CHECK(r.document->root.childElements("xi:include").size() == 1);
    const Element* g = r.document->root.findChild("g");
    REQUIRE(g);
    CHECK(g->childElements("xi:include").size() == 1);
}

TEST_CASE("a legacy document's upgrade reaches what it includes, as MaterialX upgrades after importing") {
    // MaterialX reads an included file (upgrading it from its own version), imports it, then upgrades the
    // whole document from the document's version: the 1.38 -> 1.39 step turns the included file's
    // channels= into a swizzle node though that file says 1.39. So does the 1.39 file b.mtlx, included
    // by the 1.38 a.mtlx, included by the 1.39 top.mtlx.
    TempTree t;
    const std::string add = "  <constant name=\"k\" type=\"color3\"/>\n"
                            "  <add name=\"sum\" type=\"color3\"><input name=\"in1\" type=\"color3\" nodename=\"k\" "
                            "channels=\"bgr\"/></add>\n";
    t.write("top.mtlx", mtlx(include("a.mtlx")));
    t.write("a.mtlx", "<materialx version=\"1.38\">\n" + include("b.mtlx") + "</materialx>\n");
    t.write("b.mtlx", mtlx(add));
    LoadResult r = loadDocument(t / "top.mtlx", SearchPath());
    REQUIRE(r.document);
    const Element* sum = r.document->root.findChild("sum");
    REQUIRE(sum);
    const Element* in1 = sum->findChild("in1");
    REQUIRE(in1);
    CHECK_FALSE(in1->hasAttribute("channels"));
    CHECK(in1->attribute("nodename") != "k");
    // A 1.39 document's own includes are not upgraded again.
    LoadResult direct = loadDocument(t / "b.mtlx", SearchPath());
    REQUIRE(direct.document);
    CHECK(direct.document->root.findChild("sum")->findChild("in1")->hasAttribute("channels"));
}
