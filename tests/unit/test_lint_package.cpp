// The package/ rules: a package built with mxflatten's library API lints clean; broken one way at a time,
// it gives exactly the one expected finding. Also how lint inputs are recognised as packages.
#include <doctest/doctest.h>

#include <algorithm>

#include "flatten_helpers.h"
#include <nlohmann/json.hpp>

#include "mxkit/flatten/package.h"
#include "mxkit/archive/sha256.h"
#include "mxkit/lint/linter.h"
#include "mxkit/lint/package.h"
#include "mxkit/resolve/filename.h"

using namespace mxkit;
using namespace mxkit::lint;
using namespace flattentest;

namespace {

// A package of a material with a plain texture and a two-tile UDIM texture:
//   pkg/m.mtlx, pkg/textures/{wood.png, tiles.1001.png, tiles.1002.png}, pkg/manifest.json
struct Fixture {
    TempTree tree;
    fs::path dir = tree / "pkg";
    Fixture() {
        tree.write("src/tex/wood.png", "wood pixels");
        tree.write("src/tex/tiles.1001.png", "tile one");
        tree.write("src/tex/tiles.1002.png", "tile two");
        fs::path in = tree.write("src/m.mtlx", mtlx(
            "  <image name=\"wood\" type=\"color3\"><input name=\"file\" type=\"filename\" value=\"tex/wood.png\" /></image>\n"
            "  <image name=\"tiles\" type=\"color3\"><input name=\"file\" type=\"filename\" value=\"tex/tiles.<UDIM>.png\" /></image>\n"));
        FlattenResult r = flatten(in);
        INFO(errorsOf(r.diagnostics));
        REQUIRE(r.document);
        PackageResult p = writePackage(std::move(*r.document), in, dir);
        INFO(errorsOf(p.diagnostics));
        REQUIRE(p.ok);
    }
    std::vector<Finding> lint() {
        LintOptions options;
        options.useConfig = false;
        options.environmentSearchPath = false;
        Linter linter(options);
        FileLint result = linter.lintPackage(dir);
        REQUIRE_FALSE(result.fatal);
        return result.findings;
    }
    // After an edit of the document, its manifest entry re-stated, so that only the edit's own finding remains.
    void relistDocument() {
        std::string doc = readText(dir / "m.mtlx");
        std::string manifest = readText(dir / "manifest.json");
        std::size_t entry = manifest.find("\"path\": \"m.mtlx\"");
        REQUIRE(entry != std::string::npos);
        std::size_t open = manifest.rfind('{', entry), close = manifest.find('}', entry);
        std::string source = nlohmann::json::parse(manifest.substr(open, close - open + 1))["source"];
        nlohmann::json e{{"path", "m.mtlx"}, {"size", doc.size()}, {"sha256", sha256Hex(doc)}, {"source", source}};
        manifest.replace(open, close - open + 1, e.dump());
        tree.write("pkg/manifest.json", manifest);
    }
    void replace(const std::string& relative, const std::string& from, const std::string& to) {
        std::string text = readText(dir / relative);
        std::size_t at = text.find(from);
        REQUIRE(at != std::string::npos);
        text.replace(at, from.size(), to);
        tree.write("pkg/" + relative, text);
    }
};

std::string describe(const std::vector<Finding>& findings) {
    std::string out;
    for (const Finding& f : findings) out += formatDiagnostic(f.diagnostic) + " [" + f.diagnostic.code + "]\n";
    return out;
}

// Exactly one finding, of that rule; returns it.
Finding only(const std::vector<Finding>& findings, const std::string& rule) {
    INFO(describe(findings));
    REQUIRE(findings.size() == 1);
    CHECK(findings[0].diagnostic.code == rule);
    return findings[0];
}

}  // namespace

TEST_CASE("package lint: a package as mxflatten writes it has no findings") {
    Fixture f;
    std::vector<Finding> findings = f.lint();
    CHECK_MESSAGE(findings.empty(), describe(findings));
    // The package stands alone: moved elsewhere, it still checks out.
    fs::path moved = f.tree / "elsewhere/pkg";
    fs::create_directories(moved.parent_path());
    fs::rename(f.dir, moved);
    f.dir = moved;
    findings = f.lint();
    CHECK_MESSAGE(findings.empty(), describe(findings));
}

TEST_CASE("package lint: an edited texture byte is package/hash-mismatch") {
    Fixture f;
    f.replace("textures/wood.png", "wood", "Wood");  // same size, other contents
    Finding finding = only(f.lint(), "package/hash-mismatch");
    CHECK(finding.diagnostic.severity == Severity::Error);
    CHECK(finding.diagnostic.message.find("'textures/wood.png' has SHA-256") != std::string::npos);
    CHECK(finding.diagnostic.location.path() == (f.dir / "manifest.json").string());
    CHECK(finding.diagnostic.location.line > 1);
}

