// Inlining XIncludes, dropping unused definitions, folding fileprefix, resolving tokens, and the form of
// filename values in the output.
#include <doctest/doctest.h>

#include "flatten_helpers.h"
#include "mxkit/resolve/loader.h"

using namespace mxkit;
using namespace flattentest;

namespace {

const std::string kBrickwall =
    "  <xi:include href=\"studiolib/studiolib_defs.mtlx\" />\n"
    "  <xi:include href=\"stdlib/stdlib_defs.mtlx\" />\n"
    "  <nodegraph name=\"NG\">\n"
    "    <studio_tint name=\"warm\" type=\"color3\">\n"
    "      <input name=\"amount\" type=\"float\" value=\"0.5\" />\n"
    "    </studio_tint>\n"
    "    <output name=\"out\" type=\"color3\" nodename=\"warm\" />\n"
    "  </nodegraph>\n";

int countCategory(const Element& e, const std::string& category) {
    int n = e.category == category ? 1 : 0;
    for (const Element* c : e.childElements()) n += countCategory(*c, category);
    return n;
}

}  // namespace

TEST_CASE("flatten: a studio library include is inlined, a core one dropped, unused definitions go") {
    TempTree tree;
    fs::path in = tree.write("m.mtlx", mtlx(kBrickwall));
    FlattenResult r = flatten(in, {examplesLibraries()});
    INFO(errorsOf(r.diagnostics));
    REQUIRE(r.document);
    const Element& root = r.document->root;
    CHECK(countCategory(root, "xi:include") == 0);
    CHECK_FALSE(root.hasAttribute("xmlns:xi"));
    CHECK(root.findChild("ND_studio_tint_color3"));
    CHECK(root.findChild("NG_studio_tint_color3"));
    // Not used by the document: studio_brick and studio_plastic, with their graphs.
    CHECK_FALSE(root.findChild("ND_studio_brick_color3"));
    CHECK_FALSE(root.findChild("NG_studio_brick_color3"));
    CHECK_FALSE(root.findChild("ND_studio_plastic_surfaceshader"));
    CHECK(r.definitionsDropped == 4);
    // Nothing of stdlib came in.
    CHECK_FALSE(root.findChild("ND_multiply_color3"));
    bool noted = false;
    for (const Diagnostic& d : r.diagnostics) noted = noted || d.code == "flatten/core-include";
    CHECK(noted);
    // The genglsl implementation of studio_tint is not included by studiolib_defs.mtlx, so it is not here.
    CHECK_FALSE(root.findChild("IM_studio_tint_color3_genglsl"));
}

TEST_CASE("flatten: --keep-unused keeps every inlined definition") {
    TempTree tree;
    fs::path in = tree.write("m.mtlx", mtlx(kBrickwall));
    FlattenOptions options;
    options.keepUnused = true;
    FlattenResult r = flatten(in, {examplesLibraries()}, options);
    REQUIRE(r.document);
    CHECK(r.definitionsDropped == 0);
    for (const char* name : {"ND_studio_tint_color3", "ND_studio_brick_color3", "ND_studio_plastic_surfaceshader",
                             "NG_studio_brick_color3", "NG_studio_plastic_surfaceshader"})
        CHECK_MESSAGE(r.document->root.findChild(name), name);
}

TEST_CASE("flatten: definitions used through inheritance and from inside a used graph are kept - a typedef only when used") {
    TempTree tree;
    fs::path in = tree.write("m.mtlx", mtlx(
        "  <typedef name=\"mystruct\" />\n"
        "  <typedef name=\"unusedtype\" />\n"
        "  <nodedef name=\"ND_base\" node=\"base\"><input name=\"s\" type=\"mystruct\" /><output name=\"out\" type=\"float\" /></nodedef>\n"
        "  <nodedef name=\"ND_derived\" node=\"derived\" inherit=\"ND_base\"><output name=\"out\" type=\"float\" /></nodedef>\n"
        "  <nodedef name=\"ND_inner\" node=\"inner\"><output name=\"out\" type=\"float\" /></nodedef>\n"
        "  <nodegraph name=\"NG_derived\" nodedef=\"ND_derived\"><inner name=\"i\" type=\"float\" /><output name=\"out\" type=\"float\" nodename=\"i\" /></nodegraph>\n"
        "  <implementation name=\"IM_inner\" nodedef=\"ND_inner\" function=\"f\" />\n"
        "  <!-- an unused node -->\n"
        "  <nodedef name=\"ND_lonely\" node=\"lonely\"><output name=\"out\" type=\"float\" /></nodedef>\n"
        "  <implementation name=\"IM_lonely\" nodedef=\"ND_lonely\" function=\"g\" />\n"
        "  <derived name=\"d\" type=\"float\" />\n"));
    FlattenResult r = flatten(in);
    INFO(errorsOf(r.diagnostics));
    REQUIRE(r.document);
    const Element& root = r.document->root;
    for (const char* kept : {"ND_base", "ND_derived", "ND_inner", "NG_derived", "IM_inner", "mystruct", "d"})
        CHECK_MESSAGE(root.findChild(kept), kept);
    for (const char* dropped : {"ND_lonely", "IM_lonely", "unusedtype"}) CHECK_MESSAGE(!root.findChild(dropped), dropped);
    std::string text = writeDocumentToString(*r.document).text;
    CHECK(text.find("an unused node") == std::string::npos);
}

