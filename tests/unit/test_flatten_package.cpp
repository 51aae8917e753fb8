// --package: layout, manifest, UDIM tiles, name collisions, path-escaping filenames, symlinks, refusing a
// non-empty folder, --force, missing files.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "flatten_helpers.h"
#include "mxkit/flatten/package.h"
#include "mxkit/archive/sha256.h"

using namespace mxkit;
using namespace flattentest;

namespace {

std::string imageNode(const std::string& name, const std::string& file) {
    return "  <image name=\"" + name + "\" type=\"color3\"><input name=\"file\" type=\"filename\" value=\"" + file +
           "\" /></image>\n";
}

PackageResult package(const fs::path& in, const fs::path& dir, PackageOptions options = {},
                      const std::vector<fs::path>& paths = {}, FlattenOptions flattenOptions = {}) {
    FlattenResult r = flatten(in, paths, flattenOptions);
    INFO(errorsOf(r.diagnostics));
    REQUIRE(r.document);
    return writePackage(std::move(*r.document), in, dir, options);
}

// Every regular file below a folder, relative to it, sorted.
std::vector<std::string> filesBelow(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) out.push_back(fs::relative(e.path(), dir).generic_string());
    std::sort(out.begin(), out.end());
    return out;
}

// The parts of schemas/manifest.schema.json a manifest can break: required keys, no others, the patterns.
void checkAgainstSchema(const nlohmann::json& manifest) {
    nlohmann::json schema = nlohmann::json::parse(readText(fs::path(MXKIT_TEST_DATA).parent_path().parent_path() /
                                                           "schemas/manifest.schema.json"));
    auto checkObject = [](const nlohmann::json& value, const nlohmann::json& objectSchema) {
        REQUIRE(value.is_object());
        for (const auto& key : objectSchema["required"]) CHECK_MESSAGE(value.contains(key.get<std::string>()), key);
        for (const auto& [key, v] : value.items()) {
            REQUIRE_MESSAGE(objectSchema["properties"].contains(key), "not in the schema: " << key);
            const nlohmann::json& property = objectSchema["properties"][key];
            if (property.contains("pattern"))
                CHECK_MESSAGE(std::regex_search(v.get<std::string>(), std::regex(property["pattern"].get<std::string>())),
                              key << " = " << v);
            if (property["type"] == "integer") CHECK(v.is_number_unsigned());
        }
    };
    checkObject(manifest, schema);
    for (const auto& f : manifest["files"]) checkObject(f, schema["properties"]["files"]["items"]);
}

// The manifest lists exactly the package's files (but itself), each with its true size and SHA-256.
void checkManifest(const fs::path& dir) {
    nlohmann::json manifest = nlohmann::json::parse(readText(dir / "manifest.json"));
    checkAgainstSchema(manifest);
    std::vector<std::string> listed;
    for (const auto& f : manifest["files"]) {
        std::string path = f["path"];
        listed.push_back(path);
        CHECK(f["size"].get<std::uint64_t>() == fs::file_size(dir / path));
        CHECK(f["sha256"].get<std::string>() == sha256Hex(readText(dir / path)));
        CHECK(f["source"].is_string());
    }
    CHECK(std::is_sorted(listed.begin(), listed.end()));
    std::vector<std::string> present = filesBelow(dir);
    present.erase(std::remove(present.begin(), present.end(), "manifest.json"), present.end());
    CHECK(listed == present);
    CHECK(std::find(listed.begin(), listed.end(), manifest["document"].get<std::string>()) != listed.end());
}

}  // namespace

