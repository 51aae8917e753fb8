// bake::prepareBake: the one check of a bake's options, for mxbake's flags and the C++ API's BakeSettings.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "mxkit/bake/prepare.h"

namespace fs = std::filesystem;
using namespace mxkit;

namespace {

bake::BakeRequest request() {
    bake::BakeRequest r;
    r.options.output = "out.png";
    return r;
}

}  // namespace

TEST_CASE("prepareBake parses the format and depth names and checks that the format holds the depth") {
    bake::BakeRequest r = request();
    r.format = "tiff";
    r.depth = "half";
    bake::PreparedBake p = bake::prepareBake(r);
    REQUIRE_FALSE(p.error);
    CHECK(p.options.format == bake::ImageFormat::Tiff);
    CHECK(p.options.depth == bake::BitDepth::Half);
    CHECK(p.options.mesh == nullptr);

    r.format = "png";
    r.depth = "float";
    p = bake::prepareBake(r);
    REQUIRE(p.error);
    CHECK(*p.error == "png images cannot hold --depth float");
    r.format = "bmp";
    CHECK(bake::prepareBake(r).error == "unknown --format 'bmp' (png, exr, tif, jpg)");
    r.format.clear();
    r.depth = "12";
    CHECK(bake::prepareBake(r).error == "unknown --depth '12' (8, 16, half, float)");
}

TEST_CASE("prepareBake checks the options' ranges as checkBakeOptions does") {
    bake::BakeRequest r = request();
    r.options.udims.emplace();
    CHECK(bake::prepareBake(r).error == "--udims names no tile");
    r = request();
    r.options.output.clear();
    CHECK(bake::prepareBake(r).error == "no output: give -o PATH");
    r = request();
    r.options.padding = 2000;
    CHECK(bake::prepareBake(r).error == "--padding 2000 is outside 0..1024");
}

TEST_CASE("prepareBake reads the mesh, with its uvs kept to tile 1001 unless the bake covers other tiles") {
    fs::path dir = fs::temp_directory_path() / ("mxkit-test-prepare-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    // One triangle in tile 1002.
    std::ofstream(dir / "tile1002.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 1.1 0.1\nvt 1.9 0.1\nvt 1.1 0.9\nf 1/1 2/2 3/3\n";
    bake::BakeRequest r = request();
    r.mesh = dir / "tile1002.obj";
    bake::PreparedBake p = bake::prepareBake(r);
    REQUIRE_FALSE(p.error);
    REQUIRE(p.mesh);
    CHECK(p.options.mesh == p.mesh.get());
    // The pointer survives the move of the prepared bake: the mesh is held by pointer.
    bake::PreparedBake moved = std::move(p);
    CHECK(moved.options.mesh == moved.mesh.get());

    r.options.udims = std::vector<int>{1001};
    p = bake::prepareBake(r);
    REQUIRE(p.error);
    CHECK(p.error->find(r.mesh.string()) != std::string::npos);

    r = request();
    r.mesh = dir / "missing.obj";
    REQUIRE(bake::prepareBake(r).error);
    r.uvSet = -1;
    CHECK(bake::prepareBake(r).error == "--uv-set -1 is negative");
    fs::remove_all(dir);
}