TEST_CASE("flatten: a typedef used only as a kept struct's member type is kept, through nested structs") {
    TempTree tree;
    fs::path in = tree.write("m.mtlx", mtlx(
        "  <typedef name=\"inner_struct\"><member name=\"x\" type=\"float\" /></typedef>\n"
        "  <typedef name=\"middle_struct\"><member name=\"i\" type=\"inner_struct\" /></typedef>\n"
        "  <typedef name=\"outer_struct\"><member name=\"m\" type=\"middle_struct\" /></typedef>\n"
        "  <typedef name=\"lonely_struct\"><member name=\"x\" type=\"float\" /></typedef>\n"
        "  <nodedef name=\"ND_take\" node=\"take\"><input name=\"s\" type=\"outer_struct\" /><output name=\"out\" type=\"float\" /></nodedef>\n"
        "  <implementation name=\"IM_take\" nodedef=\"ND_take\" function=\"f\" />\n"
        "  <take name=\"t\" type=\"float\" />\n"));
    FlattenResult r = flatten(in);
    INFO(errorsOf(r.diagnostics));
    REQUIRE(r.document);
    const Element& root = r.document->root;
    for (const char* kept : {"outer_struct", "middle_struct", "inner_struct", "ND_take"})
        CHECK_MESSAGE(root.findChild(kept), kept);
    CHECK_FALSE(root.findChild("lonely_struct"));
}

TEST_CASE("flatten: fileprefix is folded into each filename and removed - --paths relative and absolute") {
    TempTree tree;
    tree.write("src/textures/wood.png", "png");
    tree.write("src/lib/maps/inc.png", "png");
    tree.write("src/lib/inc.mtlx",
               "<materialx version=\"1.39\" fileprefix=\"maps/\">\n"
               "  <image name=\"fromlib\" type=\"color3\"><input name=\"file\" type=\"filename\" value=\"inc.png\" /></image>\n"
               "</materialx>\n");
    fs::path in = tree.write("src/m.mtlx", mtlx(
        "  <xi:include href=\"lib/inc.mtlx\" />\n"
        "  <nodegraph name=\"NG\" fileprefix=\"textures/\">\n"
        "    <image name=\"img\" type=\"color3\"><input name=\"file\" type=\"filename\" value=\"wood.png\" /></image>\n"
        "    <output name=\"out\" type=\"color3\" nodename=\"img\" />\n"
        "  </nodegraph>\n"));
    fs::path out = tree / "out/flat.mtlx";
    fs::create_directories(out.parent_path());
    std::string relative = flattenToFile(in, out);
    CHECK(relative.find("fileprefix") == std::string::npos);
    CHECK(relative.find("value=\"../src/textures/wood.png\"") != std::string::npos);
    CHECK(relative.find("value=\"../src/lib/maps/inc.png\"") != std::string::npos);

    std::string absolute = flattenToFile(in, out, {}, {}, PathStyle::Absolute);
    fs::path wood = fs::absolute(tree / "src/textures/wood.png").lexically_normal();
    CHECK(absolute.find("value=\"" + wood.generic_string() + "\"") != std::string::npos);
}

