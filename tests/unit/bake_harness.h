#pragma once
// Helpers for the baker's tests: a scratch folder, documents from text, the standard libraries loaded
// once, and images read back through the image plugin.

#include <doctest/doctest.h>

#include "mxkit/image/image_io.h"
#include "temp_tree.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>


#include "mxkit/bake/baker.h"
#include "mxkit/eval/context.h"
#include "mxkit/io/reader.h"
#include "mxkit/library/library.h"

namespace bakeharness {

namespace fs = std::filesystem;

// A scratch folder (temp_tree.h), removed when the test ends.
struct Scratch : mxkit_test::TempTree {
    const fs::path& root = TempTree::root();
    // Every file name in the folder, sorted (hidden temporaries included).
    std::vector<std::string> files(const fs::path& folder) const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(folder)) out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
};

inline const mxkit::LibrarySet& standardLibraries() {
    static const mxkit::LibrarySet set = mxkit::loadLibraries(mxkit::LibraryRootOptions{});
    return set;
}

// A document from the body of a <materialx> element, named as if it were `path`.
inline mxkit::Document document(const std::string& body, const std::string& path = "test.mtlx") {
    mxkit::ReadResult r = mxkit::readDocumentFromString(
        "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n" + body + "</materialx>\n", path);
    REQUIRE(r.document);
    return std::move(*r.document);
}

struct Image {
    int width = 0, height = 0, channels = 0;
    std::vector<float> pixels;
    std::string colorspace;
    float at(int x, int y, int c) const { return pixels[(static_cast<std::size_t>(y) * width + x) * channels + c]; }
};

inline Image readImage(const fs::path& path) {
    mxkit::image::ReadResult read = mxkit::image::readImage(path);
    REQUIRE_MESSAGE(read.image, "cannot open " << path << ": " << read.error);
    Image image;
    image.width = read.image->width;
    image.height = read.image->height;
    image.channels = read.image->channels;
    image.colorspace = read.image->colorspace;
    image.pixels = read.image->pixels;
    return image;
}

inline std::string fileBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::string messages(const mxkit::bake::BakeResult& result) {
    std::string out;
    for (const mxkit::Diagnostic& d : result.diagnostics) out += mxkit::formatDiagnostic(d) + "\n";
    return out;
}

// The point a bake samples at the centre of texel (x, y) of a width x height image (tile 1001): its uv,
// and its position on `geometry`, so that evaluation there gives the texel's value.
inline mxkit::eval::EvalPoint texelCentre(int x, int y, int width, int height,
                                          mxkit::bake::BakeGeometry geometry = mxkit::bake::BakeGeometry::Quad) {
    mxkit::eval::EvalPoint p;
    p.uv = {(static_cast<float>(x) + 0.5f) / static_cast<float>(width), 1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(height)};
    p.position = mxkit::bake::bakePosition(geometry, p.uv[0], p.uv[1], 0, 0);
    p.dPdu = {mxkit::bake::bakePositionPerUv(geometry), 0.0f, 0.0f};
    p.dPdv = {0.0f, mxkit::bake::bakePositionPerUv(geometry), 0.0f};
    return p;
}

// A nodegraph "g" whose output "out" is the texture coordinate.
inline const char* kTexcoordGraph = R"(
  <nodegraph name="g">
    <texcoord name="uv" type="vector2" />
    <output name="out" type="vector2" nodename="uv" />
  </nodegraph>
)";

}  // namespace bakeharness
