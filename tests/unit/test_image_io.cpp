// Image files through the OpenImageIO plugin: write, read back, and the failures a user can cause.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "mxkit/image/image_io.h"

namespace fs = std::filesystem;
using namespace mxkit::image;

namespace {

struct TempDir {
    fs::path path;
    TempDir() {
        std::random_device rd;
        path = fs::temp_directory_path() / ("mxkit-image-" + std::to_string(rd()));
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(path), fs::directory_iterator())); }
};

}  // namespace

TEST_CASE("image plugin: written pixels read back, the top row first") {
    std::string why;
    REQUIRE_MESSAGE(available(&why), why);
    TempDir dir;
    for (const char* ext : {".png", ".exr", ".tif"}) {
        CAPTURE(ext);
        fs::path file = dir.path / (std::string("corners") + ext);
        WriteSpec spec;
        spec.width = 2;
        spec.height = 2;
        spec.channels = 3;
        spec.depth = std::string(ext) == ".png" ? PixelDepth::UInt8 : PixelDepth::Float;
        std::string error;
        auto writer = openImageWriter(file, spec, error);
        REQUIRE_MESSAGE(writer, error);
        CHECK_FALSE(fs::exists(file));  // not under its name until complete
        const float top[] = {1, 0, 0, 0, 1, 0};
        const float bottom[] = {0, 0, 1, 1, 1, 1};
        REQUIRE(writer->writeRows(0, 1, top));
        REQUIRE(writer->writeRows(1, 1, bottom));
        REQUIRE_MESSAGE(writer->close(), writer->error());
        CHECK(dir.entries() == 1);  // no temporary file left beside it
        fs::remove(file.string() + ".nothing");

        ReadResult r = readImage(file);
        REQUIRE_MESSAGE(r.image, r.error);
        CHECK(r.image->width == 2);
        CHECK(r.image->height == 2);
        CHECK(r.image->channels == 3);
        CHECK(r.image->at(0, 0, 0) == doctest::Approx(1.0));
        CHECK(r.image->at(1, 0, 1) == doctest::Approx(1.0));
        CHECK(r.image->at(0, 1, 2) == doctest::Approx(1.0));
        CHECK(r.image->at(1, 1, 0) == doctest::Approx(1.0));
        fs::remove(file);
    }
}

TEST_CASE("image plugin: tiles, and what cannot be read or written") {
    TempDir dir;
    SUBCASE("a tiled EXR written tile by tile") {
        fs::path file = dir.path / "tiled.exr";
        CHECK(supportsTiles(file.string()));
        CHECK_FALSE(supportsTiles((dir.path / "x.png").string()));
        CHECK(supportsTiles("openexr"));
        WriteSpec spec;
        spec.width = 4;
        spec.height = 4;
        spec.channels = 1;
        spec.depth = PixelDepth::Float;
        spec.tileSize = 2;
        std::string error;
        auto writer = openImageWriter(file, spec, error);
        REQUIRE_MESSAGE(writer, error);
        for (int ty = 0; ty < 4; ty += 2)
            for (int tx = 0; tx < 4; tx += 2) {
                float tile[4];
                for (int i = 0; i < 4; ++i) tile[i] = float(tx + ty * 10 + i);
                REQUIRE(writer->writeTile(tx, ty, tile));
            }
        REQUIRE(writer->close());
        ReadResult r = readImage(file);
        REQUIRE(r.image);
        CHECK(r.image->at(3, 2, 0) == doctest::Approx(22 + 1));  // tile (2,2), its second texel
    }
    SUBCASE("a missing file") {
        ReadResult r = readImage(dir.path / "nowhere.png");
        CHECK_FALSE(r.image);
        CHECK_FALSE(r.error.empty());
    }
    SUBCASE("garbage bytes") {
        std::ofstream(dir.path / "garbage.png") << "this is not a png";
        ReadResult r = readImage(dir.path / "garbage.png");
        CHECK_FALSE(r.image);
        CHECK_FALSE(r.error.empty());
    }
    SUBCASE("an unknown format") {
        std::string error;
        WriteSpec spec;
        spec.width = 2;
        spec.height = 2;
        spec.channels = 3;
        CHECK_FALSE(openImageWriter(dir.path / "x.notaformat", spec, error));
        CHECK(error.find("no image format") != std::string::npos);
        CHECK(dir.entries() == 0);
    }
    SUBCASE("a writer abandoned before close leaves nothing") {
        std::string error;
        WriteSpec spec;
        spec.width = 2;
        spec.height = 2;
        spec.channels = 3;
        {
            auto writer = openImageWriter(dir.path / "abandoned.png", spec, error);
            REQUIRE(writer);
        }
        CHECK(dir.entries() == 0);
    }
}