TEST_CASE("package lint: a file of another size is package/hash-mismatch about its size") {
    Fixture f;
    f.tree.write("pkg/textures/wood.png", "longer wood pixels");
    Finding finding = only(f.lint(), "package/hash-mismatch");
    CHECK(finding.diagnostic.message.find("has 18 bytes; the manifest says 11") != std::string::npos);
}

TEST_CASE("package lint: a deleted UDIM tile is package/missing-file at the reference") {
    Fixture f;
    fs::remove(f.dir / "textures/tiles.1002.png");
    Finding finding = only(f.lint(), "package/missing-file");
    CHECK(finding.diagnostic.severity == Severity::Error);
    CHECK(finding.diagnostic.message.find("tile 'textures/tiles.1002.png'") != std::string::npos);
    CHECK(finding.diagnostic.location.path() == (f.dir / "m.mtlx").string());
    CHECK(finding.element == "tiles/file");
}

TEST_CASE("package lint: a deleted plain texture is package/missing-file, reported once") {
    Fixture f;
    fs::remove(f.dir / "textures/wood.png");
    Finding finding = only(f.lint(), "package/missing-file");
    CHECK(finding.diagnostic.message == "'textures/wood.png' is not in the package");
}

TEST_CASE("package lint: all tiles gone is one package/missing-file per tile") {
    Fixture f;
    fs::remove(f.dir / "textures/tiles.1001.png");
    fs::remove(f.dir / "textures/tiles.1002.png");
    std::vector<Finding> findings = f.lint();
    INFO(describe(findings));
    REQUIRE(findings.size() == 2);
    for (const Finding& finding : findings) CHECK(finding.diagnostic.code == "package/missing-file");
}

TEST_CASE("package lint: a stray file is package/unlisted-file, a warning") {
    Fixture f;
    f.tree.write("pkg/textures/notes.txt", "left over");
    Finding finding = only(f.lint(), "package/unlisted-file");
    CHECK(finding.diagnostic.severity == Severity::Warning);
    CHECK(finding.diagnostic.location.path() == (f.dir / "textures/notes.txt").string());
}

TEST_CASE("package lint: a filename rewritten to ../x.png is package/escaping-path") {
    Fixture f;
    SUBCASE("relative") {
        f.replace("m.mtlx", "textures/wood.png", "../x.png");
        f.relistDocument();
        Finding finding = only(f.lint(), "package/escaping-path");
        CHECK(finding.diagnostic.message.find("'../x.png' is outside the package") != std::string::npos);
        CHECK(finding.element == "wood/file");
    }
    SUBCASE("absolute") {
        f.replace("m.mtlx", "textures/wood.png", "/tmp/x.png");
        f.relistDocument();
        Finding finding = only(f.lint(), "package/escaping-path");
        CHECK(finding.diagnostic.message.find("an absolute path") != std::string::npos);
    }
    SUBCASE("a manifest path") {
        f.replace("manifest.json", "\"path\": \"textures/wood.png\"", "\"path\": \"../wood.png\"");
        std::vector<Finding> findings = f.lint();
        INFO(describe(findings));
        // The file itself is now unlisted; nothing outside the package is read.
        REQUIRE(findings.size() == 2);
        CHECK(findings[0].diagnostic.code == "package/escaping-path");
        CHECK(findings[1].diagnostic.code == "package/unlisted-file");
    }
}

TEST_CASE("package lint: an implementation's file= is taken as written, fileprefix aside, as flatten takes it") {
    Fixture f;
    // fileprefix applies to filename values only: "textures/wood.png" names the packaged file, not
    // "textures/textures/wood.png".
    f.replace("m.mtlx", "  <image name=\"wood\"",
              "  <implementation name=\"IM_x\" fileprefix=\"textures/\" file=\"textures/wood.png\" />\n  <image name=\"wood\"");
    f.relistDocument();
    std::vector<Finding> findings = f.lint();
    CHECK_MESSAGE(findings.empty(), describe(findings));
}

TEST_CASE("package lint: an xi:include left in the document is package/xinclude") {
    Fixture f;
    f.replace("m.mtlx", "  <image name=\"wood\"", "  <xi:include href=\"other.mtlx\" />\n  <image name=\"wood\"");
    std::vector<Finding> findings = f.lint();
    INFO(describe(findings));
    // The edit changes the document: its hash no longer matches either.
    REQUIRE(findings.size() == 2);
    std::vector<std::string> rules{findings[0].diagnostic.code, findings[1].diagnostic.code};
    std::sort(rules.begin(), rules.end());
    CHECK(rules == std::vector<std::string>{"package/hash-mismatch", "package/xinclude"});
    for (const Finding& finding : findings)
        if (finding.diagnostic.code == "package/xinclude") {
            CHECK(finding.diagnostic.location.path() == (f.dir / "m.mtlx").string());
            CHECK(finding.diagnostic.message == "the packaged document still includes 'other.mtlx'");
        }
}