TEST_CASE("package: layout, rewritten filenames and a manifest that checks out") {
    TempTree tree;
    tree.write("src/tex/wood.png", "wood pixels");
    tree.write("src/impl/f.glsl", "void f() {}");
    fs::path in = tree.write("src/m.mtlx", mtlx(
        imageNode("img", "tex/wood.png") +
        "  <nodedef name=\"ND_native\" node=\"native\"><output name=\"out\" type=\"float\" /></nodedef>\n"
        "  <implementation name=\"IM_native\" nodedef=\"ND_native\" file=\"impl/f.glsl\" function=\"f\" target=\"genglsl\" />\n"
        "  <native name=\"n\" type=\"float\" />\n"));
    fs::path dir = tree / "pkg";
    PackageResult p = package(in, dir);
    INFO(errorsOf(p.diagnostics));
    REQUIRE(p.ok);
    CHECK(filesBelow(dir) == std::vector<std::string>{"m.mtlx", "manifest.json", "textures/f.glsl", "textures/wood.png"});
    std::string doc = readText(dir / "m.mtlx");
    CHECK(doc.find("value=\"textures/wood.png\"") != std::string::npos);
    CHECK(doc.find("file=\"textures/f.glsl\"") != std::string::npos);
    CHECK(readText(dir / "textures/wood.png") == "wood pixels");
    checkManifest(dir);
    nlohmann::json manifest = nlohmann::json::parse(readText(dir / "manifest.json"));
    CHECK(manifest["document"] == "m.mtlx");
    // Relative to the input document's folder, whatever the machine's layout.
    CHECK(manifest["files"][0]["source"] == "m.mtlx");
    CHECK(manifest["files"][2]["source"] == "tex/wood.png");
    // No staging folder is left beside the package.
    std::vector<std::string> beside;
    for (const auto& e : fs::directory_iterator(tree.root())) beside.push_back(e.path().filename().string());
    std::sort(beside.begin(), beside.end());
    CHECK(beside == std::vector<std::string>{"pkg", "src"});
}

TEST_CASE("package: the same input gives a byte-identical package") {
    TempTree tree;
    tree.write("src/a.png", "a");
    tree.write("src/b.png", "b");
    fs::path in = tree.write("src/m.mtlx", mtlx(imageNode("b", "b.png") + imageNode("a", "a.png")));
    REQUIRE(package(in, tree / "one").ok);
    REQUIRE(package(in, tree / "two").ok);
    std::vector<std::string> files = filesBelow(tree / "one");
    CHECK(files == filesBelow(tree / "two"));
    for (const std::string& f : files) CHECK_MESSAGE(readText(tree / "one" / f) == readText(tree / "two" / f), f);
}

TEST_CASE("package: every UDIM tile is copied and the pattern kept") {
    TempTree tree;
    for (const char* tile : {"1001", "1002", "1011"}) tree.write(std::string("src/t/grid.") + tile + ".png", tile);
    tree.write("src/t/grid.notatile.png", "no");
    tree.write("src/t/u1_v1.tif", "uv");
    tree.write("src/t/u2_v1.tif", "uv2");
    fs::path in = tree.write("src/m.mtlx", mtlx(imageNode("img", "t/grid.&lt;UDIM&gt;.png") + imageNode("uv", "t/&lt;UVTILE&gt;.tif")));
    fs::path dir = tree / "pkg";
    PackageResult p = package(in, dir);
    INFO(errorsOf(p.diagnostics));
    REQUIRE(p.ok);
    CHECK(filesBelow(dir) == std::vector<std::string>{"m.mtlx", "manifest.json", "textures/grid.1001.png",
                                                      "textures/grid.1002.png", "textures/grid.1011.png",
                                                      "textures/u1_v1.tif", "textures/u2_v1.tif"});
    std::string doc = readText(dir / "m.mtlx");
    CHECK(doc.find("value=\"textures/grid.&lt;UDIM&gt;.png\"") != std::string::npos);
    CHECK(doc.find("value=\"textures/&lt;UVTILE&gt;.tif\"") != std::string::npos);
    checkManifest(dir);
}

TEST_CASE("package: the corpus's grid UDIM tiles") {
    fs::path corpusImages = fs::path(std::getenv("MXKIT_CORPUS_DIR") ? std::getenv("MXKIT_CORPUS_DIR") : "") /
                            "materialx/resources/Images/grid_udim";
    if (!fs::is_directory(corpusImages)) return;  // the corpus is not on this machine
    TempTree tree;
    std::string file = (corpusImages / "grid.&lt;UDIM&gt;.png").generic_string();
    fs::path in = tree.write("m.mtlx", mtlx(imageNode("img", file)));
    PackageResult p = package(in, tree / "pkg");
    REQUIRE(p.ok);
    std::size_t tiles = 0;
    for (const auto& e : fs::directory_iterator(corpusImages))
        if (e.path().filename().string().rfind("grid.1", 0) == 0) ++tiles;
    CHECK(tiles > 1);
    CHECK(filesBelow(tree / "pkg").size() == tiles + 2);
    checkManifest(tree / "pkg");
}

