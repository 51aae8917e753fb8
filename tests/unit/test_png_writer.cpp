// PNG files through libmxkit_png (libpng alone): the codes it stores are those OpenImageIO's conversion
// from float stores, the alpha channel is stored as it is, and what it refuses.
#include <doctest/doctest.h>

#include <cstdint>
#include <filesystem>
#include <iterator>
#include <random>
#include <vector>

#include "mxkit/image/image_io.h"
#include "temp_tree.h"

namespace fs = std::filesystem;
using namespace mxkit::image;

namespace {

// The files in a test's folder.
std::size_t entries(const mxkit_test::TempTree& dir) {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir.root()), fs::directory_iterator()));
}

WriteSpec grey(int width, int height, PixelDepth depth) {
    WriteSpec spec;
    spec.width = width;
    spec.height = height;
    spec.channels = 1;
    spec.depth = depth;
    return spec;
}

// Values on and around every code's boundaries (halves included), outside [0, 1] by a little, and random
// ones; an odd width, so that no row is a multiple of a vector's width.
std::vector<float> awkwardValues(int width, int height, double levels) {
    std::vector<float> v;
    for (int k = 0; k < int(levels) && int(v.size()) < width * height; k += levels > 256 ? 257 : 1)
        for (double offset : {-0.5, -0.4999, 0.0, 0.4999, 0.5})
            v.push_back(float((k + offset) / (levels - 1.0)));
    for (float edge : {-0.001f, -0.0f, 0.0f, 1.0f, 1.001f, 0.5f}) v.push_back(edge);
    std::mt19937 random(16);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    while (int(v.size()) < width * height) v.push_back(unit(random));
    v.resize(std::size_t(width) * std::size_t(height));
    return v;
}

ReadResult writeAndRead(const fs::path& file, const WriteSpec& spec, const std::vector<float>* floats, const void* codes) {
    std::string error;
    auto writer = openImageWriter(file, spec, error);
    if (!writer) return ReadResult{std::nullopt, error};
    const bool wrote = floats ? writer->writeRows(0, spec.height, floats->data()) : writer->writeCodes(0, spec.height, codes);
    if (!wrote || !writer->close()) return ReadResult{std::nullopt, writer->error()};
    return readImage(file);
}

}  // namespace

TEST_CASE("PNG writer: the codes of OpenImageIO's conversion from float, 8 and 16 bits") {
    std::string why;
    REQUIRE_MESSAGE(available(&why), why);
    mxkit_test::TempTree dir;
    for (PixelDepth depth : {PixelDepth::UInt8, PixelDepth::UInt16}) {
        const bool eight = depth == PixelDepth::UInt8;
        CAPTURE(eight);
        const int width = 37, height = eight ? 40 : 60;
        const std::vector<float> values = awkwardValues(width, height, eight ? 256.0 : 65536.0);
        const WriteSpec spec = grey(width, height, depth);
        // OpenImageIO converts the floats of a TIFF (the path every 8-bit bake took before libmxkit_png).
        ReadResult reference = writeAndRead(dir / "reference.tif", spec, &values, nullptr);
        REQUIRE_MESSAGE(reference.image, reference.error);
        ReadResult fromFloats = writeAndRead(dir / "floats.png", spec, &values, nullptr);
        REQUIRE_MESSAGE(fromFloats.image, fromFloats.error);
        std::vector<std::uint8_t> codes(values.size() * (eight ? 1 : 2));
        quantize(values.data(), values.size(), depth, codes.data());
        ReadResult fromCodes = writeAndRead(dir / "codes.png", spec, nullptr, codes.data());
        REQUIRE_MESSAGE(fromCodes.image, fromCodes.error);
        CHECK(fromFloats.image->bitsPerChannel == (eight ? 8 : 16));
        int differing = 0;
        for (std::size_t i = 0; i < values.size(); ++i)
            if (reference.image->pixels[i] != fromFloats.image->pixels[i] || reference.image->pixels[i] != fromCodes.image->pixels[i]) {
                if (++differing < 5)
                    MESSAGE("value " << values[i] << ": " << reference.image->pixels[i] << " vs " << fromFloats.image->pixels[i]
                                     << " / " << fromCodes.image->pixels[i]);
            }
        CHECK(differing == 0);
        // The halves round up: (k + 0.5) / max is code k + 1.
        const double max = eight ? 255.0 : 65535.0;
        CHECK(fromCodes.image->pixels[4] * max == doctest::Approx(1.0));  // (0 + 0.5) / max
        CHECK(fromCodes.image->pixels[3] * max == doctest::Approx(0.0));  // (0 + 0.4999) / max
    }
}

