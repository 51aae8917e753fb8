// Geometric kernels: they copy the batch's geometry, or give the unit-plane values documented in
// docs/evaluator-color-and-adjustment.md when the context provides no array.

#include <vector>

#include "kernel_harness.h"

using kernel_test::checkNear;
using kernel_test::Input;
using kernel_test::kBatchSize;
using kernel_test::run;
using mxkit::eval::GeometryBatch;

namespace {

// A component-major geometry array whose lane i, component c holds base + 10 c + i.
std::vector<float> ramp(int components, float base) {
    std::vector<float> v(static_cast<size_t>(components * kBatchSize));
    for (int c = 0; c < components; ++c)
        for (int i = 0; i < kBatchSize; ++i) v[static_cast<size_t>(c * kBatchSize + i)] = base + 10.0f * c + i;
    return v;
}

const Input kObject = Input::string("object");

}  // namespace

TEST_CASE("geometric: every kernel reads geometry") {
    for (const char* name : {"mx_position", "mx_normal", "mx_tangent", "mx_bitangent", "mx_texcoord", "mx_geomcolor",
                             "mx_geompropvalue"}) {
        const auto* k = mxkit::eval::findKernel(name);
        REQUIRE_MESSAGE(k, name);
        CHECK_MESSAGE(k->readsGeometry, name);
    }
}

TEST_CASE("geometric: arrays of the batch are copied lane by lane") {
    const auto p = ramp(3, 100.0f), n = ramp(3, 200.0f), t = ramp(3, 300.0f), b = ramp(3, 400.0f);
    GeometryBatch g;
    g.position = p.data();
    g.normal = n.data();
    g.tangent = t.data();
    g.bitangent = b.data();
    // lane 2: base + (0, 10, 20) + 2
    auto pos = run("mx_position", {kObject}, {3}, 3, &g);
    checkNear(pos.lane(2), {102.0f, 112.0f, 122.0f});
    // the space does not matter: object = world = model
    checkNear(run("mx_position", {Input::string("world")}, {3}, 3, &g).lane(2), {102.0f, 112.0f, 122.0f});
    checkNear(run("mx_normal", {kObject}, {3}, 2, &g).lane(1), {201.0f, 211.0f, 221.0f});
    checkNear(run("mx_tangent", {kObject, {0.0f}}, {3}, 2, &g).lane(1), {301.0f, 311.0f, 321.0f});
    checkNear(run("mx_bitangent", {kObject, {0.0f}}, {3}, 2, &g).lane(0), {400.0f, 410.0f, 420.0f});
}

TEST_CASE("geometric: a UV bake without a mesh is the unit plane") {
    const auto uv = ramp(2, 0.0f);  // lane i: (i, 10 + i)
    GeometryBatch g;
    g.texcoord = uv.data();
    checkNear(run("mx_position", {kObject}, {3}, 4, &g).lane(3), {3.0f, 13.0f, 0.0f});
    checkNear(run("mx_normal", {kObject}, {3}, 1, &g).lane(0), {0.0f, 0.0f, 1.0f});
    checkNear(run("mx_tangent", {kObject, {0.0f}}, {3}, 1, &g).lane(0), {1.0f, 0.0f, 0.0f});
    checkNear(run("mx_bitangent", {kObject, {0.0f}}, {3}, 1, &g).lane(0), {0.0f, 1.0f, 0.0f});
    // no texture coordinates either: the origin
    checkNear(run("mx_position", {kObject}, {3}).lane(0), {0.0f, 0.0f, 0.0f});
}

TEST_CASE("geometric: texcoord") {
    const auto uv = ramp(2, 0.5f);  // lane i: (0.5 + i, 10.5 + i)
    GeometryBatch g;
    g.texcoord = uv.data();
    checkNear(run("mx_texcoord", {{0.0f}}, {2}, 2, &g).lane(1), {1.5f, 11.5f});
    checkNear(run("mx_texcoord", {{0.0f}}, {3}, 2, &g).lane(1), {1.5f, 11.5f, 0.0f});
    // a set the context does not have: zero, the output default
    checkNear(run("mx_texcoord", {{1.0f}}, {2}, 2, &g).lane(1), {0.0f, 0.0f});
    checkNear(run("mx_texcoord", {{0.0f}}, {2}).lane(0), {0.0f, 0.0f});
}

TEST_CASE("geometric: geomcolor") {
    const auto color = ramp(4, 0.25f);  // lane i: (0.25 + i, 10.25 + i, 20.25 + i, 30.25 + i)
    GeometryBatch g;
    g.geomcolor = color.data();
    checkNear(run("mx_geomcolor", {{0.0f}}, {1}, 2, &g).lane(1), {1.25f});
    checkNear(run("mx_geomcolor", {{0.0f}}, {3}, 2, &g).lane(1), {1.25f, 11.25f, 21.25f});
    checkNear(run("mx_geomcolor", {{0.0f}}, {4}, 1, &g).lane(0), {0.25f, 10.25f, 20.25f, 30.25f});
    checkNear(run("mx_geomcolor", {{2.0f}}, {3}, 1, &g).lane(0), {0.0f, 0.0f, 0.0f});
    checkNear(run("mx_geomcolor", {{0.0f}}, {4}).lane(0), {0.0f, 0.0f, 0.0f, 0.0f});
}

TEST_CASE("geometric: geompropvalue returns its default") {
    checkNear(run("mx_geompropvalue", {Input::string("Cd"), {0.1f, 0.2f, 0.3f}}, {3}).lane(0), {0.1f, 0.2f, 0.3f});
    checkNear(run("mx_geompropvalue", {Input::string("id"), {7.0f}}, {1}).lane(0), {7.0f});
    auto r = run("mx_geompropvalue", {Input::string("uv1"), Input(std::vector<std::vector<float>>{{1, 2}, {3, 4}})}, {2}, 2);
    checkNear(r.lane(1), {3.0f, 4.0f});
}