TEST_CASE("package: files of the same name from different folders get distinct names, deterministically") {
    TempTree tree;
    tree.write("src/a/color.png", "first");
    tree.write("src/b/color.png", "second");
    tree.write("src/c/COLOR.png", "third");
    fs::path in = tree.write("src/m.mtlx", mtlx(imageNode("i3", "c/COLOR.png") + imageNode("i2", "b/color.png") +
                                                imageNode("i1", "a/color.png")));
    fs::path dir = tree / "pkg";
    REQUIRE(package(in, dir).ok);
    // Sorted by source: a/, b/, c/.
    CHECK(readText(dir / "textures/color.png") == "first");
    CHECK(readText(dir / "textures/color_2.png") == "second");
    CHECK(readText(dir / "textures/COLOR_3.png") == "third");
    ReadResult doc = readDocumentFromFile(dir / "m.mtlx");
    REQUIRE(doc.document);
    CHECK(doc.document->root.findChild("i1")->findChild("file")->attribute("value") == "textures/color.png");
    CHECK(doc.document->root.findChild("i2")->findChild("file")->attribute("value") == "textures/color_2.png");
    CHECK(doc.document->root.findChild("i3")->findChild("file")->attribute("value") == "textures/COLOR_3.png");
    checkManifest(dir);
}

TEST_CASE("package: a filename escaping upwards, or absolute, is copied into the package under a safe name") {
    TempTree tree;
    tree.write("outside/secret.txt", "outside");
    tree.write("src/deep/er/m_dummy", "");
    std::string absolute = fs::absolute(tree / "outside/secret.txt").generic_string();
    fs::path in = tree.write("src/deep/er/m.mtlx", mtlx(imageNode("up", "../../../outside/secret.txt") +
                                                        imageNode("abs", absolute) +
                                                        imageNode("odd", "../../../outside/.hidden name!.txt")));
    tree.write("outside/.hidden name!.txt", "odd");
    fs::path dir = tree / "pkg";
    PackageResult p = package(in, dir);
    INFO(errorsOf(p.diagnostics));
    REQUIRE(p.ok);
    CHECK(filesBelow(dir) == std::vector<std::string>{"m.mtlx", "manifest.json", "textures/_hidden_name_.txt", "textures/secret.txt"});
    std::string doc = readText(dir / "m.mtlx");
    CHECK(doc.find("..") == std::string::npos);
    CHECK(doc.find(absolute) == std::string::npos);
    CHECK(safePackageName("..") == "_.");
    CHECK(safePackageName("a/b") == "a_b");
    CHECK(safePackageName("") == "file");
}

TEST_CASE("package: a symlink is copied as the file it points to") {
    TempTree tree;
    tree.write("real/data.png", "real data");
    fs::create_directories(tree / "src");
    std::error_code ec;
    fs::create_symlink(fs::absolute(tree / "real/data.png"), tree / "src/link.png", ec);
    if (ec) return;  // no symlinks on this file system
    fs::path in = tree.write("src/m.mtlx", mtlx(imageNode("img", "link.png")));
    fs::path dir = tree / "pkg";
    REQUIRE(package(in, dir).ok);
    CHECK_FALSE(fs::is_symlink(dir / "textures/link.png"));
    CHECK(fs::is_regular_file(fs::symlink_status(dir / "textures/link.png")));
    CHECK(readText(dir / "textures/link.png") == "real data");
    checkManifest(dir);
}

TEST_CASE("package: a non-empty folder is refused - --force replaces it - an empty one is used") {
    TempTree tree;
    tree.write("src/a.png", "a");
    fs::path in = tree.write("src/m.mtlx", mtlx(imageNode("a", "a.png")));
    fs::path dir = tree / "pkg";
    tree.write("pkg/precious.txt", "keep me");
    PackageResult refused = package(in, dir);
    CHECK_FALSE(refused.ok);
    CHECK(refused.refused);
    REQUIRE(refused.diagnostics.size() == 1);
    CHECK(refused.diagnostics[0].code == "package/not-empty");
    CHECK(readText(dir / "precious.txt") == "keep me");

    PackageOptions force;
    force.force = true;
    PackageResult replaced = package(in, dir, force);
    REQUIRE(replaced.ok);
    CHECK(filesBelow(dir) == std::vector<std::string>{"m.mtlx", "manifest.json", "textures/a.png"});

    fs::path empty = tree / "empty";
    fs::create_directories(empty);
    CHECK(package(in, empty).ok);

    tree.write("afile", "x");
    PackageResult onFile = package(in, tree / "afile", force);
    CHECK(onFile.refused);
    CHECK(readText(tree / "afile") == "x");
}

