// Kernels of nodegroup "channel". Expected values follow the official nodegraphs' rules, worked by hand.

#include "kernel_harness.h"

using kernel_test::checkNear;
using kernel_test::Input;
using kernel_test::run;
using kernel_test::scalars;
using kernel_test::vec;

TEST_CASE("channel: convert from one component broadcasts") {
    // float -> color3 / vector2 / color4: the value in every channel (alpha too)
    checkNear(run("mx_convert", {{0.25f}}, {3}).lane(0), {0.25f, 0.25f, 0.25f});
    checkNear(run("mx_convert", {{-2}}, {2}).lane(0), {-2, -2});
    checkNear(run("mx_convert", {{0.5f}}, {4}).lane(0), {0.5f, 0.5f, 0.5f, 0.5f});
    // boolean true -> vector3 (1, 1, 1); integer 7 -> float 7; boolean false -> float 0; boolean -> integer
    checkNear(run("mx_convert", {{1}}, {3}).lane(0), {1, 1, 1});
    checkNear(run("mx_convert", {{7}}, {1}).lane(0), {7});
    checkNear(run("mx_convert", {{0}}, {1}).lane(0), {0});
    checkNear(run("mx_convert", {{1}}, {1}).lane(0), {1});
}

TEST_CASE("channel: convert between colorN and vectorN") {
    // same size: copied (color3 -> vector3, vector4 -> color4)
    checkNear(run("mx_convert", {{1, 2, 3}}, {3}).lane(0), {1, 2, 3});
    checkNear(run("mx_convert", {{1, 2, 3, 4}}, {4}).lane(0), {1, 2, 3, 4});
    // larger to smaller: leading channels (color4 -> color3, vector3 -> vector2, color4 -> vector2)
    checkNear(run("mx_convert", {{1, 2, 3, 4}}, {3}).lane(0), {1, 2, 3});
    checkNear(run("mx_convert", {{1, 2, 3}}, {2}).lane(0), {1, 2});
    checkNear(run("mx_convert", {{1, 2, 3, 4}}, {2}).lane(0), {1, 2});
    // smaller to larger: 0 fills, the fourth channel 1 (color3 -> color4 alpha 1; vector2 -> vector4)
    checkNear(run("mx_convert", {{0.1f, 0.2f, 0.3f}}, {4}).lane(0), {0.1f, 0.2f, 0.3f, 1});
    checkNear(run("mx_convert", {{5, 6}}, {3}).lane(0), {5, 6, 0});
    checkNear(run("mx_convert", {{5, 6}}, {4}).lane(0), {5, 6, 0, 1});
}

TEST_CASE("channel: convert integer -> boolean is true for any non-zero value") {
    // Ports alone cannot tell this from integer -> float: prepare() reads the output type.
    auto r = run("mx_convert", {scalars({0, 1, -3, 42})}, {1}, 4, nullptr, {{"in", "integer", false, {}, {}, {}, {}}}, {"boolean"});
    checkNear(r.lane(0), {0});
    checkNear(r.lane(1), {1});
    checkNear(r.lane(2), {1});
    checkNear(r.lane(3), {1});
}

TEST_CASE("channel: combine2/3/4 concatenate their inputs") {
    checkNear(run("mx_combine2", {{1}, {2}}, {2}).lane(0), {1, 2});                  // ND_combine2_vector2
    checkNear(run("mx_combine2", {{0.1f, 0.2f, 0.3f}, {0.5f}}, {4}).lane(0), {0.1f, 0.2f, 0.3f, 0.5f});  // color4CF
    checkNear(run("mx_combine2", {{1, 2, 3}, {4}}, {4}).lane(0), {1, 2, 3, 4});      // vector4VF
    checkNear(run("mx_combine2", {{1, 2}, {3, 4}}, {4}).lane(0), {1, 2, 3, 4});      // vector4VV
    checkNear(run("mx_combine3", {{1}, {2}, {3}}, {3}).lane(0), {1, 2, 3});
    checkNear(run("mx_combine4", {{1}, {2}, {3}, {4}}, {4}).lane(0), {1, 2, 3, 4});
}

TEST_CASE("channel: extract a component or a matrix row") {
    // per-lane index over (10, 20, 30): index 0, 2, 1 -> 10, 30, 20
    auto r = run("mx_extract", {{10, 20, 30}, scalars({0, 2, 1})}, {1}, 3);
    checkNear(r.lane(0), {10});
    checkNear(r.lane(1), {30});
    checkNear(r.lane(2), {20});
    // vector4 index 3 -> w
    checkNear(run("mx_extract", {{1, 2, 3, 4}, {3}}, {1}).lane(0), {4});
    // matrix33 row 1 of [1 2 3; 4 5 6; 7 8 9] = (4, 5, 6); matrix44 row 3 = (13, 14, 15, 16)
    checkNear(run("mx_extract", {vec({1, 2, 3, 4, 5, 6, 7, 8, 9}), {1}}, {3}).lane(0), {4, 5, 6});
    std::vector<float> m4;
    for (int i = 1; i <= 16; ++i) m4.push_back(static_cast<float>(i));
    checkNear(run("mx_extract", {vec(m4), {3}}, {4}).lane(0), {13, 14, 15, 16});
    // out-of-range indices are clamped: -1 -> 0, 5 -> 2 for a color3
    checkNear(run("mx_extract", {{7, 8, 9}, {-1}}, {1}).lane(0), {7});
    checkNear(run("mx_extract", {{7, 8, 9}, {5}}, {1}).lane(0), {9});
}

TEST_CASE("channel: extract with a constant index decoded by prepare()") {
    std::vector<mxkit::eval::PrepareContext::Input> prepare = {{"in", "color3", false, {}, "", "", {}},
                                                               {"index", "integer", true, {2}, "", "", {}}};
    // the index port holds 0 but the prepared constant 2 is what counts: (7, 8, 9)[2] = 9
    checkNear(run("mx_extract", {{7, 8, 9}, {0}}, {1}, 1, nullptr, prepare).lane(0), {9});
    // matrix33 row 2 of [1 2 3; 4 5 6; 7 8 9] = (7, 8, 9)
    prepare[0].type = "matrix33";
    checkNear(run("mx_extract", {vec({1, 2, 3, 4, 5, 6, 7, 8, 9}), {2}}, {3}, 1, nullptr, prepare).lane(0), {7, 8, 9});
}
