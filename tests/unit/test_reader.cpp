#include <doctest/doctest.h>

#include <string>

#include "mxkit/io/reader.h"
#include "mxkit/io/writer.h"

using namespace mxkit;

namespace {

ReadResult read(const std::string& text) { return readDocumentFromString(text, "test.mtlx"); }

const Diagnostic* firstError(const ReadResult& r) {
    for (const Diagnostic& d : r.diagnostics)
        if (d.severity == Severity::Error) return &d;
    return nullptr;
}

}  // namespace

TEST_CASE("elements and attributes carry file, line and column") {
    ReadResult r = read("<?xml version=\"1.0\"?>\n"
                        "<materialx version=\"1.39\">\n"
                        "  <nodedef name=\"ND_a\" node=\"a\">\n"
                        "\t<input name=\"in\"  type=\"float\" value=\"0.5\"/>\n"
                        "  </nodedef>\n"
                        "</materialx>\n");
    REQUIRE(r.document);
    const Element& root = r.document->root;
    CHECK(root.location.str() == "test.mtlx:2:1");
    const Element* nd = root.findChild("ND_a");
    REQUIRE(nd);
    CHECK(nd->location.line == 3);
    CHECK(nd->location.column == 3);
    CHECK(nd->findAttribute("node")->location.column == 24);
    const Element* in = nd->findChild("in");
    REQUIRE(in);
    CHECK(in->location.line == 4);
    CHECK(in->location.column == 2);
    CHECK(in->findAttribute("type")->location.column == 20);
    CHECK(in->attribute("value") == "0.5");
}

TEST_CASE("columns count characters, not bytes") {
    ReadResult r = read("<materialx version=\"1.39\"><!-- é€ --><nodedef name=\"x\"/></materialx>");
    REQUIRE(r.document);
    const Element* nd = r.document->root.findChild("x");
    REQUIRE(nd);
    CHECK(nd->location.column == 38);
}

TEST_CASE("attributes keep their document order and comments are kept") {
    ReadResult r = read("<materialx version=\"1.39\"><!-- a comment --><input type=\"float\" name=\"z\" value=\"1\"/></materialx>");
    REQUIRE(r.document);
    const auto& kids = r.document->root.children;
    REQUIRE(kids.size() == 2);
    CHECK(kids[0].isComment());
    CHECK(kids[0].text == " a comment ");
    REQUIRE(kids[1].attributes.size() == 3);
    CHECK(kids[1].attributes[0].name == "type");
    CHECK(kids[1].attributes[1].name == "name");
}

TEST_CASE("malformed XML is an error at its line and column") {
    ReadResult r = read("<materialx version=\"1.39\">\n  <nodedef name=\"x\">\n  </nodegraph>\n</materialx>\n");
    CHECK_FALSE(r.document);
    const Diagnostic* e = firstError(r);
    REQUIRE(e);
    CHECK(e->code == "xml/syntax");
    CHECK(e->location.line == 3);
}

TEST_CASE("hostile input is refused with a clear error") {
    SUBCASE("empty") {
        ReadResult r = read("");
        REQUIRE(firstError(r));
        CHECK(firstError(r)->code == "xml/empty");
    }
    SUBCASE("binary garbage") {
        std::string garbage;
        for (int i = 0; i < 4096; ++i) garbage += static_cast<char>((i * 7919) & 0xFF);
        ReadResult r = read(garbage);
        CHECK_FALSE(r.document);
        REQUIRE(firstError(r));
    }
    SUBCASE("truncated") {
        ReadResult r = read("<materialx version=\"1.39\"><nodedef name=\"x\" node=");
        CHECK_FALSE(r.document);
        CHECK(firstError(r)->code == "xml/syntax");
    }
    SUBCASE("invalid UTF-8 is located") {
        ReadResult r = read("<materialx version=\"1.39\">\n<input name=\"a\" value=\"\xC3\x28\"/></materialx>");
        CHECK_FALSE(r.document);
        REQUIRE(firstError(r));
        CHECK(firstError(r)->code == "xml/encoding");
        CHECK(firstError(r)->location.line == 2);
        CHECK(firstError(r)->location.column == 24);
    }
    SUBCASE("not MaterialX") {
        ReadResult r = read("<html><body/></html>");
        CHECK_FALSE(r.document);
        CHECK(firstError(r)->code == "xml/not-materialx");
    }
    SUBCASE("100,000 nested elements hit the depth limit, without recursion") {
        std::string deep = "<materialx version=\"1.39\">";
        for (int i = 0; i < 100000; ++i) deep += "<a>";
        for (int i = 0; i < 100000; ++i) deep += "</a>";
        deep += "</materialx>";
        ReadResult r = read(deep);
        CHECK_FALSE(r.document);
        REQUIRE(firstError(r));
        CHECK(firstError(r)->code == "xml/too-deep");
    }
    SUBCASE("entity expansion DOCTYPE is not expanded") {
        std::string lol = "<?xml version=\"1.0\"?>\n<!DOCTYPE lolz [<!ENTITY lol \"lol\">"
                          "<!ENTITY lol2 \"&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;\">"
                          "<!ENTITY lol3 \"&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;\">]>\n"
                          "<materialx version=\"1.39\"><input name=\"a\" type=\"string\" value=\"&lol3;\"/></materialx>";
        ReadResult r = read(lol);
        REQUIRE(r.document);
        CHECK(r.document->root.findChild("a")->attribute("value").size() < 16);
        bool warned = false;
        for (const Diagnostic& d : r.diagnostics) warned |= d.code == "xml/doctype";
        CHECK(warned);
    }
    SUBCASE("a huge attribute") {
        std::string big(8 << 20, 'x');
        ReadResult r = read("<materialx version=\"1.39\"><input name=\"a\" type=\"string\" value=\"" + big + "\"/></materialx>");
        REQUIRE(r.document);
        CHECK(r.document->root.findChild("a")->attribute("value").size() == big.size());
    }
}

