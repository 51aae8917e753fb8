#include <doctest/doctest.h>

#include "element_path.h"

#include <chrono>
#include <fstream>
#include <string>

#include "mxkit/io/reader.h"
#include "mxkit/semantics/file_reference.h"
#include "mxkit/semantics/inheritance.h"

using namespace mxkit;

namespace {

Document parse(const std::string& text) {
    ReadResult r = readDocumentFromString(text, "test.mtlx");
    REQUIRE(r.document);
    return std::move(*r.document);
}

using mxkit_test::pathTo;

std::string resolved(const Document& doc, std::initializer_list<const char*> names,
                     const std::map<std::string, std::string>& interfaceTokens = {}) {
    return resolveFilenameValue(pathTo(doc, names), interfaceTokens).text;
}

}  // namespace

TEST_CASE("fileprefix: the spec's two equivalent nodegraphs resolve to the same filenames") {
    Document doc = parse(R"(<materialx version="1.39">
  <nodegraph name="plain">
    <image name="in1" type="color3"><input name="file" type="filename" value="textures/color/color1.tif"/></image>
    <image name="in2" type="color3"><input name="file" type="filename" value="textures/color2/color2.tif"/></image>
  </nodegraph>
  <nodegraph name="prefixed" fileprefix="textures/color/">
    <image name="in1" type="color3"><input name="file" type="filename" value="color1.tif"/></image>
    <image name="in2" type="color3">
      <input name="file" type="filename" fileprefix="textures/" value="color2/color2.tif"/>
    </image>
  </nodegraph>
</materialx>)");
    CHECK(resolved(doc, {"prefixed", "in1", "file"}) == "textures/color/color1.tif");
    CHECK(resolved(doc, {"prefixed", "in2", "file"}) == "textures/color2/color2.tif");
    CHECK(resolved(doc, {"plain", "in1", "file"}) == resolved(doc, {"prefixed", "in1", "file"}));
    CHECK(resolved(doc, {"plain", "in2", "file"}) == resolved(doc, {"prefixed", "in2", "file"}));
}

TEST_CASE("fileprefix: the nearest wins, from the input up to the document root, concatenated as is") {
    Document doc = parse(R"(<materialx version="1.39" fileprefix="root/">
  <nodegraph name="g" fileprefix="graph/">
    <image name="n" type="color3" fileprefix="node_">
      <input name="own" type="filename" fileprefix="input-" value="a.png"/>
      <input name="inherits" type="filename" value="b.png"/>
    </image>
    <image name="m" type="color3"><input name="file" type="filename" value="c.png"/></image>
  </nodegraph>
  <image name="top" type="color3"><input name="file" type="filename" value="d.png"/></image>
  <image name="typed" type="color3"><input name="file" type="string" value="e.png"/></image>
</materialx>)");
    CHECK(activeFilePrefix(pathTo(doc, {"g", "n", "own"})) == "input-");
    CHECK(resolved(doc, {"g", "n", "own"}) == "input-a.png");
    CHECK(resolved(doc, {"g", "n", "inherits"}) == "node_b.png");
    CHECK(resolved(doc, {"g", "m", "file"}) == "graph/c.png");
    CHECK(resolved(doc, {"top", "file"}) == "root/d.png");
    // Only inputs that state type="filename" take the prefix.
    CHECK(resolved(doc, {"typed", "file"}) == "e.png");
}

TEST_CASE("tokens: siblings of the input beat the nodegraph's, which beat the interface tokens") {
    Document doc = parse(R"(<materialx version="1.39">
  <nodegraph name="g">
    <token name="Name" type="string" value="graph_name"/>
    <token name="Ext" type="string" value="jpg"/>
    <image name="n" type="color3">
      <token name="Name" type="string" value="node_name"/>
      <input name="file" type="filename" value="[Name].[Ext].[Res]"/>
    </image>
    <image name="m" type="color3"><input name="file" type="filename" value="[Name].[Ext].[Res]"/></image>
  </nodegraph>
</materialx>)");
    std::map<std::string, std::string> iface{{"Name", "iface_name"}, {"Res", "4k"}};
    CHECK(resolved(doc, {"g", "n", "file"}, iface) == "node_name.jpg.4k");
    CHECK(resolved(doc, {"g", "m", "file"}, iface) == "graph_name.jpg.4k");
    std::map<std::string, std::string> visible = visibleTokens(pathTo(doc, {"g", "n", "file"}), iface);
    CHECK(visible.size() == 3);
    CHECK(visible["Name"] == "node_name");

    SubstitutionResult partial = resolveFilenameValue(pathTo(doc, {"g", "m", "file"}));
    CHECK(partial.text == "graph_name.jpg.[Res]");
    CHECK(partial.unresolved == std::vector<std::string>{"[Res]"});
}

