// What an element inherits (semantics/inheritance.h) and which file a filename names
// (semantics/file_reference.h): ancestors, included roots, an element's own attribute winning, tokens,
// fileprefix, the search path's order, UDIM tiles, and no working-folder fallback.
#include <doctest/doctest.h>

#include "element_path.h"
#include "temp_tree.h"

#include <string>

#include "mxkit/resolve/loader.h"
#include "mxkit/semantics/file_reference.h"
#include "mxkit/semantics/inheritance.h"

using namespace mxkit;
namespace fs = std::filesystem;

namespace {

using mxkit_test::TempTree;
using mxkit_test::pathTo;

Document load(const fs::path& file, const SearchPath& searchPath = {}) {
    LoadResult r = loadDocument(file, searchPath);
    REQUIRE(r.document);
    for (const Diagnostic& d : r.diagnostics) INFO(d.code << ": " << d.message);
    REQUIRE(r.diagnostics.empty());
    return std::move(*r.document);
}

// A 1x1 file standing in for an image: locating looks at existence only.
void touch(const TempTree& t, const std::string& relative) { t.write(relative, "x"); }

}  // namespace

TEST_CASE("inheritance: the nearest ancestor's attribute, the element's own first") {
    TempTree t;
    Document doc = load(t.write("a.mtlx", R"(<materialx version="1.39" colorspace="lin_rec709" fileprefix="root/" geomprefix="/a" namespace="top">
  <nodegraph name="g" colorspace="srgb_texture" fileprefix="graph/">
    <image name="n" type="color3">
      <input name="file" type="filename" value="x.png" colorspace="acescg"/>
      <input name="other" type="filename" value="y.png"/>
    </image>
  </nodegraph>
  <image name="top" type="color3"><input name="file" type="filename" value="z.png"/></image>
</materialx>)"));
    CHECK(activeColorSpace(pathTo(doc, {"g", "n", "file"})) == "acescg");
    CHECK(activeColorSpace(pathTo(doc, {"g", "n", "other"})) == "srgb_texture");
    CHECK(activeColorSpace(pathTo(doc, {"top", "file"})) == "lin_rec709");
    CHECK(activeFilePrefix(pathTo(doc, {"g", "n", "other"})) == "graph/");
    CHECK(activeFilePrefix(pathTo(doc, {"top", "file"})) == "root/");
    CHECK(activeGeomPrefix(pathTo(doc, {"g", "n"})) == "/a");
    CHECK(activeNamespace(pathTo(doc, {"g"})) == "top");
    CHECK(qualifiedName(pathTo(doc, {"g"}), "ND_x") == "top:ND_x");
    CHECK(qualifiedName(pathTo(doc, {"g"}), "top:ND_x") == "top:ND_x");
    CHECK(qualifiedName(ElementPath{}, "ND_x") == "ND_x");
}

TEST_CASE("inheritance: an included root's attributes reach what it brings in, unless the element has its own") {
    TempTree t;
    t.write("lib/inc.mtlx", R"(<materialx version="1.39" colorspace="srgb_texture" fileprefix="maps/" geomprefix="/inc" namespace="ns">
  <nodegraph name="plain"><image name="i" type="color3"><input name="file" type="filename" value="a.png"/></image></nodegraph>
  <nodegraph name="own" colorspace="acescg" fileprefix="own/" namespace="mine"><image name="i" type="color3"><input name="file" type="filename" value="a.png"/></image></nodegraph>
</materialx>)");
    Document doc = load(t.write("main.mtlx", R"(<materialx version="1.39" colorspace="lin_rec709" fileprefix="top/" xmlns:xi="http://www.w3.org/2001/XInclude">
  <xi:include href="lib/inc.mtlx"/>
  <image name="mine" type="color3"><input name="file" type="filename" value="b.png"/></image>
</materialx>)"));
    ElementPath plain = pathTo(doc, {"plain", "i", "file"});
    CHECK(activeColorSpace(plain) == "srgb_texture");
    CHECK(activeFilePrefix(plain) == "maps/");
    CHECK(activeGeomPrefix(plain) == "/inc");
    CHECK(activeNamespace(plain) == "ns");
    ElementPath own = pathTo(doc, {"own", "i", "file"});
    CHECK(activeColorSpace(own) == "acescg");
    CHECK(activeFilePrefix(own) == "own/");
    CHECK(activeNamespace(own) == "mine");
    // The including document's own elements keep its root's.
    ElementPath mine = pathTo(doc, {"mine", "file"});
    CHECK(activeColorSpace(mine) == "lin_rec709");
    CHECK(activeFilePrefix(mine) == "top/");
    CHECK(activeNamespace(mine).empty());
}

TEST_CASE("file reference: fileprefix from an included root, located beside the included file") {
    TempTree t;
    touch(t, "lib/maps/a.png");
    t.write("lib/inc.mtlx", R"(<materialx version="1.39" fileprefix="maps/">
  <nodegraph name="g"><image name="i" type="color3"><input name="file" type="filename" value="a.png"/></image></nodegraph>
</materialx>)");
    Document doc = load(t.write("main.mtlx", R"(<materialx version="1.39" xmlns:xi="http://www.w3.org/2001/XInclude">
  <xi:include href="lib/inc.mtlx"/>
</materialx>)"));
    FileReference ref = resolveFileReference(pathTo(doc, {"g", "i", "file"}), SearchPath());
    CHECK(ref.kind == FileReference::Kind::File);
    CHECK(ref.resolved == "maps/a.png");
    CHECK(ref.located == (t / "lib/maps/a.png").lexically_normal());
}

TEST_CASE("file reference: [tokens] from the scope and the interface, the colour space in force") {
    TempTree t;
    touch(t, "tex/wood_albedo.png");
    Document doc = load(t.write("a.mtlx", R"(<materialx version="1.39" colorspace="lin_rec709">
  <nodegraph name="g">
    <token name="material" type="string" value="wood"/>
    <image name="i" type="color3"><input name="file" type="filename" value="tex/[material]_[map].png" colorspace="srgb_texture"/></image>
  </nodegraph>
</materialx>)"));
    ElementPath path = pathTo(doc, {"g", "i", "file"});
    FileReference open = resolveFileReference(path, SearchPath());
    CHECK(open.kind == FileReference::Kind::Open);
    CHECK(open.unresolved == std::vector<std::string>{"[map]"});
    CHECK_FALSE(open.found());
    FileReference ref = resolveFileReference(path, SearchPath(), {{"map", "albedo"}});
    CHECK(ref.kind == FileReference::Kind::File);
    CHECK(ref.resolved == "tex/wood_albedo.png");
    CHECK(ref.located == t / "tex/wood_albedo.png");
    CHECK(ref.colorspace == "srgb_texture");
}

TEST_CASE("file reference: beside the document first, then the search path in its order") {
    TempTree t;
    touch(t, "doc/near.png");
    touch(t, "first/near.png");
    touch(t, "first/far.png");
    touch(t, "second/far.png");
    touch(t, "second/farther.png");
    Document doc = load(t.write("doc/a.mtlx", R"(<materialx version="1.39">
  <image name="near" type="color3"><input name="file" type="filename" value="near.png"/></image>
  <image name="far" type="color3"><input name="file" type="filename" value="far.png"/></image>
  <image name="farther" type="color3"><input name="file" type="filename" value="farther.png"/></image>
</materialx>)"));
    SearchPath sp;
    sp.addPath(t / "first");
    sp.addPath(t / "second");
    CHECK(resolveFileReference(pathTo(doc, {"near", "file"}), sp).located == t / "doc/near.png");
    CHECK(resolveFileReference(pathTo(doc, {"far", "file"}), sp).located == t / "first/far.png");
    CHECK(resolveFileReference(pathTo(doc, {"farther", "file"}), sp).located == t / "second/farther.png");
}

TEST_CASE("file reference: the tiles of a UDIM set that exist, without tile 1001, and <UVTILE> names the same tiles") {
    TempTree t;
    touch(t, "doc/tex/c.1002.png");
    touch(t, "doc/tex/c.1011.png");
    touch(t, "doc/tex/c.u2_v1.png");
    touch(t, "lib/tex/c.1001.png");  // a folder later on the search path: the first folder holding tiles wins
    Document doc = load(t.write("doc/a.mtlx", R"(<materialx version="1.39">
  <image name="udim" type="color3"><input name="file" type="filename" value="tex/c.<UDIM>.png"/></image>
  <image name="uvtile" type="color3"><input name="file" type="filename" value="tex/c.<UVTILE>.png"/></image>
  <image name="none" type="color3"><input name="file" type="filename" value="tex/none.<UDIM>.png"/></image>
</materialx>)"));
    SearchPath sp;
    sp.addPath(t / "lib");
    FileReference udim = resolveFileReference(pathTo(doc, {"udim", "file"}), sp);
    CHECK(udim.kind == FileReference::Kind::Tiles);
    CHECK(udim.located == t / "doc/tex/c.<UDIM>.png");
    REQUIRE(udim.tiles.size() == 2);
    CHECK(udim.tiles[0].udim == 1002);
    CHECK(udim.tiles[0].file == t / "doc/tex/c.1002.png");
    CHECK(udim.tiles[1].udim == 1011);
    FileReference uvtile = resolveFileReference(pathTo(doc, {"uvtile", "file"}), sp);
    REQUIRE(uvtile.tiles.size() == 1);
    CHECK(uvtile.tiles[0].udim == 1002);
    FileReference none = resolveFileReference(pathTo(doc, {"none", "file"}), sp);
    CHECK(none.kind == FileReference::Kind::Tiles);
    CHECK_FALSE(none.found());
    CHECK(none.tiles.empty());
}

TEST_CASE("file reference: a file found nowhere is not taken from the working folder") {
    TempTree t;
    touch(t, "cwd/only_here.png");
    Document doc = load(t.write("doc/a.mtlx", R"(<materialx version="1.39">
  <image name="i" type="color3"><input name="file" type="filename" value="only_here.png"/></image>
</materialx>)"));
    fs::path before = fs::current_path();
    fs::current_path(t / "cwd");
    FileReference ref = resolveFileReference(pathTo(doc, {"i", "file"}), SearchPath());
    fs::current_path(before);
    CHECK(ref.kind == FileReference::Kind::File);
    CHECK_FALSE(ref.found());
    CHECK(ref.expected == t / "doc/only_here.png");
}

TEST_CASE("file reference: URIs, host tokens and per-object tokens are not looked for") {
    TempTree t;
    Document doc = load(t.write("a.mtlx", R"(<materialx version="1.39">
  <image name="uri" type="color3"><input name="file" type="filename" value="https://example.com/a.png"/></image>
  <image name="frame" type="color3"><input name="file" type="filename" value="seq.{frame}.png"/></image>
  <image name="geom" type="color3"><input name="file" type="filename" value="<geomname>.png"/></image>
  <image name="empty" type="color3"><input name="file" type="filename" value=""/></image>
</materialx>)"));
    CHECK(resolveFileReference(pathTo(doc, {"uri", "file"}), SearchPath()).kind == FileReference::Kind::Uri);
    CHECK(resolveFileReference(pathTo(doc, {"frame", "file"}), SearchPath()).kind == FileReference::Kind::Open);
    CHECK(resolveFileReference(pathTo(doc, {"geom", "file"}), SearchPath()).kind == FileReference::Kind::Open);
    CHECK(resolveFileReference(pathTo(doc, {"empty", "file"}), SearchPath()).kind == FileReference::Kind::Empty);
}
