// mxdiff --images: before/after/difference thumbnails and the contact sheet of a look change.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "mxkit/diff/diff.h"
#include "mxkit/diff/images.h"
#include "mxkit/image/image_io.h"
#include "temp_tree.h"

using namespace mxkit;
using namespace mxkit::diff;
namespace fs = std::filesystem;

namespace {

std::string library(const std::string& factor) {
    return "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n"
           "<nodedef name=\"ND_dim_float\" node=\"dim\"><input name=\"in\" type=\"float\" value=\"1.0\" uimin=\"1.0\" uimax=\"1.0\"/>"
           "<output name=\"out\" type=\"float\"/></nodedef>\n"
           "<nodegraph name=\"NG_dim_float\" nodedef=\"ND_dim_float\"><multiply name=\"m\" type=\"float\">"
           "<input name=\"in1\" type=\"float\" interfacename=\"in\"/><input name=\"in2\" type=\"float\" value=\"" + factor + "\"/>"
           "</multiply><output name=\"out\" type=\"float\" nodename=\"m\"/></nodegraph></materialx>\n";
}

LibraryVersion version(const fs::path& path) {
    Diagnostics problems;
    std::optional<LibraryVersion> v = loadVersion(path, path.filename().string(), {}, problems);
    REQUIRE(v);
    return std::move(*v);
}

float pixel(const fs::path& file, int x, int y) {
    image::ReadResult read = image::readImage(file);
    REQUIRE(read.image);
    return read.image->at(x, y, 0);
}

}  // namespace

TEST_CASE("mxdiff --images: thumbnails of a look change, and the contact sheet") {
    mxkit_test::TempTree tree;
    LibraryVersion oldVersion = version(tree.write("old.mtlx", library("0.5")));
    LibraryVersion newVersion = version(tree.write("new.mtlx", library("0.25")));
    DiffResult d = compareLibraries(oldVersion, newVersion);
    REQUIRE(d.changes.size() == 1);
    ImageOptions options;
    options.size = 16;
    ImagesResult images = writeLookImages(d.changes, d.largestAt, d.interface, oldVersion, newVersion, tree / "images", options);
    CHECK(images.diagnostics.empty());
    REQUIRE(images.files.size() == 5);
    // in = 1: OLD 0.5, NEW 0.25, their difference 0.25 scaled to white; 8-bit, so within 1/255.
    CHECK(pixel(tree / "images/ND_dim_float_out_before.png", 3, 5) == doctest::Approx(0.5).epsilon(0.01));
    CHECK(pixel(tree / "images/ND_dim_float_out_after.png", 3, 5) == doctest::Approx(0.25).epsilon(0.01));
    CHECK(pixel(tree / "images/ND_dim_float_out_difference.png", 3, 5) == doctest::Approx(1.0));
    // The sheet: a 4-texel border, then before | after | difference.
    fs::path sheet = tree / "images/contact_sheet.png";
    CHECK(pixel(sheet, 0, 0) == doctest::Approx(0.1).epsilon(0.05));
    CHECK(pixel(sheet, 4 + 2, 6) == doctest::Approx(0.5).epsilon(0.01));
    CHECK(pixel(sheet, 4 + 16 + 4 + 2, 6) == doctest::Approx(0.25).epsilon(0.01));
    CHECK(fs::exists(tree / "images/index.md"));

    SUBCASE("a folder that cannot be made writes nothing") {
        tree.write("file", "x");
        ImagesResult none = writeLookImages(d.changes, d.largestAt, d.interface, oldVersion, newVersion, tree / "file/images", options);
        CHECK(none.files.empty());
        CHECK(!none.diagnostics.empty());
    }
}
