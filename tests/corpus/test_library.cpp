// Library loading and nodedef resolution against the official MaterialX libraries, and our supplemental
// nodegraphs checked against the official nodedefs.
#include <doctest/doctest.h>

#include <filesystem>

#include "../library_checks.h"
#include "corpus.h"
#include "mxkit/io/reader.h"
#include "mxkit/library/library.h"
#include "mxkit/resolve/loader.h"

using namespace mxkit;
namespace fs = std::filesystem;

namespace {

fs::path officialLibraries() { return corpusRoot() / "materialx" / "libraries"; }

fs::path ourStdlib() { return fs::path(MXKIT_SOURCE_DIR) / "libraries" / "stdlib"; }

Element parseNode(const std::string& xml) {
    ReadResult r = readDocumentFromString("<materialx version=\"1.39\">" + xml + "</materialx>", "node.mtlx");
    REQUIRE(r.document);
    return *r.document->root.childElements().front();
}

std::string resolvedName(const LibrarySet& set, const std::string& xml) {
    NodeDefResolution r = set.resolveNodeDef(parseNode(xml));
    return r.nodedef ? r.nodedef->name : "(none: " + r.message + ")";
}

// The official libraries as MaterialX applications load them: every folder scanned.
const LibrarySet& official() {
    static LibrarySet set = [] {
        LibrarySet s;
        s.addRoot(officialLibraries());
        return s;
    }();
    return set;
}

}  // namespace

TEST_CASE("the official libraries load cleanly and completely") {
    const LibrarySet& set = official();
    test::checkCleanLoad(set);
    std::size_t stdlibNodeDefs = 0;
    for (const auto& nd : set.nodeDefs())
        if (set.fileOf(nd->element)->path.filename() == "stdlib_defs.mtlx") ++stdlibNodeDefs;
    CHECK(stdlibNodeDefs == 703);
    CHECK(set.matchingTargets("essl") == std::vector<std::string>{"essl", "genglsl"});
    CHECK(set.typeDef("color3"));
    CHECK(!set.elements("unitdef").empty());
    CHECK(!set.elements("geompropdef").empty());
}

TEST_CASE("nodedef resolution on the official stdlib") {
    const LibrarySet& set = official();
    CHECK(resolvedName(set, "<add name=\"a\" type=\"color3\"><input name=\"in2\" type=\"float\"/></add>") ==
          "ND_add_color3FA");
    CHECK(resolvedName(set, "<add name=\"a\" type=\"color3\"/>") == "ND_add_color3");
    CHECK(resolvedName(set, "<image name=\"i\" type=\"color3\"/>") == "ND_image_color3");
    CHECK(resolvedName(set, "<image name=\"i\" type=\"color3\"><input name=\"file\" type=\"filename\" "
                            "value=\"a.png\"/></image>") == "ND_image_color3");
    CHECK(resolvedName(set, "<separate3 name=\"s\" type=\"multioutput\"><input name=\"in\" type=\"vector3\"/>"
                            "</separate3>") == "ND_separate3_vector3");
    CHECK(resolvedName(set, "<separate3 name=\"s\" type=\"multioutput\"/>") == "ND_separate3_color3");
    CHECK(resolvedName(set, "<switch name=\"s\" type=\"vector2\"><input name=\"which\" type=\"integer\"/>"
                            "</switch>") == "ND_switch_vector2I");
    CHECK(resolvedName(set, "<convert name=\"c\" type=\"surfaceshader\"><input name=\"in\" type=\"color3\"/>"
                            "</convert>") == "ND_convert_color3_surfaceshader");
    CHECK(resolvedName(set, "<standard_surface name=\"s\" type=\"surfaceshader\"/>") ==
          "ND_standard_surface_surfaceshader");
    CHECK(resolvedName(set, "<standard_surface name=\"s\" type=\"surfaceshader\" version=\"1.0.0\"/>") ==
          "ND_standard_surface_surfaceshader_100");
    CHECK(resolvedName(set, "<mix name=\"m\" type=\"color3\"><input name=\"mix\" type=\"color3\"/></mix>") ==
          "ND_mix_color3_color3");
    CHECK(resolvedName(set, "<surfacematerial name=\"m\" type=\"material\"/>") == "ND_surfacematerial");
}

