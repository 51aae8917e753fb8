// nprlib's viewdirection kernel: a point seen head-on, along its normal.

#include "kernel_harness.h"

using kernel_test::Input;
using kernel_test::checkNear;
using kernel_test::run;

TEST_CASE("nprlib: viewdirection looks along the normal, from the eye to the point") {
    const auto* kernel = mxkit::eval::findKernel("mx_viewdirection");
    REQUIRE(kernel);
    CHECK(kernel->readsGeometry);  // varies per point: never folded
    // No mesh: the unit plane seen from +Z
    checkNear(run("mx_viewdirection", {Input::string("world")}, {3}).lane(0), {0.0f, 0.0f, -1.0f});
    // With normals: their opposites, lane by lane
    float normals[3 * kernel_test::kBatchSize] = {};
    normals[0] = 1.0f;                                  // lane 0: +X
    normals[kernel_test::kBatchSize + 1] = 0.6f;        // lane 1: (0, 0.6, 0.8)
    normals[2 * kernel_test::kBatchSize + 1] = 0.8f;
    mxkit::eval::GeometryBatch geometry;
    geometry.normal = normals;
    const auto r = run("mx_viewdirection", {Input::string("object")}, {3}, 2, &geometry);
    checkNear(r.lane(0), {-1.0f, 0.0f, 0.0f});
    checkNear(r.lane(1), {0.0f, -0.6f, -0.8f});
}
