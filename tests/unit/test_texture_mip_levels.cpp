// The MIP levels of a texture file that has none, as the texture cache is given them
// (plugins/oiio/mipmapped_input.h): each level averages 2 x 2 texels of the one above, an odd last row or
// column averaged into the one before it, the same whether the file is written in scanlines or in tiles.

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "mxkit/image/image_io.h"

namespace fs = std::filesystem;
using namespace mxkit::image;

namespace {

struct Folder {
    fs::path path = fs::temp_directory_path() / ("mxkit_mip_test_" + std::to_string(::getpid()));
    Folder() { fs::create_directories(path); }
    ~Folder() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

// A linear ramp, x + 1000 y at texel (x, y) from the top-left: the average of any texels is the ramp at the
// average of their centres, so a level's texel is known from which texels of the level above it averages.
float ramp(double x, double y) { return static_cast<float>(x + 1000.0 * y); }

void writeRamp(const fs::path& file, int width, int height, int tileSize) {
    std::vector<float> pixels;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) pixels.push_back(ramp(x, y));
    WriteSpec spec;
    spec.width = width;
    spec.height = height;
    spec.channels = 1;
    spec.channelNames = {"Y"};
    spec.depth = PixelDepth::Float;
    spec.tileSize = tileSize;
    std::string error;
    auto out = openImageWriter(file, spec, error);
    REQUIRE_MESSAGE(out, error);
    if (tileSize == 0) {
        REQUIRE(out->writeRows(0, height, pixels.data()));
    } else {
        std::vector<float> tile(static_cast<std::size_t>(tileSize) * tileSize);
        for (int ty = 0; ty < height; ty += tileSize)
            for (int tx = 0; tx < width; tx += tileSize) {
                for (int y = 0; y < tileSize; ++y)
                    for (int x = 0; x < tileSize; ++x) tile[static_cast<std::size_t>(y * tileSize + x)] = ramp(tx + x, ty + y);
                REQUIRE(out->writeTile(tx, ty, tile.data()));
            }
    }
    REQUIRE_MESSAGE(out->close(), out->error());
}

// The centres (in full-resolution texels) of the texels of each level along one axis of `size` texels.
std::vector<std::vector<double>> levelCentres(int size) {
    std::vector<std::vector<double>> levels(1);
    for (int i = 0; i < size; ++i) levels[0].push_back(i);
    while (levels.back().size() > 1) {
        const std::vector<double>& above = levels.back();
        const int n = static_cast<int>(above.size()), m = n / 2;
        std::vector<double> level;
        for (int i = 0; i < m; ++i) {
            const int end = i == m - 1 ? n : 2 * i + 2;
            double sum = 0.0;
            for (int k = 2 * i; k < end; ++k) sum += above[static_cast<std::size_t>(k)];
            level.push_back(sum / (end - 2 * i));
        }
        levels.push_back(level);
    }
    return levels;
}

// The texel (i, j) of `level`, looked up as a bake's texel of that level's size would: the nearest texel
// of the one level its footprint picks.
float texelOf(const TextureFile& file, int i, int j, int levelSize) {
    const float texel = 1.0f / static_cast<float>(levelSize);
    const Footprint at{(static_cast<float>(i) + 0.5f) * texel, (static_cast<float>(j) + 0.5f) * texel, texel, 0.0f, 0.0f, texel};
    float out = -1.0f;
    const Lookup closest{Wrap::Clamp, Wrap::Clamp, Interpolation::Closest};
    REQUIRE(file.sample(closest, at, &out));
    return out;
}

}  // namespace

TEST_CASE("texture cache: a file without MIP levels gets them, each the 2 x 2 average of the one above") {
    std::string why;
    if (!available(&why)) {
        MESSAGE("skipped: " << why);
        return;
    }
    Folder folder;
    // 134 texels: level 1 has 67 (odd), so level 2's last texel averages three of them, and so on.
    const int size = 134;
    const std::vector<std::vector<double>> centres = levelCentres(size);
    REQUIRE(centres.size() == 8);  // 134, 67, 33, 16, 8, 4, 2, 1
    for (int tileSize : {0, 32}) {
        CAPTURE(tileSize);
        const fs::path file = folder.path / ("ramp" + std::to_string(tileSize) + ".exr");
        writeRamp(file, size, size, tileSize);
        TextureOpenResult opened = openTexture(file);
        REQUIRE_MESSAGE(opened.file, opened.error);
        for (std::size_t level = 1; level < centres.size(); ++level) {
            CAPTURE(level);
            const std::vector<double>& c = centres[level];
            const int n = static_cast<int>(c.size());
            for (int j : {0, n / 2, n - 1})
                for (int i : {0, n / 3, n - 1}) {
                    CAPTURE(i);
                    CAPTURE(j);
                    const float expected = ramp(c[static_cast<std::size_t>(i)], c[static_cast<std::size_t>(j)]);
                    CHECK(texelOf(*opened.file, i, j, n) ==
                          doctest::Approx(expected).epsilon(1e-5));
                }
        }
        // The full-resolution level is the file's, across the 64-row bands it is read in.
        float out = -1.0f;
        const Footprint at{(100.0f + 0.5f) / size, (70.0f + 0.5f) / size};
        REQUIRE(opened.file->sample(Lookup{Wrap::Clamp, Wrap::Clamp, Interpolation::Closest}, at, &out));
        CHECK(out == ramp(100, 70));
    }
}