TEST_CASE("package: a missing file is an error that leaves no package, or with --allow-missing a warning") {
    TempTree tree;
    tree.write("src/a.png", "a");
    fs::path in = tree.write("src/m.mtlx", mtlx(imageNode("a", "a.png") + imageNode("gone", "gone.png")));
    fs::path dir = tree / "pkg";
    PackageResult failed = package(in, dir);
    CHECK_FALSE(failed.ok);
    CHECK_FALSE(failed.refused);
    bool located = false;
    for (const Diagnostic& d : failed.diagnostics)
        if (d.code == "package/missing") located = d.severity == Severity::Error && d.location.line == 4;
    CHECK(located);
    CHECK_FALSE(fs::exists(dir));

    SUBCASE("with --force, the old package stays when the new one fails") {
        tree.write("pkg/old.txt", "old");
        PackageOptions force;
        force.force = true;
        CHECK_FALSE(package(in, dir, force).ok);
        CHECK(readText(dir / "old.txt") == "old");
    }
    SUBCASE("--allow-missing") {
        PackageOptions allow;
        allow.allowMissing = true;
        PackageResult p = package(in, dir, allow);
        REQUIRE(p.ok);
        bool warned = false;
        for (const Diagnostic& d : p.diagnostics) warned = warned || (d.code == "package/missing" && d.severity == Severity::Warning);
        CHECK(warned);
        std::string doc = readText(dir / "m.mtlx");
        CHECK(doc.find("value=\"textures/a.png\"") != std::string::npos);
        // The reference is kept: it still names where the file was expected.
        CHECK(doc.find(fs::absolute(tree / "src/gone.png").lexically_normal().generic_string()) != std::string::npos);
        checkManifest(dir);
    }
}

TEST_CASE("package: with --flatten-graphs, a studiolib document needs nothing but its package and the core libraries") {
    TempTree tree;
    fs::path in = examplesLibraries() / "studiolib/studiolib_mtls.mtlx";
    FlattenOptions options;
    options.flattenGraphs = true;
    PackageResult p = package(in, tree / "pkg", {}, {}, options);
    REQUIRE(p.ok);
    CHECK(filesBelow(tree / "pkg") == std::vector<std::string>{"manifest.json", "studiolib_mtls.mtlx"});
    checkManifest(tree / "pkg");
}

TEST_CASE("package: a tile of a pattern never clashes with another file of the same name") {
    TempTree tree;
    tree.write("src/a/grid.1001.png", "lone file");
    tree.write("src/b/grid.1001.png", "tile 1001");
    tree.write("src/b/grid.1002.png", "tile 1002");
    tree.write("src/c/grid.1002.png", "another lone file");
    fs::path in = tree.write("src/m.mtlx", mtlx(imageNode("lone", "a/grid.1001.png") + imageNode("tiles", "b/grid.&lt;UDIM&gt;.png") +
                                                imageNode("other", "c/grid.1002.png")));
    fs::path dir = tree / "pkg";
    PackageResult p = package(in, dir);
    INFO(errorsOf(p.diagnostics));
    REQUIRE(p.ok);
    // Sorted by source: a/grid.1001.png, b/grid.<UDIM>.png, c/grid.1002.png.
    CHECK(readText(dir / "textures/grid.1001.png") == "lone file");
    CHECK(readText(dir / "textures/grid.1001_2.png") == "tile 1001");
    CHECK(readText(dir / "textures/grid.1002_2.png") == "tile 1002");
    CHECK(readText(dir / "textures/grid.1002.png") == "another lone file");
    ReadResult doc = readDocumentFromFile(dir / "m.mtlx");
    REQUIRE(doc.document);
    CHECK(doc.document->root.findChild("tiles")->findChild("file")->attribute("value") == "textures/grid.<UDIM>_2.png");
    checkManifest(dir);
}
