// Positions across the protocol (lsp/positions.h, lsp/locations.h): LSP's UTF-16 columns against mxkit's
// code-point columns, the ranges diagnostics get, and file:// URIs both ways.

#include <doctest/doctest.h>

#include <memory>

#include "mxkit/io/reader.h"
#include "mxkit/lsp/locations.h"
#include "mxkit/lsp/positions.h"

using namespace mxkit;
using namespace mxkit::lsp;

TEST_CASE("lsp positions: UTF-16 columns on a line with two-, three- and four-byte characters") {
    // "ä" is one UTF-16 unit in two bytes, "€" one in three, "𝄞" two in four.
    std::string text = "ab\n<x a=\"ä€𝄞\" b=\"1\"/>\r\nlast";
    TextLines lines(text);
    REQUIRE(lines.lineCount() == 3);
    std::size_t b = text.find("b=");
    Position p = lines.positionOf(b);
    CHECK(p.line == 1);
    CHECK(p.character == 12);  // <x a=" is 6, then 1 + 1 + 2 for the characters, then "\" " is 2
    CHECK(lines.offsetOf(p) == b);
    // A position inside the surrogate pair of "𝄞" does not split it.
    std::size_t clef = text.find("𝄞");
    CHECK(lines.offsetOf({1, 9}) == clef + 4);
    // Past the line's end is its end, before "\r\n".
    CHECK(lines.offsetOf({1, 500}) == text.find("\r\n"));
    CHECK(lines.offsetOf({9, 0}) == text.size());
    // The reader's code-point columns land on the same bytes.
    std::string source = "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n  <nodedef name=\"ND_ä€𝄞\" node=\"x\"/>\n</materialx>\n";
    ReadResult read = readDocumentFromString(source, "t.mtlx");
    REQUIRE(read.document);
    const Element& nodedef = *read.document->root.childElements().front();
    const Attribute& node = *nodedef.findAttribute("node");
    TextLines sourceLines(source);
    CHECK(sourceLines.offsetOfLocation(node.location.line, node.location.column) == source.find("node="));
    Range range = rangeOf(sourceLines, node.location);
    CHECK(range.start == Position{2, 26});
    CHECK(range.end == Position{2, 34});  // node="x"
}

TEST_CASE("lsp positions: the range of a location is its tag, attribute, comment or line") {
    std::string text = "<materialx>\n  <image name=\"i\" file=\"a b.png\"/>\n  <!-- note -->\n</materialx>\n";
    TextLines lines(text);
    auto file = std::make_shared<std::string>("t.mtlx");
    CHECK(rangeOf(lines, {file, 2, 3}).start == Position{1, 2});
    CHECK(rangeOf(lines, {file, 2, 3}).end == Position{1, 8});     // "<image"
    CHECK(rangeOf(lines, {file, 2, 19}).end == Position{1, 32});   // file="a b.png"
    CHECK(rangeOf(lines, {file, 3, 3}).end == Position{2, 15});    // the whole comment
    CHECK(rangeOf(lines, {file, 2, 0}).end == Position{1, 34});    // no column: the line
    CHECK(rangeOf(lines, {file, 0, 0}).end == Position{0, 0});     // nothing known: the start
}

TEST_CASE("lsp locations: file URIs are percent-encoded and decoded") {
    CHECK(uriOf("/tmp/edge #1 ä.mtlx") == "file:///tmp/edge%20%231%20%C3%A4.mtlx");
    REQUIRE(pathOfUri("file:///tmp/edge%20%231%20%C3%A4.mtlx"));
    CHECK(pathOfUri("file:///tmp/edge%20%231%20%C3%A4.mtlx")->string() == "/tmp/edge #1 ä.mtlx");
    CHECK(pathOfUri("file://localhost/a/b.mtlx")->string() == "/a/b.mtlx");
    CHECK_FALSE(pathOfUri("untitled:Untitled-1"));
    CHECK_FALSE(pathOfUri("file://server/share/a.mtlx"));
    CHECK_FALSE(pathOfUri("file:///a%00b"));
}
