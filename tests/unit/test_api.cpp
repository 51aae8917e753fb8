// The public C++ API (mxkit/mxkit.h and the capability headers it includes): each call gives what the tool
// built on the same module gives.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "mxkit/library/default_libraries.h"
#include "mxkit/platform/code_location.h"
#include "mxkit/mxkit.h"

namespace fs = std::filesystem;

namespace {

const fs::path kData = MXKIT_TEST_DATA;

// Sets an environment variable for the scope of a test, restoring what was there.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        if (value) ::setenv(name, value, 1);
        else ::unsetenv(name);
    }
    ~ScopedEnv() {
        if (old_) ::setenv(name_, old_->c_str(), 1);
        else ::unsetenv(name_);
    }

private:
    const char* name_;
    std::optional<std::string> old_;
};

fs::path scratchFolder(const std::string& name) {
    fs::path dir = fs::temp_directory_path() / ("mxkit-test-api-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

}  // namespace

// The tests have mxkit's code compiled in, as the tools do: it runs from the test program, not from a
// libmxkit (a program linking libmxkit is cli: test_api_example's and cli: test_install's consumer).
TEST_CASE("the embedded libraries are found from the file mxkit's code runs from") {
    ScopedEnv a("MXKIT_LIBRARIES", nullptr), b("MXKIT_LIBRARIES_DIR", nullptr);
    const mxkit::CodeLocation& code = mxkit::codeLocation();
    CHECK(code.program);
    CHECK(code.file.is_absolute());
    CHECK(code.file.filename() == "mxkit_unit_tests");
    mxkit::LibraryRootSearch search = mxkit::findEmbeddedLibraryRoot();
    REQUIRE(search.root);
    REQUIRE(!search.looked.empty());
    // The first place looked at is the installed layout's, from the program's folder
    // (build/tests/../share/mxkit/libraries); in the build tree the source tree's libraries/ follows.
    CHECK(search.looked.front().why == "beside mxkit_unit_tests");
    CHECK(search.looked.front().folder.parent_path().parent_path().filename() == "share");
    CHECK(search.looked.front().folder.string().find("/tests/") == std::string::npos);
    CHECK(fs::exists(*search.root / "stdlib"));
}

TEST_CASE("an installed tool looks in share/mxkit/libraries beside its bin folder") {
    auto candidates = mxkit::libraryRootCandidates("/opt/studio/bin/mxlint", true);
    REQUIRE(candidates.size() == 1);
    CHECK(candidates[0].folder == fs::path("/opt/studio/share/mxkit/libraries"));
    CHECK(candidates[0].why == "beside mxlint");
    // The image plugin is in the library folder beside it, as the build tree's lib/ is beside apps/.
    CHECK(mxkit::installedLibraryFolder({"/opt/studio/bin/mxlint", true}) == fs::path("/opt/studio/lib"));
    CHECK(mxkit::installedLibraryFolder({"/opt/studio/lib/libmxkit.so.0.1", false}) == fs::path("/opt/studio/lib"));
}

TEST_CASE("a program of the build tree finds the build's lib/, wherever in the tree it is") {
    // The install's library folder may be lib/x86_64-linux-gnu (prefix /usr): a path from bin/ to it means
    // nothing in the build tree, whose plugins are always in build/lib.
    const mxkit::CodeLocation& self = mxkit::codeLocation();
    REQUIRE(self.program);
    const fs::path buildLib = mxkit::installedLibraryFolder(self);
    CHECK(fs::exists(buildLib / "libmxkit_oiio.so"));
    CHECK(fs::exists(buildLib / "libmxkit_png.so"));
    CHECK(mxkit::installedLibraryFolder({self.file.parent_path() / "deeper" / "still" / "program", true}) == buildLib);
}

TEST_CASE("an installed libmxkit looks in share/mxkit/libraries beside its lib folder") {
    auto candidates = mxkit::libraryRootCandidates("/opt/studio/lib/libmxkit.so.0.1");
    REQUIRE(candidates.size() == 1);  // outside the build tree: no source tree to fall back on
    CHECK(candidates[0].folder == fs::path("/opt/studio/share/mxkit/libraries"));
}

TEST_CASE("MXKIT_LIBRARIES and setLibrariesFolder override the search, and a missing folder says where it looked") {
    fs::path dir = scratchFolder("override");
    fs::create_directories(dir / "libs" / "stdlib");
    {
        ScopedEnv env("MXKIT_LIBRARIES", (dir / "libs").c_str());
        CHECK(mxkit::librariesFolder() == dir / "libs");
    }
    {
        ScopedEnv env("MXKIT_LIBRARIES", (dir / "missing").c_str());
        CHECK_FALSE(mxkit::librariesFolder());
        mxkit::LibraryRootSearch search = mxkit::findEmbeddedLibraryRoot();
        std::string message = mxkit::librariesNotFoundMessage(search);
        CHECK(message.rfind("libraries not found: " + (dir / "missing").string() + " (MXKIT_LIBRARIES)", 0) == 0);
        // Loading reports it once, instead of every node being unknown later.
        mxkit::Libraries libraries;
        CHECK_FALSE(libraries.ok());
        REQUIRE(libraries.diagnostics().size() == 1);
        CHECK(libraries.diagnostics()[0].code == "library/no-embedded-root");
        // Linting stops with the same reason rather than reporting unknown nodes.
        mxkit::LintReport report = mxkit::lintFiles({kData / "eval" / "graph.mtlx"});
        REQUIRE(report.fatal);
        CHECK(report.fatal->message.rfind("libraries not found: ", 0) == 0);
        CHECK(report.findings.empty());

        // The API's override comes before the environment's.
        mxkit::setLibrariesFolder(dir / "libs");
        CHECK(mxkit::librariesFolder() == dir / "libs");
        mxkit::setLibrariesFolder(std::nullopt);
        CHECK_FALSE(mxkit::librariesFolder());
    }
    fs::remove_all(dir);
}

TEST_CASE("evaluate gives a node output's value at a point in one call") {
    mxkit::Libraries libraries;
    REQUIRE(libraries.ok());
    mxkit::EvalSettings settings;
    settings.uv = {0.25f, 0.75f};
    mxkit::Evaluation e = mxkit::evaluate(kData / "eval" / "graph.mtlx", "g/out", settings, libraries);
    REQUIRE(e.ok);
    REQUIRE(e.outputs.size() == 1);
    CHECK(e.outputs[0].type == "color3");
    REQUIRE(e.outputs[0].components.size() == 3);
    CHECK(e.outputs[0].components[0] == doctest::Approx(0.5f));
    CHECK(e.outputs[0].components[1] == doctest::Approx(0.75f));
    CHECK(e.outputs[0].components[2] == doctest::Approx(0.25f));
    CHECK(e.outputs[0].text == "0.5, 0.75, 0.25");
    CHECK_FALSE(e.constant);

    settings.overrides = {"top.in2=4"};
    e = mxkit::evaluate(kData / "eval" / "graph.mtlx", "top", settings, libraries);
    REQUIRE(e.ok);
    CHECK(e.outputs[0].components[0] == doctest::Approx(5.5f));
    CHECK(e.constant);
}

TEST_CASE("evaluate reports bad input as diagnostics with their place") {
    mxkit::Libraries libraries;
    mxkit::Evaluation e = mxkit::evaluate(kData / "eval" / "graph.mtlx", "unknown", {}, libraries);
    CHECK_FALSE(e.ok);
    REQUIRE(!e.diagnostics.empty());
    CHECK(e.diagnostics.back().location.line == 29);

    mxkit::EvalSettings bad;
    bad.overrides = {"no-dot-here"};
    e = mxkit::evaluate(kData / "eval" / "graph.mtlx", "top", bad, libraries);
    CHECK_FALSE(e.ok);
    REQUIRE(e.diagnostics.size() == 1);
    CHECK(e.diagnostics[0].code == "eval/settings");
    CHECK(e.diagnostics[0].message == "--set takes NODE.INPUT=VALUE, not 'no-dot-here'");
    // mxeval refuses the same settings with the same words before it evaluates (checkEvalSettings).
    REQUIRE(mxkit::checkEvalSettings(bad));
    CHECK(mxkit::checkEvalSettings(bad)->message == e.diagnostics[0].message);
    CHECK_FALSE(mxkit::checkEvalSettings({}));

    mxkit::EvalSettings flat;
    flat.resolution = {0, 16};
    e = mxkit::evaluate(kData / "eval" / "graph.mtlx", "top", flat, libraries);
    CHECK_FALSE(e.ok);
    REQUIRE(e.diagnostics.size() == 1);
    CHECK(e.diagnostics[0].message == "the resolution 0x16 is not positive");

    mxkit::EvalSettings singular;  // the 3x3 part's second row is zero
    singular.transform = std::array<double, 16>{1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    e = mxkit::evaluate(kData / "eval" / "graph.mtlx", "top", singular, libraries);
    CHECK_FALSE(e.ok);
    REQUIRE(!e.diagnostics.empty());
    CHECK(e.diagnostics.back().code == "eval/settings");
    CHECK(e.diagnostics.back().message.find("the matrix is singular") != std::string::npos);

    e = mxkit::evaluate(kData / "eval" / "does-not-exist.mtlx", "top", {}, libraries);
    CHECK_FALSE(e.ok);
    CHECK(!e.diagnostics.empty());
}

TEST_CASE("nodedefs are looked up by name and resolved for a node as the tools resolve them") {
    mxkit::Libraries libraries;
    std::optional<mxkit::NodeDefInfo> add = mxkit::findNodeDef(libraries, "ND_add_float");
    REQUIRE(add);
    CHECK(add->node == "add");
    CHECK(add->type == "float");
    REQUIRE(add->inputs.size() >= 2);
    CHECK(add->inputs[0].name == "in1");
    CHECK(add->location.known());
    CHECK_FALSE(mxkit::findNodeDef(libraries, "ND_no_such_thing"));

    mxkit::Diagnostics why;
    std::optional<mxkit::NodeDefInfo> scaled = mxkit::resolveNodeDef(kData / "eval" / "graph.mtlx", "g/scaled", libraries, why);
    REQUIRE(scaled);
    CHECK(scaled->name == "ND_multiply_float");
    CHECK_FALSE(mxkit::resolveNodeDef(kData / "eval" / "graph.mtlx", "unknown", libraries, why));
    REQUIRE(!why.empty());
    CHECK(why.back().location.line == 29);
}

TEST_CASE("a document is read with its top-level elements and problems") {
    mxkit::Libraries libraries;
    mxkit::DocumentInfo doc = mxkit::readDocument(kData / "eval" / "graph.mtlx", libraries);
    REQUIRE(doc.ok);
    CHECK(doc.version == "1.39");
    REQUIRE(doc.elements.size() == 5);
    CHECK(doc.elements[0].category == "nodegraph");
    CHECK(doc.elements[0].name == "g");
    CHECK(doc.elements[1].type == "float");

    fs::path dir = scratchFolder("read");
    std::ofstream(dir / "broken.mtlx") << "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n  <add name=\"a\"\n";
    doc = mxkit::readDocument(dir / "broken.mtlx", libraries);
    CHECK_FALSE(doc.ok);
    REQUIRE(!doc.diagnostics.empty());
    CHECK(doc.diagnostics[0].location.line >= 3);
    fs::remove_all(dir);
}

TEST_CASE("lintString lints text as the file it names, as lintFiles lints the file") {
    const std::string text = "<?xml version=\"1.0\"?>\n"
                             "<materialx version=\"1.39\">\n"
                             "  <mystery name=\"m\" type=\"float\" />\n"
                             "</materialx>\n";
    fs::path dir = scratchFolder("lint");
    std::ofstream(dir / "m.mtlx") << text;
    mxkit::LintReport fromFile = mxkit::lintFiles({dir / "m.mtlx"});
    mxkit::LintReport fromText = mxkit::lintString(text, dir / "unsaved.mtlx");
    REQUIRE_FALSE(fromFile.fatal);
    REQUIRE_FALSE(fromText.fatal);
    REQUIRE(fromFile.findings.size() == fromText.findings.size());
    bool unknown = false;
    for (const mxkit::LintFinding& f : fromText.findings) {
        if (f.diagnostic.code != "spec/unknown-node") continue;
        unknown = true;
        CHECK(f.diagnostic.location.path() == (dir / "unsaved.mtlx").string());
        CHECK(f.diagnostic.location.line == 3);
        CHECK(f.diagnostic.location.column == 3);
    }
    CHECK(unknown);
    CHECK(fromText.errors() >= 1);
    fs::remove_all(dir);
}

TEST_CASE("flattenFile and bakeFile write what mxflatten and mxbake write") {
    mxkit::Libraries libraries;
    fs::path dir = scratchFolder("flatten");
    mxkit::Flattening flat = mxkit::flattenFile(kData / "eval" / "graph.mtlx", dir / "flat.mtlx", {}, libraries);
    REQUIRE(flat.ok);
    CHECK(fs::exists(dir / "flat.mtlx"));
    CHECK(mxkit::readDocument(dir / "flat.mtlx", libraries).elements.size() == 5);
    // An output folder that does not exist is refused before anything is read, as mxflatten refuses it.
    flat = mxkit::flattenFile(kData / "eval" / "graph.mtlx", dir / "missing" / "flat.mtlx", {}, libraries);
    CHECK_FALSE(flat.ok);
    REQUIRE(flat.diagnostics.size() == 1);
    CHECK(flat.diagnostics[0].code == "flatten/output");
    CHECK(flat.diagnostics[0].message == "the folder of '" + (dir / "missing" / "flat.mtlx").string() + "' does not exist");
    CHECK(flat.files.empty());

    mxkit::BakeSettings settings;
    settings.element = "g/out";
    settings.width = settings.height = 8;
    // The graph's red passes 1 at some texels: a float image holds it (8 bits would refuse it, bake/range).
    mxkit::Baking baked = mxkit::bakeFile(kData / "eval" / "graph.mtlx", dir / "out.exr", settings, libraries);
    REQUIRE(baked.ok);
    REQUIRE(baked.outputs.size() == 1);
    CHECK(fs::exists(dir / "out.exr"));

    // Every material of a document, into a folder, with the baked document beside the images.
    mxkit::BakeSettings materials;
    materials.width = materials.height = 8;
    fs::path marble = fs::path(MXKIT_TEST_DATA).parent_path().parent_path() / "examples" / "materials" / "marble.mtlx";
    mxkit::Baking folder = mxkit::bakeFile(marble, dir / "baked", materials, libraries);
    REQUIRE(folder.ok);
    REQUIRE(folder.document);
    CHECK(fs::exists(*folder.document));
    bool image = false;
    for (const mxkit::BakedImage& o : folder.outputs) {
        CHECK(o.material == "M_marble");
        if (!o.folded) image = fs::exists(o.path) && o.path.parent_path() == dir / "baked";
    }
    CHECK(image);

    settings.format = "gif";
    baked = mxkit::bakeFile(kData / "eval" / "graph.mtlx", dir / "out2.png", settings, libraries);
    CHECK_FALSE(baked.ok);
    CHECK_FALSE(fs::exists(dir / "out2.png"));
    fs::remove_all(dir);
}

TEST_CASE("bakeFile takes mxbake's options: node output, depth, udims, geometry, mesh, name, shard") {
    mxkit::Libraries libraries;
    fs::path dir = scratchFolder("bake-options");
    mxkit::BakeSettings settings;
    settings.width = settings.height = 4;

    // --node-output, --depth: one output of a multi-output node, as 16-bit.
    settings.element = "parts";
    settings.nodeOutput = "outy";
    settings.depth = "16";
    mxkit::Baking baked = mxkit::bakeFile(kData / "bake" / "multioutput.mtlx", dir / "y.png", settings, libraries);
    REQUIRE(baked.ok);
    REQUIRE(baked.outputs.size() == 1);
    CHECK(baked.outputs[0].type == "float");
    CHECK(baked.outputs[0].width == 4);
    CHECK(fs::exists(dir / "y.png"));

    // --udims: one image per tile.
    settings = {};
    settings.width = settings.height = 4;
    settings.element = "g/out";
    settings.udims = {1001, 1002};
    baked = mxkit::bakeFile(kData / "eval" / "graph.mtlx", dir / "tile.<UDIM>.exr", settings, libraries);
    REQUIRE(baked.ok);
    REQUIRE(baked.outputs.size() == 2);
    CHECK(baked.outputs[0].udim == 1001);
    CHECK(baked.outputs[1].udim == 1002);
    CHECK(fs::exists(dir / "tile.1002.exr"));

    // --shard 1/2 of those two tiles bakes the second only.
    settings.shardIndex = 1;
    settings.shardCount = 2;
    baked = mxkit::bakeFile(kData / "eval" / "graph.mtlx", dir / "shard.<UDIM>.exr", settings, libraries);
    REQUIRE(baked.ok);
    REQUIRE(baked.outputs.size() == 1);
    CHECK(baked.outputs[0].udim == 1002);

    // --name: a material's images named by the template.
    settings = {};
    settings.width = settings.height = 4;
    settings.nameTemplate = "$INPUT-of-$MATERIAL.$EXT";
    fs::path marble = fs::path(MXKIT_TEST_DATA).parent_path().parent_path() / "examples" / "materials" / "marble.mtlx";
    baked = mxkit::bakeFile(marble, dir / "named", settings, libraries);
    REQUIRE(baked.ok);
    bool named = false;
    for (const mxkit::BakedImage& o : baked.outputs)
        if (!o.folded) named = named || o.path.filename() == o.input + "-of-M_marble.png";
    CHECK(named);

    // --mesh with --uv-set and --padding: the mesh's uv layout; a uv set it lacks is refused as mxbake refuses it.
    std::ofstream(dir / "quad.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                       "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";
    settings = {};
    settings.width = settings.height = 4;
    settings.element = "g/out";
    settings.mesh = dir / "quad.obj";
    settings.padding = 1;
    baked = mxkit::bakeFile(kData / "eval" / "graph.mtlx", dir / "mesh.exr", settings, libraries);
    REQUIRE(baked.ok);
    CHECK(fs::exists(dir / "mesh.exr"));
    settings.uvSet = 3;
    baked = mxkit::bakeFile(kData / "eval" / "graph.mtlx", dir / "mesh3.exr", settings, libraries);
    CHECK_FALSE(baked.ok);
    REQUIRE(baked.diagnostics.size() == 1);
    CHECK(baked.diagnostics[0].code == "bake/options");
    CHECK(baked.diagnostics[0].message.find("uv set 3 does not exist") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "mesh3.exr"));
    // --transform: a placement bakes; a singular one is refused as mxbake refuses it.
    settings.uvSet = 0;
    settings.transform = std::array<double, 16>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1};
    baked = mxkit::bakeFile(kData / "eval" / "graph.mtlx", dir / "moved.exr", settings, libraries);
    CHECK(baked.ok);
    settings.transform = std::array<double, 16>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
    baked = mxkit::bakeFile(kData / "eval" / "graph.mtlx", dir / "flat.exr", settings, libraries);
    CHECK_FALSE(baked.ok);
    REQUIRE(baked.diagnostics.size() == 1);
    CHECK(baked.diagnostics[0].code == "bake/options");
    CHECK(baked.diagnostics[0].message.find("--transform: the matrix is singular") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "flat.exr"));

    // --geometry uv: the position is (u, v, 0) instead of the quad's (2u - 1, 2v - 1, 0).
    std::ofstream(dir / "position.mtlx") << "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n"
                                            "  <position name=\"p\" type=\"vector3\" />\n</materialx>\n";
    settings = {};
    settings.width = settings.height = 2;
    settings.element = "p";
    settings.geometry = mxkit::Geometry::Plane;
    CHECK(mxkit::bakeFile(dir / "position.mtlx", dir / "uv.png", settings, libraries).ok);
    settings.geometry = mxkit::Geometry::BakeQuad;  // negative positions: 8 bits refuse them (bake/range)
    baked = mxkit::bakeFile(dir / "position.mtlx", dir / "quad.png", settings, libraries);
    CHECK_FALSE(baked.ok);
    CHECK_FALSE(fs::exists(dir / "quad.png"));
    fs::remove_all(dir);
}