TEST_CASE("PNG writer: the last of two or four channels is stored as it is, and read back so") {
    // A color4's alpha or a vector2's y is a value like the others: nothing is divided by it when written
    // or multiplied by it when read (the plugin reads with straight alpha, as MaterialX's renderers do).
    // Divided, texel 0's 63 would be stored as 69, and a vector2 (0.25, 0.5) as (0.5, 0.5).
    mxkit_test::TempTree dir;
    for (int channels : {2, 4}) {
        CAPTURE(channels);
        WriteSpec spec;
        spec.width = 2;
        spec.height = 1;
        spec.channels = channels;
        spec.depth = PixelDepth::UInt8;
        std::vector<std::uint8_t> codes = channels == 4 ? std::vector<std::uint8_t>{63, 89, 124, 230, 13, 26, 51, 0}
                                                        : std::vector<std::uint8_t>{63, 128, 13, 0};
        ReadResult r = writeAndRead(dir / ("alpha" + std::to_string(channels) + ".png"), spec, nullptr, codes.data());
        REQUIRE_MESSAGE(r.image, r.error);
        for (int x = 0; x < 2; ++x)
            for (int c = 0; c < channels; ++c)
                CHECK(r.image->at(x, 0, c) == doctest::Approx(codes[std::size_t(x * channels + c)] / 255.0));
    }
    SUBCASE("16 bits") {
        WriteSpec spec;
        spec.width = 1;
        spec.height = 1;
        spec.channels = 2;
        spec.depth = PixelDepth::UInt16;
        const std::uint16_t codes[] = {30000, 60000};
        ReadResult r = writeAndRead(dir / "alpha16.png", spec, nullptr, codes);
        REQUIRE_MESSAGE(r.image, r.error);
        CHECK(r.image->at(0, 0, 0) * 65535.0f == doctest::Approx(30000.0));
        CHECK(r.image->at(0, 0, 1) * 65535.0f == doctest::Approx(60000.0));
    }
}

TEST_CASE("PNG writer: metadata, and what it refuses") {
    mxkit_test::TempTree dir;
    SUBCASE("an sRGB image says so") {
        WriteSpec spec = grey(3, 2, PixelDepth::UInt8);
        spec.channels = 3;
        spec.colorspace = "sRGB";
        spec.attributes = {{"Software", "mxbake"}, {"png:compressionLevel", "4"}, {"png:filter", "32"}};
        const std::vector<float> values(18, 0.25f);
        ReadResult r = writeAndRead(dir / "srgb.png", spec, &values, nullptr);
        REQUIRE_MESSAGE(r.image, r.error);
        CHECK(r.image->colorspace == "sRGB");
        CHECK(r.image->at(2, 1, 2) == doctest::Approx(64.0 / 255.0));
    }
    SUBCASE("half or float pixels, tiles, five channels, an unknown attribute") {
        std::string error;
        CHECK_FALSE(openImageWriter(dir / "f.png", grey(2, 2, PixelDepth::Float), error));
        CHECK(error.find("8- or 16-bit") != std::string::npos);
        WriteSpec tiled = grey(2, 2, PixelDepth::UInt8);
        tiled.tileSize = 2;
        CHECK_FALSE(openImageWriter(dir / "t.png", tiled, error));
        CHECK(error.find("scanlines") != std::string::npos);
        WriteSpec five = grey(2, 2, PixelDepth::UInt8);
        five.channels = 5;
        CHECK_FALSE(openImageWriter(dir / "five.png", five, error));
        CHECK(error.find("1 to 4 channels") != std::string::npos);
        WriteSpec odd = grey(2, 2, PixelDepth::UInt8);
        odd.attributes = {{"png:compressionLevel", "fast"}};
        CHECK_FALSE(openImageWriter(dir / "odd.png", odd, error));
        CHECK(error.find("not a number") != std::string::npos);
        odd.attributes = {{"oiio:Something", "1"}};
        CHECK_FALSE(openImageWriter(dir / "odd.png", odd, error));
        CHECK(error.find("does not know the attribute 'oiio:Something'") != std::string::npos);
        CHECK(entries(dir) == 0);
    }
    SUBCASE("rows out of order, rows missing at close: nothing is left") {
        std::string error;
        const std::uint8_t row[2] = {1, 2};
        {
            auto writer = openImageWriter(dir / "order.png", grey(2, 2, PixelDepth::UInt8), error);
            REQUIRE_MESSAGE(writer, error);
            CHECK_FALSE(writer->writeCodes(1, 1, row));
            CHECK(writer->error().find("out of order") != std::string::npos);
            CHECK_FALSE(writer->close());
        }
        {
            auto writer = openImageWriter(dir / "short.png", grey(2, 2, PixelDepth::UInt8), error);
            REQUIRE_MESSAGE(writer, error);
            CHECK(writer->writeCodes(0, 1, row));
            CHECK_FALSE(writer->close());
            CHECK(writer->error().find("2 rows, 1 were written") != std::string::npos);
        }
        CHECK(entries(dir) == 0);
    }
    SUBCASE("a folder that does not exist") {
        std::string error;
        CHECK_FALSE(openImageWriter(dir / "no" / "such.png", grey(2, 2, PixelDepth::UInt8), error));
        CHECK(error.find("cannot create") != std::string::npos);
    }
}
