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
#include "mxkit/image/image_io.h"
#include "mxkit/lint/linter.h"
#include "mxkit/lint/project.h"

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

namespace {

// The findings of linting what `mxlint INPUT` lints: its documents (an archive's entries, in memory) and,
// for a package, the package pass.
std::vector<lint::Finding> lintInput(const fs::path& input) {
    lint::LintOptions options;
    options.useConfig = false;
    options.environmentSearchPath = false;
    lint::Linter linter(options);
    lint::Collected collected = lint::collectFiles({input.string()}, {});
    REQUIRE_FALSE(collected.error);
    std::vector<lint::Finding> all;
    for (lint::FileLint& result : linter.lintFiles(collected.files, 1)) {
        REQUIRE_FALSE(result.fatal);
        all.insert(all.end(), result.findings.begin(), result.findings.end());
    }
    for (const fs::path& package : collected.packages) {
        lint::FileLint result = linter.lintPackage(package);
        REQUIRE_FALSE(result.fatal);
        all.insert(all.end(), result.findings.begin(), result.findings.end());
    }
    return all;
}

// "code file:line:col" of each finding, the file taken below `root` ("pkg/" or "pkg.zip!/").
std::vector<std::string> placed(const std::vector<lint::Finding>& findings, const std::string& root) {
    std::vector<std::string> out;
    for (const lint::Finding& f : findings) {
        std::string file = f.diagnostic.location.path();
        REQUIRE_MESSAGE(file.rfind(root, 0) == 0, file);
        out.push_back(f.diagnostic.code + " " + file.substr(root.size()) + ":" + std::to_string(f.diagnostic.location.line) +
                      ":" + std::to_string(f.diagnostic.location.column));
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST_CASE("library package: mxlint lints the documents of an archive as those of the folder, named pkg.zip!/entry") {
    TempTree tree;
    fs::create_directories(tree / "src");
    fs::copy(studiolib(), tree / "src/studiolib", fs::copy_options::recursive);
    // A nodegraph that uses a node no library defines: a finding inside the library's own document, which the
    // package pass (about files, sizes and hashes) does not see.
    std::string ng = readText(tree / "src/studiolib/studiolib_ng.mtlx");
    std::string end = "</materialx>";
    ng.replace(ng.rfind(end), end.size(),
               "  <nodegraph name=\"NG_studio_broken\">\n"
               "    <no_such_node name=\"n\" type=\"float\" />\n"
               "    <output name=\"out\" type=\"float\" nodename=\"n\" />\n"
               "  </nodegraph>\n" + end);
    tree.write("src/studiolib/studiolib_ng.mtlx", ng);
    package(tree / "src/studiolib", tree / "pkg");
    package(tree / "src/studiolib", tree / "pkg.zip");

    std::vector<std::string> inFolder = placed(lintInput(tree / "pkg"), (tree / "pkg").string() + "/");
    std::vector<std::string> inArchive = placed(lintInput(tree / "pkg.zip"), (tree / "pkg.zip").string() + "!/");
    CHECK(inArchive == inFolder);
    REQUIRE_FALSE(inArchive.empty());
    CHECK(std::any_of(inArchive.begin(), inArchive.end(),
                      [](const std::string& f) { return f.find(" studiolib/studiolib_ng.mtlx:") != std::string::npos; }));
    // Nothing of the archive was unpacked.
    std::vector<std::string> beside;
    for (auto& entry : fs::directory_iterator(tree.root())) beside.push_back(entry.path().filename().string());
    std::sort(beside.begin(), beside.end());
    CHECK(beside == std::vector<std::string>{"pkg", "pkg.zip", "src"});
}

namespace {

// studiolib copied to `tree/src/studiolib`, with a nodegraph whose image reads `texture` (a value as written,
// relative to the definitions file) and an implementation for genosl whose file= is `source`.
fs::path studiolibReading(TempTree& tree, const std::string& texture, const std::string& source = {},
                          const std::string& attributes = {}) {
    fs::create_directories(tree / "src");
    fs::copy(studiolib(), tree / "src/studiolib", fs::copy_options::recursive);
    std::string defs = readText(tree / "src/studiolib/studiolib_defs.mtlx");
    std::string end = "</materialx>";
    std::string added =
        "  <nodedef name=\"ND_studio_wood_color3\" node=\"studio_wood\" nodegroup=\"texture2d\">\n"
        "    <input name=\"texcoord\" type=\"vector2\" defaultgeomprop=\"UV0\" />\n"
        "    <output name=\"out\" type=\"color3\" />\n"
        "  </nodedef>\n"
        "  <nodegraph name=\"NG_studio_wood_color3\" nodedef=\"ND_studio_wood_color3\"" + attributes + ">\n"
        "    <image name=\"img\" type=\"color3\">\n"
        "      <input name=\"file\" type=\"filename\" value=\"" + texture + "\" />\n"
        "      <input name=\"texcoord\" type=\"vector2\" interfacename=\"texcoord\" />\n"
        "    </image>\n"
        "    <output name=\"out\" type=\"color3\" nodename=\"img\" />\n"
        "  </nodegraph>\n";
    if (!source.empty())
        added += "  <implementation name=\"IM_studio_wood_color3_genosl\" nodedef=\"ND_studio_wood_color3\" target=\"genosl\"\n"
                 "                  file=\"" + source + "\" function=\"mx_studio_wood\" />\n";
    defs.replace(defs.rfind(end), end.size(), added + end);
    tree.write("src/studiolib/studiolib_defs.mtlx", defs);
    return tree / "src/studiolib";
}

}  // namespace

TEST_CASE("library package: textures and sources outside the library are copied to resources/ and their values rewritten") {
    TempTree tree;
    tree.write("src/shared/wood.png", "wood pixels");
    tree.write("src/other/wood.png", "other wood pixels");  // the same name: numbered
    tree.write("src/extern/mx_studio_wood.osl", "void mx_studio_wood(vector2 texcoord, output color out) { out = color(1); }\n");
    fs::path lib = studiolibReading(tree, "../shared/wood.png", "../extern/mx_studio_wood.osl");
    tree.write("src/studiolib/resources/wood.png", "the library's own");  // taken: the copies go around it
    std::string ng = readText(lib / "studiolib_ng.mtlx");
    std::string end = "</materialx>";
    ng.replace(ng.rfind(end), end.size(),
               "  <nodegraph name=\"NG_other\"><image name=\"i\" type=\"color3\">"
               "<input name=\"file\" type=\"filename\" value=\"../other/wood.png\" /></image>"
               "<output name=\"out\" type=\"color3\" nodename=\"i\" /></nodegraph>\n"
               "  <nodegraph name=\"NG_own\"><image name=\"i\" type=\"color3\">"
               "<input name=\"file\" type=\"filename\" value=\"resources/wood.png\" /></image>"
               "<output name=\"out\" type=\"color3\" nodename=\"i\" /></nodegraph>\n" + end);
    tree.write("src/studiolib/studiolib_ng.mtlx", ng);

    PackageResult r = package(lib, tree / "pkg");
    std::vector<std::string> listed = paths(r.manifest);
    for (const char* expected : {"studiolib/resources/wood.png", "studiolib/resources/wood_2.png", "studiolib/resources/wood_3.png",
                                 "studiolib/resources/mx_studio_wood.osl"})
        CHECK_MESSAGE(std::count(listed.begin(), listed.end(), expected) == 1, expected);
    CHECK(readText(tree / "pkg/studiolib/resources/wood.png") == "the library's own");
    // Sorted sources: ../other/ before ../shared/.
    CHECK(readText(tree / "pkg/studiolib/resources/wood_2.png") == "other wood pixels");
    CHECK(readText(tree / "pkg/studiolib/resources/wood_3.png") == "wood pixels");
    for (const ManifestEntry& e : r.manifest.files)
        if (e.path == "studiolib/resources/wood_3.png") CHECK(e.source == "../shared/wood.png");
    // The values now name the copies; every other byte is the original's.
    std::string defs = readText(lib / "studiolib_defs.mtlx"), packaged = readText(tree / "pkg/studiolib/studiolib_defs.mtlx");
    auto replaced = [](std::string text, const std::string& from, const std::string& to) {
        text.replace(text.find(from), from.size(), to);
        return text;
    };
    CHECK(packaged == replaced(replaced(defs, "\"../shared/wood.png\"", "\"resources/wood_3.png\""),
                               "\"../extern/mx_studio_wood.osl\"", "\"resources/mx_studio_wood.osl\""));
    CHECK(readText(tree / "pkg/studiolib/studiolib_ng.mtlx") == replaced(ng, "\"../other/wood.png\"", "\"resources/wood_2.png\""));
    std::vector<lint::Finding> findings = lintPackage(tree / "pkg");
    CHECK_MESSAGE(findings.empty(), describe(findings));

    // A tile set outside: every tile copied, the pattern rewritten.
    TempTree tiled;
    tiled.write("src/shared/grid.1001.png", "a");
    tiled.write("src/shared/grid.1002.png", "b");
    fs::path tiledLib = studiolibReading(tiled, "../shared/grid.&lt;UDIM&gt;.png");
    PackageResult t = package(tiledLib, tiled / "pkg.zip");
    listed = paths(t.manifest);
    CHECK(std::count(listed.begin(), listed.end(), "studiolib/resources/grid.1001.png") == 1);
    CHECK(std::count(listed.begin(), listed.end(), "studiolib/resources/grid.1002.png") == 1);
    findings = lintPackage(tiled / "pkg.zip");
    CHECK_MESSAGE(findings.empty(), describe(findings));
}

TEST_CASE("library package: an outside file whose value cannot be rewritten is refused, located, and nothing is written") {
    struct Case {
        const char* name;
        std::string texture, source, attributes, expected;
    };
    std::vector<Case> cases{
        {"a fileprefix", "wood.png", "", " fileprefix=\"../shared/\"", "takes a fileprefix or [token]s"},
        {"a source that includes another beside it", "resources/none.png", "../extern/mx_studio_wood.osl", "",
         "it includes 'helpers.h' beside it"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.name);
        TempTree tree;
        tree.write("src/shared/wood.png", "wood pixels");
        tree.write("src/extern/mx_studio_wood.osl", "#include \"helpers.h\"\n");
        tree.write("src/extern/helpers.h", "// helpers\n");
        fs::path lib = studiolibReading(tree, c.texture, c.source, c.attributes);
        LibrarySet set = librariesWith(lib);
        PackageResult refused = writeLibraryPackage(set, lib, tree / "pkg.zip");
        CHECK_FALSE(refused.ok);
        std::string errors = errorsOf(refused.diagnostics);
        CHECK(std::any_of(refused.diagnostics.begin(), refused.diagnostics.end(),
                          [](const Diagnostic& d) { return d.code == "package/outside-library"; }));
        CHECK(errors.find("studiolib_defs.mtlx:") != std::string::npos);
        CHECK_MESSAGE(errors.find(c.expected) != std::string::npos, errors);
        CHECK_FALSE(fs::exists(tree / "pkg.zip"));
    }
}

namespace {

// A 4 x 4 float EXR (the first) and an 8-bit PNG of distinct texels, so that a lookup that read nothing
// (zeros) or the wrong texel shows.
void writeTestImage(const fs::path& file) {
    image::WriteSpec spec;
    spec.width = 4;
    spec.height = 4;
    spec.channels = 3;
    spec.depth = file.extension() == ".png" ? image::PixelDepth::UInt8 : image::PixelDepth::Float;
    std::string error;
    fs::create_directories(file.parent_path());
    auto writer = image::openImageWriter(file, spec, error);
    REQUIRE_MESSAGE(writer, error);
    std::vector<float> pixels;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) pixels.insert(pixels.end(), {0.2f * float(x) + 0.1f, 0.2f * float(y) + 0.1f, 0.5f});
    REQUIRE(writer->writeRows(0, 4, pixels.data()));
    REQUIRE_MESSAGE(writer->close(), writer->error());
}

}  // namespace

TEST_CASE("library package: a textured node evaluates from an archive as from the folder, its images read from the archive") {
    std::string why;
    if (!image::available(&why)) {
        MESSAGE("skipped: " << why);
        return;
    }
    for (const char* texture : {"resources/wood.exr", "resources/wood.png", "resources/grid.&lt;UDIM&gt;.exr"}) {
        CAPTURE(texture);
        TempTree tree;
        fs::path lib = studiolibReading(tree, texture);
        if (std::string(texture).find("UDIM") != std::string::npos) {
            writeTestImage(lib / "resources/grid.1001.exr");
            writeTestImage(lib / "resources/grid.1002.exr");
        } else {
            writeTestImage(lib / texture);
        }
        package(lib, tree / "pkg");
        package(lib, tree / "pkg.mtlz");
        fs::remove_all(tree / "src");  // nothing left to read but the packages
        fs::path doc = tree.write("wood.mtlx", mtlx("  <studio_wood name=\"w\" type=\"color3\" />\n"));
        ReadResult read = readDocumentFromFile(doc);
        REQUIRE(read.document);
        LibrarySet folder = librariesWith(tree / "pkg"), archive = librariesWith(tree / "pkg.mtlz");
        CHECK(errorsOf(archive.diagnostics()).empty());
        for (std::array<float, 2> uv : {std::array<float, 2>{0.1f, 0.2f}, {0.6f, 0.85f}, {1.3f, 0.4f}}) {
            CAPTURE(uv[0]);
            std::vector<std::vector<float>> fromFolder = evaluate(*read.document, "w", folder, uv);
            CHECK(evaluate(*read.document, "w", archive, uv) == fromFolder);
            REQUIRE_FALSE(fromFolder.empty());
            CHECK(fromFolder[0][2] > 0.1f);  // a texel's blue, not the zeros of no image
        }
    }
}

TEST_CASE("library package: the layout rules read a library inside an archive as the folder it was zipped from") {
    TempTree tree;
    fs::create_directories(tree / "lib");
    fs::copy(studiolib(), tree / "lib/studiolib", fs::copy_options::recursive);
    const std::string definitions = mtlx(R"(  <nodedef name="ND_NAME_float" node="NAME">
    <input name="in" type="float" value="0" />
    <output name="out" type="float" />
  </nodedef>
)");
    auto named = [&](const std::string& node) {
        std::string text = definitions;
        for (std::size_t at; (at = text.find("NAME")) != std::string::npos;) text.replace(at, 4, node);
        return text;
    };
    // studiolib_extra.mtlx beside studiolib_defs.mtlx, which does not XInclude it: layout/not-included.
    tree.write("lib/studiolib/studiolib_extra.mtlx", named("studio_extra"));
    // A library folder (it holds a *_defs.mtlx) without mylib_defs.mtlx: layout/missing-defs.
    tree.write("lib/mylib/other_defs.mtlx", named("my_other"));
    tree.write("lib/mylib/mylib_more.mtlx", named("my_more"));
    zipFolder(tree / "lib", tree / "lib.zip");

    std::vector<std::string> inFolder = placed(lintInput(tree / "lib"), (tree / "lib").string() + "/");
    std::vector<std::string> inArchive = placed(lintInput(tree / "lib.zip"), (tree / "lib.zip").string() + "!/");
    // A zip of a folder is also checked as a package (it has no manifest.json): that finding aside, the same.
    auto packageFinding = [](const std::string& f) { return f.rfind("package/", 0) == 0; };
    CHECK(std::count_if(inArchive.begin(), inArchive.end(), packageFinding) == 1);
    inArchive.erase(std::remove_if(inArchive.begin(), inArchive.end(), packageFinding), inArchive.end());
    CHECK(inArchive == inFolder);
    auto has = [&](const std::string& finding) { return std::find(inArchive.begin(), inArchive.end(), finding) != inArchive.end(); };
    CHECK(has("layout/not-included studiolib/studiolib_extra.mtlx:2:1"));
    CHECK(has("layout/missing-defs mylib/mylib_more.mtlx:2:1"));
}