TEST_CASE("bakeFile refuses the options mxbake refuses, with its messages, before reading anything") {
    mxkit::Libraries libraries;
    auto refusal = [&](const mxkit::BakeSettings& settings) {
        mxkit::Baking baked = mxkit::bakeFile("/nonexistent/never-read.mtlx", "/nonexistent/out.png", settings, libraries);
        REQUIRE_FALSE(baked.ok);
        REQUIRE(baked.diagnostics.size() == 1);
        CHECK(baked.diagnostics[0].code == "bake/options");
        return baked.diagnostics[0].message;
    };
    mxkit::BakeSettings s;
    s.format = "gif";
    CHECK(refusal(s) == "unknown --format 'gif' (png, exr, tif, jpg)");
    s = {};
    s.depth = "12";
    CHECK(refusal(s) == "unknown --depth '12' (8, 16, half, float)");
    s = {};
    s.format = "jpg";
    s.depth = "16";
    CHECK(refusal(s) == "jpg images cannot hold --depth 16");
    s = {};
    s.samples = 0;
    CHECK(refusal(s) == "--samples 0 is outside 1..64");
    s = {};
    s.threads = -2;
    CHECK(refusal(s) == "--threads -2 is negative");
    s = {};
    s.udims = {1001, 999};
    CHECK(refusal(s) == "999 is not a UDIM tile number");
    s = {};
    s.shardIndex = 2;
    s.shardCount = 2;
    CHECK(refusal(s) == "--shard 2/2 is not I/N with 0 <= I < N");
    s = {};
    s.width = 0;
    CHECK(refusal(s).find("is not positive") != std::string::npos);
    s = {};
    s.nodeOutput = "outx";
    CHECK(refusal(s) == "--node-output outx needs the ELEMENT whose output it is");
    s = {};
    s.mesh = "/nonexistent/mesh.obj";
    s.uvSet = -1;
    CHECK(refusal(s) == "--uv-set -1 is negative");
}

