// Library packages (mxflatten --package OUT LIBRARY_FOLDER): examples/' studiolib packaged for one and
// for all targets, as a folder and as an archive; the package lints clean, loads as a library and evaluates
// like the original; broken one way at a time, mxlint's package pass reports it, folder and archive alike.
#include <doctest/doctest.h>

#include <algorithm>

#include "flatten_helpers.h"
#include <nlohmann/json.hpp>

#include "mxkit/archive/archive.h"
#include "mxkit/archive/sha256.h"
#include "mxkit/flatten/package.h"
#include "mxkit/lint/linter.h"

using namespace mxkit;
using namespace flattentest;

namespace {

fs::path studiolib() { return examplesLibraries() / "studiolib"; }

// The embedded libraries with `root` in front, as `--library root` loads them.
LibrarySet librariesWith(const fs::path& root) {
    LibraryRootOptions roots;
    roots.extraRoots = {root};
    return loadLibraries(roots);
}

PackageResult package(const fs::path& folder, const fs::path& out, std::vector<std::string> targets = {}) {
    LibrarySet set = librariesWith(folder);
    LibraryPackageOptions options;
    options.targets = std::move(targets);
    options.force = true;
    PackageResult result = writeLibraryPackage(set, folder, out, options);
    INFO(errorsOf(result.diagnostics));
    REQUIRE(result.ok);
    return result;
}

std::vector<std::string> paths(const Manifest& manifest) {
    std::vector<std::string> out;
    for (const ManifestEntry& e : manifest.files) out.push_back(e.path);
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<lint::Finding> lintPackage(const fs::path& package) {
    lint::LintOptions options;
    options.useConfig = false;
    options.environmentSearchPath = false;
    lint::Linter linter(options);
    lint::FileLint result = linter.lintPackage(package);
    INFO((result.fatal ? result.fatal->message : std::string()));
    REQUIRE_FALSE(result.fatal);
    return result.findings;
}

std::string rules(const std::vector<lint::Finding>& findings) {
    std::vector<std::string> codes;
    for (const lint::Finding& f : findings) codes.push_back(f.diagnostic.code);
    std::sort(codes.begin(), codes.end());
    std::string out;
    for (const std::string& c : codes) out += c + " ";
    return out;
}

std::string describe(const std::vector<lint::Finding>& findings) {
    std::string out;
    for (const lint::Finding& f : findings) out += formatDiagnostic(f.diagnostic) + " [" + f.diagnostic.code + "]\n";
    return out;
}

// The folder as one archive, its files in sorted order: how a broken folder becomes a broken archive.
void zipFolder(const fs::path& folder, const fs::path& out) {
    std::vector<ArchiveMember> members;
    for (auto& entry : fs::recursive_directory_iterator(folder))
        if (entry.is_regular_file()) members.push_back({entry.path().lexically_relative(folder).generic_string(), entry.path()});
    std::sort(members.begin(), members.end(), [](const ArchiveMember& a, const ArchiveMember& b) { return a.name < b.name; });
    REQUIRE_FALSE(writeArchive(out, members));
}

const std::string kTintDocument = mtlx(
    "  <studio_tint name=\"t\" type=\"color3\">\n"
    "    <input name=\"in\" type=\"color3\" value=\"0.5, 0.25, 1.0\" />\n"
    "    <input name=\"amount\" type=\"float\" value=\"0.75\" />\n"
    "  </studio_tint>\n"
    "  <studio_brick name=\"b\" type=\"color3\" />\n");

}  // namespace

TEST_CASE("library package: studiolib for all targets is its definitions, nodegraphs and the genglsl implementation with its source") {
    TempTree tree;
    PackageResult r = package(studiolib(), tree / "pkg");
    CHECK(paths(r.manifest) == std::vector<std::string>{"studiolib/genglsl/mx_studio_tint_color3.glsl",
                                                         "studiolib/genglsl/studiolib_genglsl_impl.mtlx",
                                                         "studiolib/studiolib_defs.mtlx", "studiolib/studiolib_ng.mtlx"});
    CHECK(r.manifest.document == "studiolib/studiolib_defs.mtlx");
    REQUIRE(r.manifest.library);
    CHECK(r.manifest.library->name == "studiolib");
    CHECK(r.manifest.library->targets == std::vector<std::string>{"genglsl"});
    CHECK(r.manifest.library->nodedefs.size() == 3);
    CHECK(r.manifest.tool.rfind("mxflatten ", 0) == 0);
    // Copied byte for byte, at their place in the library.
    CHECK(readText(tree / "pkg/studiolib/studiolib_ng.mtlx") == readText(studiolib() / "studiolib_ng.mtlx"));
    std::vector<lint::Finding> findings = lintPackage(tree / "pkg");
    CHECK_MESSAGE(findings.empty(), describe(findings));
}

TEST_CASE("library package: for one target, the other targets' implementations stay out") {
    TempTree tree;
    PackageResult osl = package(studiolib(), tree / "osl", {"genosl"});
    CHECK(paths(osl.manifest) == std::vector<std::string>{"studiolib/studiolib_defs.mtlx", "studiolib/studiolib_ng.mtlx"});
    CHECK(osl.manifest.library->targets == std::vector<std::string>{"genosl"});
    // essl inherits from genglsl: the genglsl implementation serves it, so it is packaged.
    PackageResult essl = package(studiolib(), tree / "essl", {"essl"});
    CHECK(essl.manifest.files.size() == 4);
    CHECK(lintPackage(tree / "osl").empty());
}

TEST_CASE("library package: GLSL #include of a file beside the source is packaged, a missing source refuses") {
    TempTree tree;
    fs::create_directories(tree / "src");
    fs::copy(studiolib(), tree / "src/studiolib", fs::copy_options::recursive);
    tree.write("src/studiolib/genglsl/mx_studio_tint_color3.glsl",
               "#include \"lib/studio_helpers.glsl\"\n#include \"stdlib/genglsl/lib/mx_elsewhere.glsl\"\n" +
                   readText(studiolib() / "genglsl/mx_studio_tint_color3.glsl"));
    tree.write("src/studiolib/genglsl/lib/studio_helpers.glsl", "// helpers\n");
    PackageResult r = package(tree / "src/studiolib", tree / "pkg");
    std::vector<std::string> listed = paths(r.manifest);
    CHECK(std::count(listed.begin(), listed.end(), "studiolib/genglsl/lib/studio_helpers.glsl") == 1);
    CHECK(listed.size() == 5);  // an include found nowhere in the library belongs to another one

    fs::remove(tree / "src/studiolib/genglsl/mx_studio_tint_color3.glsl");
    LibrarySet set = librariesWith(tree / "src/studiolib");
    PackageResult refused = writeLibraryPackage(set, tree / "src/studiolib", tree / "pkg2");
    CHECK_FALSE(refused.ok);
    CHECK(errorsOf(refused.diagnostics).find("studiolib_genglsl_impl.mtlx:") != std::string::npos);
    CHECK(errorsOf(refused.diagnostics).find("implementation source 'mx_studio_tint_color3.glsl' does not exist") != std::string::npos);
    CHECK_FALSE(fs::exists(tree / "pkg2"));
}

TEST_CASE("library package: the same inputs give byte-identical archives, the definitions file first") {
    TempTree tree;
    fs::create_directories(tree / "src");
    fs::copy(studiolib(), tree / "src/studiolib", fs::copy_options::recursive);
    package(tree / "src/studiolib", tree / "a.mtlz");
    // Other modification times, another output name: the same bytes.
    for (auto& entry : fs::recursive_directory_iterator(tree / "src"))
        if (entry.is_regular_file()) fs::last_write_time(entry.path(), fs::file_time_type::clock::now() - std::chrono::hours(30));
    package(tree / "src/studiolib", tree / "b.zip");
    std::string a = readText(tree / "a.mtlz"), b = readText(tree / "b.zip");
    CHECK(a.size() > 100);
    CHECK(sha256Hex(a) == sha256Hex(b));
    ArchiveReader::Opened opened = ArchiveReader::open(tree / "a.mtlz");
    REQUIRE(opened.archive);
    REQUIRE_FALSE(opened.archive->entries().empty());
    CHECK(opened.archive->entries().front().name == "studiolib/studiolib_defs.mtlx");
    std::vector<std::string> rest;
    for (std::size_t i = 1; i < opened.archive->entries().size(); ++i) rest.push_back(opened.archive->entries()[i].name);
    CHECK(std::is_sorted(rest.begin(), rest.end()));
    CHECK(lintPackage(tree / "a.mtlz").empty());
}

TEST_CASE("library package: a folder and an archive load as a library that evaluates like the original") {
    TempTree tree;
    package(studiolib(), tree / "pkg");
    package(studiolib(), tree / "pkg.zip");
    fs::path doc = tree.write("tint.mtlx", kTintDocument);
    ReadResult read = readDocumentFromFile(doc);
    REQUIRE(read.document);
    LibrarySet original = librariesWith(examplesLibraries());
    for (const fs::path& root : {tree / "pkg", tree / "pkg.zip"}) {
        CAPTURE(root);
        LibrarySet packaged = librariesWith(root);
        CHECK(errorsOf(packaged.diagnostics()).empty());
        REQUIRE(packaged.nodeDef("ND_studio_tint_color3"));
        for (const char* path : {"t", "b"})
            for (std::array<float, 2> uv : {std::array<float, 2>{0.1f, 0.2f}, {0.7f, 0.45f}})
                CHECK(evaluate(*read.document, path, packaged, uv) == evaluate(*read.document, path, original, uv));
    }
}

TEST_CASE("library package: broken one way at a time, mxlint reports it in the folder and in the archive") {
    TempTree tree;
    struct Case {
        const char* name;
        std::function<void(const fs::path&)> breakIt;
        std::string expected;
    };
    std::vector<Case> cases{
        {"a missing source file", [](const fs::path& p) { fs::remove(p / "studiolib/genglsl/mx_studio_tint_color3.glsl"); },
         "package/missing-file "},  // once, where the implementation names it
        {"a tampered file",
         [](const fs::path& p) {
             std::string text = readText(p / "studiolib/studiolib_ng.mtlx");
             text[text.size() / 2] = text[text.size() / 2] == 'x' ? 'y' : 'x';
             std::ofstream(p / "studiolib/studiolib_ng.mtlx", std::ios::binary) << text;
         },
         "package/hash-mismatch "},
        {"an unlisted file", [](const fs::path& p) { std::ofstream(p / "studiolib/extra.mtlx") << "<materialx/>"; },
         "package/unlisted-file "},
        {"an escaping path",
         [](const fs::path& p) {
             std::string manifest = readText(p / "manifest.json");
             std::string from = "\"path\": \"studiolib/studiolib_ng.mtlx\"";
             manifest.replace(manifest.find(from), from.size(), "\"path\": \"../studiolib_ng.mtlx\"");
             std::ofstream(p / "manifest.json", std::ios::binary) << manifest;
         },
         "package/escaping-path package/unlisted-file "},
    };
    for (const Case& c : cases) {
        CAPTURE(c.name);
        fs::path folder = tree / (std::string("broken-") + std::to_string(&c - cases.data()));
        package(studiolib(), folder);
        c.breakIt(folder);
        std::vector<lint::Finding> inFolder = lintPackage(folder);
        CHECK_MESSAGE(rules(inFolder) == c.expected, describe(inFolder));
        fs::path archive = folder.string() + ".zip";
        zipFolder(folder, archive);
        std::vector<lint::Finding> inArchive = lintPackage(archive);
        CHECK_MESSAGE(rules(inArchive) == c.expected, describe(inArchive));
    }
}

TEST_CASE("library package: its definitions file may include the package's files, not others, and its manifest's library is checked") {
    TempTree tree;
    package(studiolib(), tree / "pkg");
    // Re-state an edited file in the manifest, so that only the edit's own finding remains.
    auto relist = [&](const std::string& path) {
        std::string text = readText(tree / "pkg" / path), manifest = readText(tree / "pkg/manifest.json");
        nlohmann::json json = nlohmann::json::parse(manifest);
        for (nlohmann::json& entry : json["files"])
            if (entry["path"] == path) {
                entry["size"] = text.size();
                entry["sha256"] = sha256Hex(text);
            }
        tree.write("pkg/manifest.json", json.dump(2));
    };
    std::string defs = readText(tree / "pkg/studiolib/studiolib_defs.mtlx");
    std::string include = "<xi:include href=\"studiolib_ng.mtlx\" />";
    REQUIRE(defs.find(include) != std::string::npos);
    defs.replace(defs.find(include), include.size(), include + "<xi:include href=\"elsewhere.mtlx\" />");
    tree.write("pkg/studiolib/studiolib_defs.mtlx", defs);
    relist("studiolib/studiolib_defs.mtlx");
    std::vector<lint::Finding> findings = lintPackage(tree / "pkg");
    REQUIRE_MESSAGE(findings.size() == 1, describe(findings));
    CHECK(findings[0].diagnostic.code == "package/xinclude");
    CHECK(findings[0].diagnostic.message == "the packaged document still includes 'elsewhere.mtlx'");

    std::string manifest = readText(tree / "pkg/manifest.json");
    nlohmann::json json = nlohmann::json::parse(manifest);
    json["library"].erase("targets");
    tree.write("pkg/manifest.json", json.dump(2));
    findings = lintPackage(tree / "pkg");
    CHECK(rules(findings) == "package/manifest package/xinclude ");
}