TEST_CASE("package lint: a corrupt manifest is package/manifest with line:col") {
    Fixture f;
    SUBCASE("malformed JSON") {
        f.replace("manifest.json", "\"files\": [", "\"files\": [,");
        Finding finding = only(f.lint(), "package/manifest");
        CHECK(finding.diagnostic.message.find("not valid JSON") != std::string::npos);
        CHECK(finding.diagnostic.location.line == 3);
        CHECK(finding.diagnostic.location.column > 1);
    }
    SUBCASE("a missing field") {
        f.replace("manifest.json", "\"sha256\"", "\"sha-256\"");
        std::vector<Finding> findings = f.lint();
        INFO(describe(findings));
        REQUIRE(findings.size() == 2);  // no sha256, and an unknown key
        for (const Finding& finding : findings) CHECK(finding.diagnostic.code == "package/manifest");
        CHECK(findings[0].diagnostic.location.line > 1);
    }
    SUBCASE("the document it names is missing") {
        f.replace("manifest.json", "\"document\": \"m.mtlx\"", "\"document\": \"n.mtlx\"");
        Finding finding = only(f.lint(), "package/manifest");
        CHECK(finding.diagnostic.message == "the document 'n.mtlx' the manifest names is not in the package");
        CHECK(finding.diagnostic.location.line > 1);
    }
    SUBCASE("not an object") {
        f.tree.write("pkg/manifest.json", "[]\n");
        std::vector<Finding> findings = f.lint();
        // What the package should hold is unknown: no file is called unlisted.
        only(findings, "package/manifest");
    }
}

TEST_CASE("package lint: --ignore and configuration apply to the package pass") {
    Fixture f;
    f.tree.write("pkg/stray.txt", "x");
    LintOptions options;
    options.useConfig = false;
    options.environmentSearchPath = false;
    options.ignore = {"package/unlisted-file"};
    Linter linter(options);
    FileLint result = linter.lintPackage(f.dir);
    CHECK_MESSAGE(result.findings.empty(), describe(result.findings));
}

TEST_CASE("package lint: the rules do nothing while linting a file") {
    Fixture f;
    fs::remove(f.dir / "textures/wood.png");
    LintOptions options;
    options.useConfig = false;
    options.environmentSearchPath = false;
    Linter linter(options);
    FileLint result = linter.lintFile(f.dir / "m.mtlx");
    for (const Finding& finding : result.findings) CHECK(finding.diagnostic.code.rfind("package/", 0) != 0);
}

TEST_CASE("package lint: which inputs are packages") {
    Fixture f;
    CHECK(packageFolderOf(f.dir) == f.dir);
    CHECK(packageFolderOf(f.dir / "manifest.json") == f.dir);
    CHECK(packageFolderOf(f.dir / "m.mtlx") == f.dir);
    CHECK_FALSE(packageFolderOf(f.dir / "textures/wood.png"));  // only the folder directly holding a file
    CHECK_FALSE(packageFolderOf(f.tree / "src"));
    CHECK_FALSE(packageFolderOf(f.tree / "src/m.mtlx"));
}

TEST_CASE("package paths: escaping, normalising, tiles") {
    CHECK_FALSE(escapesPackage("textures/a.png"));
    CHECK_FALSE(escapesPackage("textures/../a.png"));
    CHECK(escapesPackage("../a.png"));
    CHECK(escapesPackage("textures/../../a.png"));
    CHECK(escapesPackage("/a.png"));
    CHECK(escapesPackage("C:/a.png"));
    CHECK(escapesPackage("..\\a.png"));
    CHECK_FALSE(escapesPackage("../a.png", "sub"));
    CHECK(escapesPackage("../../a.png", "sub"));
    CHECK(packagePath("./textures//a.png") == "textures/a.png");
    // Tile names as the package check reads them: resolve/filename.h's, within UDIMs 1001 to 1100.
    CHECK(tileNamed("t.<UDIM>.png", "t.1001.png"));
    CHECK_FALSE(tileNamed("t.<UDIM>.png", "t.101.png"));
    CHECK_FALSE(tileNamed("t.<UDIM>.png", "t.10011.png"));
    CHECK(tileNamed("t_<UVTILE>.png", "t_u1_v10.png"));
    CHECK_FALSE(tileNamed("t_<UVTILE>.png", "t_u1_v12.png"));
    CHECK_FALSE(tileNamed("t_<UVTILE>.png", "t_u1v1.png"));
}