TEST_CASE("tokens: top-level tokens are not used - integer tokens give their text") {
    Document doc = parse(R"(<materialx version="1.39">
  <token name="Ext" type="string" value="jpg"/>
  <token name="Only_top" type="string" value="nope"/>
  <image name="n" type="color3">
    <token name="Ext" type="string" value="png"/>
    <token name="Res" type="integer" value=" 7 "/>
    <input name="file" type="filename" value="tex_[Res].[Ext] [Only_top]"/>
  </image>
</materialx>)");
    SubstitutionResult r = resolveFilenameValue(pathTo(doc, {"n", "file"}));
    CHECK(r.text == "tex_7.png [Only_top]");
    CHECK(r.unresolved == std::vector<std::string>{"[Only_top]"});
}

TEST_CASE("substitution: <UDIM>, <UVTILE>, geometry, {frame}, {0Nframe} and host tokens") {
    SubstitutionContext ctx;
    ctx.udim = udimOfTile(2, 1);
    ctx.uvTile = std::make_pair(3, 2);
    ctx.geometry["primvar"] = "pv";
    ctx.frame = 10;
    ctx.host["shot"] = "sh010";
    CHECK(udimOfTile(0, 0) == 1001);
    CHECK(*ctx.udim == 1013);
    SubstitutionResult r = substituteFilename("a.<UDIM>.<UVTILE>.<primvar>.{frame}.{04frame}.{shot}.exr", ctx);
    CHECK(r.text == "a.1013.u3_v2.pv.10.0010.sh010.exr");
    CHECK(r.unresolved.empty());
    CHECK(substituteFilename("{02frame}|{06frame}", ctx).text == "10|000010");
    ctx.frame = -3;
    CHECK(substituteFilename("{04frame}", ctx).text == "-0003");
}

TEST_CASE("substitution: tokens without a value stay as written and are listed once") {
    SubstitutionContext ctx;
    ctx.tokens["Known"] = "k";
    SubstitutionResult r = substituteFilename("[Known]/[Unknown]/<UDIM>/<UVTILE>/{frame}/{04frame}/{host}/<UDIM>", ctx);
    CHECK(r.text == "k/[Unknown]/<UDIM>/<UVTILE>/{frame}/{04frame}/{host}/<UDIM>");
    CHECK(r.unresolved ==
          std::vector<std::string>{"[Unknown]", "<UDIM>", "<UVTILE>", "{frame}", "{04frame}", "{host}"});
    CHECK(hasGeometryToken(r.text));
    CHECK(hasInterfaceToken(r.text));
    CHECK(hasHostToken(r.text));
    CHECK_FALSE(hasGeometryToken("plain/path.png"));
}

TEST_CASE("substitution: malformed brackets are text, never tokens") {
    SubstitutionContext ctx;
    ctx.tokens["b"] = "B";
    ctx.udim = 1001;
    for (const char* s : {"a[b", "a]b[", "[]", "<>", "{}", "x<UDIM", "{frame", "[[", "<<<", "q?x=[1"}) {
        CAPTURE(s);
        SubstitutionResult r = substituteFilename(s, ctx);
        CHECK(r.text == s);
        CHECK(r.unresolved.empty());
    }
    // A stray opener does not hide a well-formed token after it.
    CHECK(substituteFilename("a[[b]", ctx).text == "a[B");
    CHECK(substituteFilename("<<UDIM>", ctx).text == "<1001");
    CHECK_FALSE(hasInterfaceToken("a[b"));
    // "{4frame}" lacks the leading zero, so it is a host token, not a padded frame.
    ctx.frame = 5;
    CHECK(substituteFilename("{4frame}", ctx).text == "{4frame}");
}