TEST_CASE("flatten: tokens with a known value are resolved - others stay as written") {
    TempTree tree;
    tree.write("tex/brick_color.png", "png");
    fs::path in = tree.write("m.mtlx", mtlx(
        "  <nodegraph name=\"NG\">\n"
        "    <token name=\"look\" type=\"string\" value=\"brick\" />\n"
        "    <image name=\"img\" type=\"color3\"><input name=\"file\" type=\"filename\" value=\"tex/[look]_color.png\" /></image>\n"
        "    <image name=\"other\" type=\"color3\"><input name=\"file\" type=\"filename\" value=\"tex/[unknown]_color.png\" /></image>\n"
        "    <image name=\"tiles\" type=\"color3\"><input name=\"file\" type=\"filename\" value=\"tex/[look].&lt;UDIM&gt;.png\" /></image>\n"
        "    <output name=\"out\" type=\"color3\" nodename=\"img\" />\n"
        "  </nodegraph>\n"));
    std::string text = flattenToFile(in, tree / "flat.mtlx");
    CHECK(text.find("value=\"tex/brick_color.png\"") != std::string::npos);
    CHECK(text.find("value=\"tex/[unknown]_color.png\"") != std::string::npos);
    CHECK(text.find("value=\"tex/brick.&lt;UDIM&gt;.png\"") != std::string::npos);
}

TEST_CASE("flatten: a missing texture is a warning with its location, and the reference is rebased as written") {
    TempTree tree;
    fs::path in = tree.write("a/m.mtlx", mtlx(
        "  <image name=\"img\" type=\"color3\">\n"
        "    <input name=\"file\" type=\"filename\" value=\"nothere.png\" />\n"
        "  </image>\n"));
    FlattenResult r = flatten(in);
    REQUIRE(r.document);
    bool warned = false;
    for (const Diagnostic& d : r.diagnostics)
        if (d.code == "flatten/missing-file") {
            warned = true;
            CHECK(d.severity == Severity::Warning);
            CHECK(d.location.line == 4);
        }
    CHECK(warned);
    std::string text = flattenToFile(in, tree / "flat.mtlx");
    CHECK(text.find("value=\"a/nothere.png\"") != std::string::npos);
}

TEST_CASE("flatten: -o may name the input itself") {
    TempTree tree;
    fs::path in = tree.write("m.mtlx", mtlx(kBrickwall));
    std::string written = flattenToFile(in, in, {examplesLibraries()});
    CHECK(readText(in) == written);
    CHECK(written.find("ND_studio_tint_color3") != std::string::npos);
    // Flattening the result again changes nothing: it is self-contained already.
    std::string again = flattenToFile(in, in, {});
    CHECK(again == written);
}

TEST_CASE("flatten: the same input gives byte-identical output") {
    TempTree tree;
    fs::path in = tree.write("m.mtlx", mtlx(kBrickwall));
    std::string first = flattenToFile(in, tree / "a.mtlx", {examplesLibraries()});
    std::string second = flattenToFile(in, tree / "b.mtlx", {examplesLibraries()});
    CHECK(first == second);
}

TEST_CASE("flatten: bad input fails with file:line, and nothing is produced") {
    TempTree tree;
    SUBCASE("a missing non-core include") {
        fs::path in = tree.write("m.mtlx", mtlx("  <xi:include href=\"nowhere/lib.mtlx\" />\n"));
        FlattenResult r = flatten(in);
        CHECK_FALSE(r.document);
        REQUIRE(hasErrors(r.diagnostics));
        CHECK(r.diagnostics.front().location.line == 3);
        CHECK(r.diagnostics.front().code == "xinclude/unresolved");
    }
    SUBCASE("an include cycle") {
        tree.write("b.mtlx", mtlx("  <xi:include href=\"m.mtlx\" />\n"));
        fs::path in = tree.write("m.mtlx", mtlx("  <xi:include href=\"b.mtlx\" />\n"));
        FlattenResult r = flatten(in);
        CHECK_FALSE(r.document);
        bool cycle = false;
        for (const Diagnostic& d : r.diagnostics) cycle = cycle || d.code == "xinclude/cycle";
        CHECK(cycle);
    }
    SUBCASE("XML that does not parse") {
        fs::path in = tree.write("m.mtlx", "<materialx version=\"1.39\">\n  <nodegraph name=\"x\">\n</materialx>\n");
        FlattenResult r = flatten(in);
        CHECK_FALSE(r.document);
        REQUIRE(hasErrors(r.diagnostics));
        CHECK(r.diagnostics.front().location.known());
    }
}
