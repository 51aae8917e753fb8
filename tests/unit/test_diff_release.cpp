// mxdiff between an older MaterialX release's libraries and the corpus's 1.39 ones, on changes checked by
// hand. The older release is not part of the project: extract its libraries/ yourself (docs/mxdiff.md,
// "Comparing with an older release") and name them in MXKIT_DIFF_OLD_LIBRARIES (v1.38.0's); the test says
// it was skipped when that or the corpus is missing.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "mxkit/diff/diff.h"

using namespace mxkit;
using namespace mxkit::diff;
namespace fs = std::filesystem;

TEST_CASE("mxdiff: MaterialX 1.38.0's libraries against 1.39's, changes checked by hand") {
    const char* oldRoot = std::getenv("MXKIT_DIFF_OLD_LIBRARIES");
    const char* corpus = std::getenv("MXKIT_CORPUS_DIR");
    fs::path newRoot = corpus ? fs::path(corpus) / "materialx" / "libraries" : fs::path();
    if (!oldRoot || !fs::is_directory(oldRoot) || newRoot.empty() || !fs::is_directory(newRoot)) {
        MESSAGE("skipped: set MXKIT_DIFF_OLD_LIBRARIES to a MaterialX v1.38.0 libraries/ folder (and have the corpus)");
        return;
    }
    Diagnostics problems;
    std::optional<LibraryVersion> oldVersion = loadVersion(oldRoot, "v1.38.0", {}, problems);
    std::optional<LibraryVersion> newVersion = loadVersion(newRoot, "1.39", {}, problems);
    REQUIRE(oldVersion);
    REQUIRE(newVersion);
    DiffResult d = compareLibraries(*oldVersion, *newVersion);
    auto find = [&](const std::string& kind, const std::string& element) -> const Change* {
        for (const Change& c : d.changes)
            if (c.kind == kind && c.element == element) return &c;
        return nullptr;
    };
    // place2d gained operationorder (SRT or TRS), with a default: compatible.
    const Change* order = find("input-added", "ND_place2d_vector2/operationorder");
    REQUIRE(order);
    CHECK(order->impact == Impact::Compatible);
    CHECK(*order->newValue == "0");
    // atan2's in1/in2 became iny/inx: matched by their defaults (in1 "1.0" is inx, in2 "0.0" iny for vector2).
    const Change* inx = find("input-renamed", "ND_atan2_vector2/inx");
    REQUIRE(inx);
    CHECK(*inx->oldValue == "in1");
    // subsurface_bsdf's radius went from vector3 to color3.
    const Change* radius = find("input-type-changed", "ND_subsurface_bsdf/radius");
    REQUIRE(radius);
    CHECK(*radius->oldValue == "vector3");
    // The reference OSL implementations (target "osl") are gone from 1.39.
    const Change* osl = find("implementation-removed", "ND_image_color3");
    REQUIRE(osl);
    CHECK(*osl->oldValue == "osl");
    // range's final clamp uses outlow/outhigh in 1.39, [0, 1] in 1.38.0: with doclamp, in 1.5, outlow 0.2
    // and outhigh 0.6 give 0.8 and 0.6 (mxeval on each version).
    const Change* range = find("look-changed", "ND_range_float/out");
    REQUIRE(range);
    CHECK(*range->lookDelta > 0.0);
    // image's frame inputs exist since 1.35: no change.
    CHECK(!find("input-added", "ND_image_color3/framerange"));
}