TEST_CASE("locateReference: absolute, beside the document, then the search path - URIs are not located") {
    namespace fs = std::filesystem;
    fs::path root = fs::temp_directory_path() /
                    ("mxkit_filename_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(root / "doc");
    fs::create_directories(root / "lib");
    auto touch = [](const fs::path& p) { std::ofstream(p) << "x"; };
    touch(root / "doc" / "near.png");
    touch(root / "lib" / "near.png");
    touch(root / "lib" / "far.png");
    SearchPath sp;
    sp.addPath(root / "lib");
    std::string docFile = (root / "doc" / "a.mtlx").string();

    CHECK(locateReference((root / "lib" / "far.png").string(), docFile, sp).located == root / "lib" / "far.png");
    CHECK_FALSE(locateReference((root / "doc" / "far.png").string(), docFile, sp).found());  // absolute: no searching
    CHECK(locateReference("near.png", docFile, sp).located == root / "doc" / "near.png");
    CHECK(locateReference("far.png", docFile, sp).located == root / "lib" / "far.png");
    CHECK_FALSE(locateReference("missing.png", docFile, sp).found());
    CHECK_FALSE(locateReference("", docFile, sp).found());
    CHECK_FALSE(locateReference("https://example.com/near.png", docFile, sp).found());
    CHECK_FALSE(locateReference("cmsscheme:near.png", docFile, sp).found());
    fs::remove_all(root);
}

TEST_CASE("SearchPath::find: a found file is spelled lexically normal whatever the spelling of its parts") {
    namespace fs = std::filesystem;
    fs::path root = fs::temp_directory_path() /
                    ("mxkit_find_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(root / "lib" / "sub");
    fs::create_directories(root / "lib" / "folder.png");  // a folder is never the file found
    std::ofstream(root / "lib" / "tex.png") << "x";
    std::ofstream(root / "lib" / "sub" / "deep.png") << "x";
    const fs::path expected = root / "lib" / "tex.png";
    for (const fs::path& folder : {root / "lib", fs::path(root.string() + "/lib/"), fs::path(root.string() + "//lib"),
                                   root / "lib" / "." , root / "lib" / "sub" / ".."}) {
        INFO("folder spelled " << folder.string());
        SearchPath sp;
        sp.addPath(folder);
        CHECK(sp.find("tex.png") == expected);
        CHECK(sp.find("./tex.png") == expected);
        CHECK(sp.find("sub/../tex.png") == expected);
        CHECK(sp.find("sub//deep.png") == root / "lib" / "sub" / "deep.png");
        CHECK_FALSE(sp.find("folder.png"));
        CHECK_FALSE(sp.find("missing.png"));
        fs::path beside = folder;
        CHECK(sp.find("tex.png", &beside) == expected);
    }
    // Beside a document named without a folder: the working folder, as the empty path says.
    fs::path cwd = fs::current_path();
    fs::current_path(root / "lib");
    fs::path none;
    CHECK(SearchPath().find("tex.png", &none) == fs::path("tex.png"));
    fs::current_path(cwd);
    fs::remove_all(root);
}

TEST_CASE("tileNamed: the UDIM a name spells in a tile pattern, only within UDIMs 1001 to 1100") {
    CHECK(tileNamed("wood.<UDIM>.png", "wood.1001.png") == 1001);
    CHECK(tileNamed("wood.<UDIM>.png", "wood.1100.png") == 1100);
    CHECK(tileNamed("tex/wood_<UVTILE>.exr", "tex/wood_u2_v1.exr") == 1002);
    CHECK(tileNamed("tex/wood_<UVTILE>.exr", "tex/wood_u1_v2.exr") == 1011);
    CHECK_FALSE(tileNamed("wood.<UDIM>.png", "wood.1101.png"));     // past the last tile
    CHECK_FALSE(tileNamed("wood.<UDIM>.png", "wood.0999.png"));
    CHECK_FALSE(tileNamed("tex/wood_<UVTILE>.exr", "tex/wood_u11_v1.exr"));
    CHECK_FALSE(tileNamed("wood.<UDIM>.png", "wood.1001.jpg"));
    CHECK_FALSE(tileNamed("wood.png", "wood.png"));  // not a pattern
}