TEST_CASE("lenient constructs are accepted and recorded") {
    SUBCASE("a raw < in an attribute value") {
        ReadResult r = read("<materialx version=\"1.39\">\n  <input name=\"file\" type=\"filename\" value=\"grid.<UDIM>.png\"/>\n</materialx>");
        REQUIRE(r.document);
        CHECK(r.document->root.findChild("file")->attribute("value") == "grid.<UDIM>.png");
        REQUIRE(r.document->leniencies.size() == 1);
        CHECK(r.document->leniencies[0].code == "xml/raw-lt-in-attribute");
        CHECK(r.document->leniencies[0].location.line == 2);
        CHECK(r.document->leniencies[0].location.column == 50);
    }
    SUBCASE("an escaped &lt; is not a leniency") {
        ReadResult r = read("<materialx version=\"1.39\"><input name=\"file\" value=\"grid.&lt;UDIM&gt;.png\"/></materialx>");
        REQUIRE(r.document);
        CHECK(r.document->root.findChild("file")->attribute("value") == "grid.<UDIM>.png");
        CHECK(r.document->leniencies.empty());
    }
    SUBCASE("xi: without its namespace declaration") {
        ReadResult r = read("<materialx version=\"1.39\">\n<xi:include href=\"a.mtlx\"/></materialx>");
        REQUIRE(r.document);
        REQUIRE(r.document->leniencies.size() == 1);
        CHECK(r.document->leniencies[0].code == "xml/undeclared-xinclude-prefix");
        CHECK(r.document->xincludePrefix == "xi");
    }
    SUBCASE("another prefix bound to the XInclude namespace") {
        ReadResult r = read("<materialx version=\"1.39\" xmlns:inc=\"http://www.w3.org/2001/XInclude\"><inc:include href=\"a.mtlx\"/></materialx>");
        REQUIRE(r.document);
        CHECK(r.document->xincludePrefix == "inc");
        CHECK(r.document->leniencies.empty());
    }
}

TEST_CASE("writer: escapes, keeps comments and order, and reads back equal") {
    ReadResult r = read("<materialx version=\"1.39\"><!-- keep --><nodegraph name=\"g\"><input name=\"s\" type=\"string\" "
                        "value=\"a &amp; b &quot;c&quot; &lt;d&gt;\"/></nodegraph></materialx>");
    REQUIRE(r.document);
    std::string text = writeDocumentToString(*r.document).text;
    CHECK(text.find("<!-- keep -->") != std::string::npos);
    CHECK(text.find("value=\"a &amp; b &quot;c&quot; &lt;d&gt;\"") != std::string::npos);
    CHECK(text.find("  <nodegraph name=\"g\">\n    <input") != std::string::npos);
    ReadResult again = read(text);
    REQUIRE(again.document);
    CHECK(again.document->root.sameContent(r.document->root));
}

TEST_CASE("writer: text content reads back unchanged") {
    ReadResult r = read("<materialx version=\"1.39\"><implementation name=\"i\">  some\n text  <x/></implementation></materialx>");
    REQUIRE(r.document);
    ReadResult again = read(writeDocumentToString(*r.document).text);
    REQUIRE(again.document);
    CHECK(again.document->root.sameContent(r.document->root));
}