TEST_CASE("diffLibraries compares two versions of a library as mxdiff does") {
    mxkit::DiffSettings settings;
    settings.looks = false;
    mxkit::LibraryDiff d = mxkit::diffLibraries(kData / "diff" / "kinds" / "old.mtlx", kData / "diff" / "kinds" / "new.mtlx", settings);
    REQUIRE(d.ok);
    REQUIRE(!d.changes.empty());
    CHECK(d.breaking + d.look + d.compatible == d.changes.size());
    CHECK(d.breaking > 0);
    CHECK(d.evaluated == 0);
    bool removed = false;
    for (const mxkit::LibraryChange& c : d.changes) {
        CHECK(!c.kind.empty());
        CHECK(!c.message.empty());
        if (c.kind == "input-removed") {
            removed = true;
            CHECK(c.impact == mxkit::ChangeImpact::Breaking);
            CHECK(c.location.known());
        }
    }
    CHECK(removed);

    // Looks: the nodedefs whose implementation changed are evaluated.
    mxkit::LibraryDiff look = mxkit::diffLibraries(kData / "diff" / "look" / "old.mtlx", kData / "diff" / "look" / "new.mtlx");
    REQUIRE(look.ok);
    CHECK(look.evaluated > 0);
    CHECK(look.look > 0);

    mxkit::LibraryDiff missing = mxkit::diffLibraries(kData / "diff" / "nowhere.mtlx", kData / "diff" / "kinds" / "new.mtlx");
    CHECK_FALSE(missing.ok);
    CHECK(hasErrors(missing.diagnostics));
}

TEST_CASE("version names libmxkit's release and MaterialX's") {
    CHECK(!mxkit::version().empty());
    CHECK(mxkit::materialxVersion() == "1.39");
}