TEST_CASE("every node inside the official nodegraphs resolves to a nodedef") {
    // The official graphs are the largest body of real node instances there is; resolving all of them
    // (and their connections' types) is the strongest check of resolveNodeDef we have.
    test::checkImplementingNodeGraphs(official());
}

TEST_CASE("official implementations per target, through targetdef inheritance") {
    const LibrarySet& set = official();
    const ImplementationDef* glsl = set.implementationFor("ND_add_float", "genglsl");
    REQUIRE(glsl);
    CHECK(glsl->target == "genglsl");
    const ImplementationDef* essl = set.implementationFor("ND_add_float", "essl");
    REQUIRE(essl);
    CHECK(essl == glsl);
    const ImplementationDef* osl = set.implementationFor("ND_add_float", "genosl");
    REQUIRE(osl);
    CHECK(osl->target == "genosl");
    // A nodedef implemented by a nodegraph gets it for every target.
    const ImplementationDef* contrast = set.implementationFor("ND_contrast_color3FA", "genmsl");
    REQUIRE(contrast);
    CHECK(contrast->kind == ImplementationDef::Kind::NodeGraph);
}

TEST_CASE("our supplemental nodegraphs implement the official nodedefs") {
    // Until our own stdlib_defs.mtlx exists, the official nodedefs (that one file only, so that the official
    // nodegraphs stay out) stand in for it, with our stdlib_ng.mtlx beside them.
    LibrarySet set;
    REQUIRE(set.addFile(officialLibraries() / "stdlib" / "stdlib_defs.mtlx"));
    REQUIRE(set.addFile(ourStdlib() / "stdlib_ng.mtlx"));
    test::checkCleanLoad(set);
    test::checkSupplementalCoverage(set);
    test::checkImplementingNodeGraphs(set);
}

TEST_CASE("the example library and materials use only nodes that resolve, wired with matching types") {
    // The official libraries stand in for our embedded pbrlib/bxdf until those land; the example library is
    // added as a --library root would be, after them.
    LibrarySet set;
    set.addRoot(officialLibraries());
    set.addRoot(fs::path(MXKIT_SOURCE_DIR) / "examples" / "libraries");
    test::checkCleanLoad(set);
    for (const char* nd : {"ND_studio_tint_color3", "ND_studio_brick_color3", "ND_studio_plastic_surfaceshader"}) {
        CAPTURE(nd);
        REQUIRE(set.nodeDef(nd));
        REQUIRE(set.implementationFor(nd, "genosl"));
        CHECK(set.implementationFor(nd, "genosl")->kind == ImplementationDef::Kind::NodeGraph);
    }
    // The native GLSL tint wins on genglsl and on the targets that inherit from it.
    for (const char* target : {"genglsl", "essl", "genmsl"}) {
        const ImplementationDef* impl = set.implementationFor("ND_studio_tint_color3", target);
        REQUIRE(impl);
        CHECK(impl->name == "IM_studio_tint_color3_genglsl");
        fs::path source = fs::path(set.fileOf(impl->element)->path).parent_path() / std::string(impl->element->attribute("file"));
        CHECK(fs::exists(source));
    }
    test::checkImplementingNodeGraphs(set);

    std::vector<fs::path> documents = {fs::path(MXKIT_SOURCE_DIR) / "examples/libraries/studiolib/studiolib_mtls.mtlx"};
    for (const auto& entry : fs::directory_iterator(fs::path(MXKIT_SOURCE_DIR) / "examples" / "materials"))
        if (entry.path().extension() == ".mtlx") documents.push_back(entry.path());
    CHECK(documents.size() >= 3);
    for (const fs::path& path : documents) {
        CAPTURE(path.string());
        SearchPath searchPath;
        LoadResult loaded = loadDocument(path, searchPath);
        REQUIRE(loaded.document);
        for (const Diagnostic& d : loaded.diagnostics) CHECK_MESSAGE(d.severity == Severity::Note, formatDiagnostic(d));
        test::checkDocumentNodes(set, loaded.document->root);
        // Bakeable as they are: no file inputs to go missing.
        std::vector<const Element*> todo{&loaded.document->root};
        while (!todo.empty()) {
            const Element* e = todo.back();
            todo.pop_back();
            if (e->category == "input") CHECK(e->type() != "filename");
            for (const Element* c : e->childElements()) todo.push_back(c);
        }
        std::size_t materials = loaded.document->root.childElements("surfacematerial").size();
        CHECK(materials >= 1);
    }
}
