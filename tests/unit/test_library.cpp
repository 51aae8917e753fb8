// Library loading on small library trees written to a temporary folder, and lookups over them.
#include <doctest/doctest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "mxkit/io/reader.h"
#include "mxkit/library/default_libraries.h"
#include "mxkit/library/library.h"

using namespace mxkit;
namespace fs = std::filesystem;

namespace {

// A fresh folder per test, removed afterwards.
struct TempTree {
    fs::path root;
    TempTree() {
        static std::atomic<int> counter{0};
        root = fs::temp_directory_path() /
               ("mxkit_libtest_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        fs::remove_all(root);
        fs::create_directories(root);
    }
    ~TempTree() {
        std::error_code ec;
        fs::remove_all(root, ec);
    }
    fs::path write(const std::string& relative, const std::string& body) {
        fs::path p = root / relative;
        fs::create_directories(p.parent_path());
        std::ofstream(p) << "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n" << body << "</materialx>\n";
        return p;
    }
};

Element parseNode(const std::string& xml) {
    ReadResult r = readDocumentFromString("<materialx version=\"1.39\">" + xml + "</materialx>", "node.mtlx");
    REQUIRE(r.document);
    REQUIRE(!r.document->root.childElements().empty());
    return *r.document->root.childElements().front();
}

std::size_t countCode(const Diagnostics& ds, std::string_view code) {
    std::size_t n = 0;
    for (const Diagnostic& d : ds) n += d.code == code;
    return n;
}

}  // namespace

TEST_CASE("a file both scanned and included is read once, at its first include") {
    TempTree t;
    t.write("mylib/mylib_defs.mtlx",
            "  <nodedef name=\"ND_a\" node=\"a\"><output name=\"out\" type=\"float\"/></nodedef>\n"
            "  <xi:include href=\"mylib_ng.mtlx\"/>\n"
            "  <nodedef name=\"ND_b\" node=\"b\"><output name=\"out\" type=\"float\"/></nodedef>\n");
    t.write("mylib/mylib_ng.mtlx", "  <nodegraph name=\"NG_a\" nodedef=\"ND_a\"/>\n");
    LibrarySet set;
    REQUIRE(set.addRoot(t.root));
    CHECK(set.diagnostics().empty());
    CHECK(set.duplicates().empty());
    auto files = set.files();
    REQUIRE(files.size() == 2);
    CHECK(files[0]->path.filename() == "mylib_defs.mtlx");
    CHECK(files[1]->path.filename() == "mylib_ng.mtlx");
    // The ng file came through the include (line 4 of the defs file), not the scan.
    CHECK(files[1]->includedAt.line == 4);
    CHECK(files[1]->root == t.root);
    // Included content sits where the include stood: ND_a, NG_a, ND_b.
    auto ordered = set.elements("nodedef");
    REQUIRE(ordered.size() == 2);
    REQUIRE(set.implementation("NG_a"));
    CHECK(set.implementation("NG_a")->kind == ImplementationDef::Kind::NodeGraph);
    CHECK(set.fileOf(set.element("NG_a")) == files[1]);
}

TEST_CASE("a file scanned before another includes it is not read again") {
    TempTree t;
    t.write("lib/a_extra.mtlx", "  <nodedef name=\"ND_x\" node=\"x\"><output name=\"out\" type=\"float\"/></nodedef>\n");
    t.write("lib/b_defs.mtlx", "  <xi:include href=\"a_extra.mtlx\"/>\n");
    LibrarySet set;
    set.addRoot(t.root);
    CHECK(set.files().size() == 2);
    CHECK(set.duplicates().empty());
    CHECK(set.diagnostics().empty());
    CHECK_FALSE(set.files()[0]->includedAt.known());
}

TEST_CASE("includes reach files outside the root, resolved beside the including file") {
    TempTree t;
    t.write("shared/common.mtlx", "  <typedef name=\"studio_ramp\"><member name=\"a\" type=\"float\" value=\"0\"/></typedef>\n");
    t.write("root/lib/lib_defs.mtlx", "  <xi:include href=\"../../shared/common.mtlx\"/>\n");
    LibrarySet set;
    set.addRoot(t.root / "root");
    CHECK(set.diagnostics().empty());
    REQUIRE(set.typeDef("studio_ramp"));
    CHECK(set.typeDef("studio_ramp")->members.size() == 1);
    CHECK(set.typeDef("studio_ramp")->semantic == "default");
}

TEST_CASE("duplicate definitions: the first loaded wins and the loser is recorded with both locations") {
    TempTree t;
    t.write("one/a.mtlx", "  <nodedef name=\"ND_x\" node=\"x\"><output name=\"out\" type=\"float\"/></nodedef>\n");
    t.write("one/b.mtlx", "\n  <nodedef name=\"ND_x\" node=\"x\"><output name=\"out\" type=\"color3\"/></nodedef>\n");
    t.write("two/c.mtlx", "  <nodegraph name=\"ND_x\"/>\n");
    LibrarySet set;
    set.addRoot(t.root / "one");
    set.addRoot(t.root / "two");
    REQUIRE(set.duplicates().size() == 2);
    const DuplicateDefinition& d = set.duplicates()[0];
    CHECK(d.name == "ND_x");
    CHECK(fs::path(d.winner.path()).filename() == "a.mtlx");
    CHECK(d.winner.line == 3);
    CHECK(fs::path(d.loser.path()).filename() == "b.mtlx");
    CHECK(d.loser.line == 4);
    CHECK(d.loser.column == 3);
    // Names are unique across categories, as in one MaterialX document.
    CHECK(set.duplicates()[1].loserCategory == "nodegraph");
    CHECK(set.duplicates()[1].winnerCategory == "nodedef");
    REQUIRE(set.nodeDef("ND_x"));
    CHECK(set.nodeDef("ND_x")->type == "float");
    CHECK(set.nodeDefs().size() == 1);
    CHECK(set.nodeGraph("ND_x") == nullptr);
    CHECK(countCode(set.diagnostics(), "library/duplicate-definition") == 2);
    REQUIRE(!set.diagnostics().front().related.empty());
    CHECK(set.diagnostics().front().related.front().location.line == 3);
}

TEST_CASE("problems become located diagnostics and loading goes on") {
    TempTree t;
    fs::path defs = t.write("lib/a.mtlx",
                            "  <xi:include href=\"missing.mtlx\"/>\n"
                            "  <nodedef name=\"ND_ok\" node=\"ok\"><output name=\"out\" type=\"float\"/></nodedef>\n");
    {
        std::ofstream(t.root / "lib/broken.mtlx") << "<materialx version=\"1.39\">\n  <nodedef name=\"x\">\n";
    }
    LibrarySet set;
    set.addRoot(t.root);
    CHECK_FALSE(set.addRoot(t.root / "nope"));
    CHECK(set.nodeDef("ND_ok"));
    REQUIRE(countCode(set.diagnostics(), "xinclude/unresolved") == 1);
    const Diagnostic* unresolved = nullptr;
    const Diagnostic* broken = nullptr;
    for (const Diagnostic& d : set.diagnostics()) {
        if (d.code == "xinclude/unresolved") unresolved = &d;
        if (d.severity == Severity::Error && d.location.path().find("broken.mtlx") != std::string::npos) broken = &d;
    }
    REQUIRE(unresolved);
    CHECK(unresolved->location.str() == defs.string() + ":3:3");
    REQUIRE(broken);
    CHECK(broken->location.known());
    CHECK(countCode(set.diagnostics(), "library/missing-root") == 1);
    CHECK(set.roots().size() == 1);
}

TEST_CASE("an include cycle is loaded once and warned about") {
    TempTree t;
    t.write("lib/a.mtlx", "  <xi:include href=\"b.mtlx\"/>\n");
    t.write("lib/b.mtlx", "  <xi:include href=\"a.mtlx\"/>\n  <nodedef name=\"ND_b\" node=\"b\"><output name=\"out\" type=\"float\"/></nodedef>\n");
    LibrarySet set;
    set.addRoot(t.root);
    CHECK(set.files().size() == 2);
    CHECK(countCode(set.diagnostics(), "xinclude/cycle") == 1);
    CHECK(set.nodeDef("ND_b"));
}

TEST_CASE("a file's namespace qualifies its names and node categories") {
    TempTree t;
    fs::path p = t.root / "ns.mtlx";
    std::ofstream(p) << "<materialx version=\"1.39\" namespace=\"studio\">\n"
                        "  <nodedef name=\"ND_tint\" node=\"tint\"><output name=\"out\" type=\"color3\"/></nodedef>\n"
                        "  <nodegraph name=\"NG_tint\" nodedef=\"ND_tint\"/>\n"
                        "</materialx>\n";
    LibrarySet set;
    REQUIRE(set.addFile(p));
    REQUIRE(set.nodeDef("studio:ND_tint"));
    CHECK(set.nodeDef("ND_tint") == nullptr);
    CHECK(set.nodeDefsFor("studio:tint").size() == 1);
    REQUIRE(set.implementationFor("studio:ND_tint", "genglsl"));
    CHECK(set.implementationFor("studio:ND_tint", "genglsl")->name == "studio:NG_tint");
}

namespace {

const char* kResolutionLibrary =
    "  <nodedef name=\"ND_add_color3\" node=\"add\">\n"
    "    <input name=\"in1\" type=\"color3\"/><input name=\"in2\" type=\"color3\"/>\n"
    "    <output name=\"out\" type=\"color3\"/></nodedef>\n"
    "  <nodedef name=\"ND_add_color3FA\" node=\"add\">\n"
    "    <input name=\"in1\" type=\"color3\"/><input name=\"in2\" type=\"float\"/>\n"
    "    <output name=\"out\" type=\"color3\"/></nodedef>\n"
    "  <nodedef name=\"ND_add_float\" node=\"add\">\n"
    "    <input name=\"in1\" type=\"float\"/><input name=\"in2\" type=\"float\"/>\n"
    "    <output name=\"out\" type=\"float\"/></nodedef>\n"
    "  <nodedef name=\"ND_split_color3\" node=\"split\">\n"
    "    <input name=\"in\" type=\"color3\"/>\n"
    "    <output name=\"r\" type=\"float\"/><output name=\"g\" type=\"float\"/></nodedef>\n"
    "  <nodedef name=\"ND_split_float\" node=\"split\" type=\"float\"><input name=\"in\" type=\"float\"/></nodedef>\n"
    "  <nodedef name=\"ND_shade_v1\" node=\"shade\" version=\"1.0\">\n"
    "    <input name=\"base\" type=\"float\"/><output name=\"out\" type=\"surfaceshader\"/></nodedef>\n"
    "  <nodedef name=\"ND_shade_v2\" node=\"shade\" version=\"2.0\" isdefaultversion=\"true\" inherit=\"ND_shade_v1\">\n"
    "    <input name=\"coat\" type=\"float\"/><input name=\"base\" type=\"float\" value=\"0.8\"/></nodedef>\n"
    "  <nodedef name=\"ND_shade_v3\" node=\"shade\" version=\"3.0\" inherit=\"ND_shade_v2\"/>\n";

}  // namespace

TEST_CASE("nodedef resolution by category, output type and the inputs an instance sets") {
    TempTree t;
    t.write("lib/defs.mtlx", kResolutionLibrary);
    LibrarySet set;
    set.addRoot(t.root);
    REQUIRE(set.diagnostics().empty());

    auto resolve = [&](const std::string& xml) { return set.resolveNodeDef(parseNode(xml)); };
    auto name = [&](const std::string& xml) {
        NodeDefResolution r = resolve(xml);
        return r.nodedef ? r.nodedef->name : "(none: " + r.message + ")";
    };

    CHECK(name("<add name=\"a\" type=\"color3\"><input name=\"in2\" type=\"float\" value=\"1\"/></add>") ==
          "ND_add_color3FA");
    CHECK(name("<add name=\"a\" type=\"color3\"><input name=\"in2\" type=\"color3\"/></add>") == "ND_add_color3");
    // Nothing set: the first of the type in load order, as MaterialX picks.
    CHECK(name("<add name=\"a\" type=\"color3\"/>") == "ND_add_color3");
    CHECK(name("<add name=\"a\" type=\"float\"/>") == "ND_add_float");
    CHECK(resolve("<add name=\"a\" type=\"float\"/>").via == NodeDefResolution::Via::Signature);
    CHECK(name("<split name=\"s\" type=\"multioutput\"><input name=\"in\" type=\"color3\"/></split>") ==
          "ND_split_color3");
    // A legacy nodedef giving its type on itself.
    CHECK(name("<split name=\"s\" type=\"float\"/>") == "ND_split_float");
    // Versions: no version asks for the default one; an explicit version must match exactly.
    CHECK(name("<shade name=\"s\" type=\"surfaceshader\"/>") == "ND_shade_v2");
    CHECK(name("<shade name=\"s\" type=\"surfaceshader\" version=\"1.0\"/>") == "ND_shade_v1");
    // Inherited inputs count, and so does the output inherited from ND_shade_v1.
    CHECK(name("<shade name=\"s\" type=\"surfaceshader\" version=\"3.0\"><input name=\"base\" type=\"float\"/>"
               "<input name=\"coat\" type=\"float\"/></shade>") == "ND_shade_v3");
    CHECK(name("<shade name=\"s\" type=\"surfaceshader\" version=\"1.0\"><input name=\"coat\" type=\"float\"/></shade>")
              .rfind("(none", 0) == 0);
    // Explicit nodedef wins over the signature, even when the signature would pick another.
    NodeDefResolution ex = resolve("<add name=\"a\" type=\"color3\" nodedef=\"ND_add_color3FA\"/>");
    REQUIRE(ex.nodedef);
    CHECK(ex.nodedef->name == "ND_add_color3FA");
    CHECK(ex.via == NodeDefResolution::Via::Explicit);

    NodeDefResolution missing = resolve("<add name=\"a\" type=\"color3\" nodedef=\"ND_nope\"/>");
    CHECK(missing.nodedef == nullptr);
    CHECK(missing.message.find("ND_nope") != std::string::npos);
    NodeDefResolution badType = resolve("<add name=\"a\" type=\"vector3\"/>");
    CHECK(badType.nodedef == nullptr);
    CHECK(badType.message.find("output type") != std::string::npos);
    NodeDefResolution badInput = resolve("<add name=\"a\" type=\"float\"><input name=\"in3\" type=\"float\"/></add>");
    CHECK(badInput.nodedef == nullptr);
    CHECK(badInput.message.find("input") != std::string::npos);
    CHECK(resolve("<nosuch name=\"a\" type=\"float\"/>").message.find("category") != std::string::npos);
}

TEST_CASE("nodedef inheritance merges ports, nearest definition first") {
    TempTree t;
    t.write("lib/defs.mtlx", kResolutionLibrary);
    LibrarySet set;
    set.addRoot(t.root);
    const NodeDef* v3 = set.nodeDef("ND_shade_v3");
    REQUIRE(v3);
    auto chain = set.inheritChain(*v3);
    REQUIRE(chain.size() == 3);
    CHECK(chain[2]->name == "ND_shade_v1");
    auto inputs = set.allInputs(*v3);
    REQUIRE(inputs.size() == 2);
    CHECK(inputs[0].name == "base");
    CHECK(inputs[0].element->attribute("value") == "0.8");  // v2's override, in v1's place
    CHECK(inputs[1].name == "coat");
    REQUIRE(set.allOutputs(*v3).size() == 1);
    CHECK(set.allOutputs(*v3)[0].type == "surfaceshader");
    CHECK(v3->type.empty());  // its own declaration has no output; resolution uses the inherited one
    CHECK(set.outputType(*v3) == "surfaceshader");
}

TEST_CASE("implementations per target follow targetdef inheritance, then generic ones") {
    TempTree t;
    t.write("targets/genglsl.mtlx", "  <targetdef name=\"genglsl\"/>\n");
    t.write("targets/essl.mtlx", "  <targetdef name=\"essl\" inherit=\"genglsl\"/>\n");
    t.write("targets/genosl.mtlx", "  <targetdef name=\"genosl\"/>\n");
    t.write("lib/lib_defs.mtlx",
            "  <nodedef name=\"ND_n\" node=\"n\"><output name=\"out\" type=\"float\"/></nodedef>\n"
            "  <nodedef name=\"ND_m\" node=\"m\"><output name=\"out\" type=\"float\"/></nodedef>\n"
            "  <nodegraph name=\"NG_n\" nodedef=\"ND_n\"/>\n");
    t.write("lib/genglsl/lib_genglsl_impl.mtlx",
            "  <implementation name=\"IM_n_genglsl\" nodedef=\"ND_n\" target=\"genglsl\" file=\"n.glsl\"/>\n"
            "  <implementation name=\"IM_m_gpu\" nodedef=\"ND_m\" target=\"genmsl, genglsl\" file=\"m.glsl\"/>\n");
    LibrarySet set;
    set.addRoot(t.root);
    CHECK(set.matchingTargets("essl") == std::vector<std::string>{"essl", "genglsl"});
    CHECK(set.matchingTargets("unknown") == std::vector<std::string>{"unknown"});
    REQUIRE(set.implementationFor("ND_n", "essl"));
    CHECK(set.implementationFor("ND_n", "essl")->name == "IM_n_genglsl");
    CHECK(set.implementationFor("ND_n", "genglsl")->name == "IM_n_genglsl");
    CHECK(set.implementationFor("ND_n", "genosl")->name == "NG_n");
    CHECK(set.implementationFor("ND_m", "essl")->name == "IM_m_gpu");
    CHECK(set.implementationFor("ND_m", "genosl") == nullptr);
    CHECK(set.implementationsOf("ND_n").size() == 2);
    CHECK(set.implementation("IM_n_genglsl")->element->attribute("file") == "n.glsl");
}

TEST_CASE("library roots: --library folders in order, then the embedded root unless dropped") {
    LibraryRootOptions options;
    options.useDefaultLibraries = false;
    options.extraRoots = {"/studio/a", "/studio/b"};
    CHECK(libraryRoots(options) == std::vector<fs::path>{"/studio/a", "/studio/b"});
    options.useDefaultLibraries = true;
    std::vector<fs::path> withEmbedded = libraryRoots(options);
    REQUIRE(withEmbedded.size() == 3);  // the tests run from the build tree, where the embedded root exists
    CHECK(withEmbedded[0] == "/studio/a");
    CHECK(withEmbedded[2] == *embeddedLibraryRoot());
    options.useDefaultLibraries = false;

    TempTree t;
    t.write("first/x.mtlx", "  <nodedef name=\"ND_x\" node=\"x\"><output name=\"out\" type=\"float\"/></nodedef>\n");
    t.write("second/x.mtlx", "  <nodedef name=\"ND_x\" node=\"x\"><output name=\"out\" type=\"color3\"/></nodedef>\n");
    options.extraRoots = {t.root / "first", t.root / "second"};
    LibrarySet set = loadLibraries(options);
    REQUIRE(set.nodeDef("ND_x"));
    CHECK(set.nodeDef("ND_x")->type == "float");
    CHECK(set.roots().size() == 2);
    CHECK(set.duplicates().size() == 1);
}

TEST_CASE("sharedLibraryRead: the read a library set made, while the file is unchanged") {
    TempTree t;
    fs::path defs = t.write("mylib/mylib_defs.mtlx",
                            "  <nodedef name=\"ND_a\" node=\"a\"><output name=\"out\" type=\"float\"/></nodedef>\n");
    fs::path other = t.write("elsewhere/b.mtlx", "");
    CHECK_FALSE(sharedLibraryRead(defs, {}));  // no set has read it yet
    LibrarySet set;
    REQUIRE(set.addRoot(t.root / "mylib"));
    const LibraryFile* file = set.findFile(defs);
    REQUIRE(file);
    REQUIRE(file->document);
    std::optional<SharedRead> shared = sharedLibraryRead(defs, {});
    REQUIRE(shared);
    CHECK(shared->document.get() == file->document);  // the same model, not a copy
    CHECK(shared->diagnostics.empty());
    CHECK_FALSE(sharedLibraryRead(other, {}));
    ReadLimits tighter;
    tighter.maxElementDepth = 3;
    CHECK_FALSE(sharedLibraryRead(defs, tighter));  // read with other limits: not the same read
    // An edited file (another size) is not the one the set read.
    std::ofstream(defs, std::ios::app) << "<!-- edited -->\n";
    CHECK_FALSE(sharedLibraryRead(defs, {}));
}

TEST_CASE("sets that load the same file share its definition records and keep their own files") {
    TempTree t;
    fs::path defs = t.write("shared/shared_defs.mtlx",
                            "  <nodedef name=\"ND_s\" node=\"s\"><output name=\"out\" type=\"float\"/></nodedef>\n"
                            "  <implementation name=\"IM_s\" nodedef=\"ND_s\" target=\"cpu\"/>\n");
    fs::path first = t.write("first/first_defs.mtlx", "  <typedef name=\"firsttype\"/>\n");
    LibrarySet a, b;
    REQUIRE(a.addRoot(t.root / "shared"));
    REQUIRE(b.addRoot(t.root / "first"));
    REQUIRE(b.addRoot(t.root / "shared"));
    const NodeDef* inA = a.nodeDef("ND_s");
    REQUIRE(inA);
    CHECK(b.nodeDef("ND_s") == inA);  // one record, made when the file was read
    CHECK(b.implementation("IM_s") == a.implementation("IM_s"));
    // Each set's own file: b found it through another root, second.
    REQUIRE(a.fileOf(inA->element));
    REQUIRE(b.fileOf(inA->element));
    CHECK(a.fileOf(inA->element) != b.fileOf(inA->element));
    CHECK(a.fileOf(inA->element)->path == defs);
    CHECK(b.fileOf(inA->element)->root == t.root / "shared");
    CHECK(b.fileOf(b.element("firsttype"))->path == first);
    CHECK(a.fileOf(b.element("firsttype")) == nullptr);        // not a file of a
    CHECK(a.fileOf(&inA->element->children.front()) == nullptr);  // not a top-level element
    CHECK(a.nodeDefs().size() == 1);
    CHECK(b.nodeDefs().size() == 1);
}

TEST_CASE("a set moved from keeps nothing of the set it was moved to") {
    TempTree t;
    t.write("mylib/mylib_defs.mtlx",
            "  <nodedef name=\"ND_a\" node=\"a\"><output name=\"out\" type=\"float\"/></nodedef>\n");
    LibrarySet from;
    REQUIRE(from.addRoot(t.root / "mylib"));
    LibrarySet to = std::move(from);
    // Adding to the moved-from set (valid, if unusual) must not reach into `to`'s indexes.
    ReadResult more = readDocumentFromString(
        "<materialx version=\"1.39\"><nodedef name=\"ND_a2\" node=\"a\"><output name=\"out\" type=\"float\"/>"
        "</nodedef></materialx>",
        "more.mtlx");
    REQUIRE(more.document);
    from.addDocument(*more.document);
    CHECK(to.elements("nodedef").size() == 1);
    CHECK(to.nodeDefsFor("a").size() == 1);
    CHECK(from.nodeDefsFor("a").size() == 1);
    CHECK(from.nodeDef("ND_a2"));
}

TEST_CASE("a legacy library file's upgrade reaches the files it includes, as MaterialX upgrades after importing") {
    TempTree t;
    // The included file states 1.39, but the 1.38 file including it is upgraded with its elements in it:
    // 1.38's channels= becomes nodes there too. On its own, the included file keeps what it says.
    fs::path included = t.write("lib/lib_ng.mtlx",
                                "  <nodegraph name=\"NG_a\" nodedef=\"ND_a\">\n"
                                "    <constant name=\"k\" type=\"color3\"/>\n"
                                "    <add name=\"a\" type=\"float\"><input name=\"in1\" type=\"float\" nodename=\"k\" channels=\"r\"/></add>\n"
                                "    <output name=\"out\" type=\"float\" nodename=\"a\"/>\n"
                                "  </nodegraph>\n");
    fs::path legacy = t.root / "lib" / "lib_defs.mtlx";
    std::ofstream(legacy) << "<?xml version=\"1.0\"?>\n<materialx version=\"1.38\">\n"
                             "  <nodedef name=\"ND_a\" node=\"a\"><output name=\"out\" type=\"float\"/></nodedef>\n"
                             "  <xi:include href=\"lib_ng.mtlx\"/>\n"
                             "</materialx>\n";
    auto channelsOf = [](const LibrarySet& set) {
        const Element* graph = set.nodeGraph("NG_a");
        REQUIRE(graph);
        const Element* add = graph->findChild("a");
        REQUIRE(add);
        return std::string(add->findChild("in1")->attribute("channels"));
    };
    LibrarySet upgraded;
    REQUIRE(upgraded.addFile(legacy));
    CHECK(channelsOf(upgraded).empty());
    CHECK(upgraded.nodeGraph("NG_a")->findChild("a")->findChild("in1")->attribute("nodename") != "k");
    // The file read alone (its shared read, which the first set also took) is the file as it says.
    LibrarySet alone;
    REQUIRE(alone.addFile(included));
    CHECK(channelsOf(alone) == "r");
    // A current file including it changes nothing either.
    fs::path current = t.write("other/other_defs.mtlx", "  <xi:include href=\"../lib/lib_ng.mtlx\"/>\n");
    LibrarySet through;
    REQUIRE(through.addFile(current));
    CHECK(channelsOf(through) == "r");
}
