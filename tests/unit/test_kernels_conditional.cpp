// Kernels of nodegroups "conditional", "organization" and "application". Expected values by hand.

#include "kernel_harness.h"

using kernel_test::checkNear;
using kernel_test::Input;
using kernel_test::run;
using kernel_test::scalars;
using kernel_test::vec;

TEST_CASE("conditional: ifgreater, ifgreatereq, ifequal choose per lane") {
    // value1 per lane 2, 1, 0 against value2 = 1; in1 = (1, 2, 3), in2 = (4, 5, 6)
    const Input v1 = scalars({2, 1, 0});
    auto gt = run("mx_ifgreater", {v1, {1}, {1, 2, 3}, {4, 5, 6}}, {3}, 3);
    checkNear(gt.lane(0), {1, 2, 3});  // 2 > 1
    checkNear(gt.lane(1), {4, 5, 6});  // 1 > 1 is false
    checkNear(gt.lane(2), {4, 5, 6});
    auto ge = run("mx_ifgreatereq", {v1, {1}, {1, 2, 3}, {4, 5, 6}}, {3}, 3);
    checkNear(ge.lane(0), {1, 2, 3});
    checkNear(ge.lane(1), {1, 2, 3});  // 1 >= 1
    checkNear(ge.lane(2), {4, 5, 6});
    auto eq = run("mx_ifequal", {v1, {1}, {1, 2, 3}, {4, 5, 6}}, {3}, 3);
    checkNear(eq.lane(0), {4, 5, 6});
    checkNear(eq.lane(1), {1, 2, 3});  // 1 == 1
    checkNear(eq.lane(2), {4, 5, 6});
}

TEST_CASE("conditional: if* with integer, boolean and matrix variants") {
    // ND_ifgreater_integerI: 3 > 2 -> in1 = 10
    checkNear(run("mx_ifgreater", {{3}, {2}, {10}, {20}}, {1}).lane(0), {10});
    // ND_ifequal_floatB: true == false is false -> in2 = 0.5
    checkNear(run("mx_ifequal", {{1}, {0}, {0.25f}, {0.5f}}, {1}).lane(0), {0.5f});
    // ND_ifgreatereq_matrix33: 0 >= 1 false -> in2 (identity)
    checkNear(run("mx_ifgreatereq", {{0}, {1}, vec({2, 2, 2, 2, 2, 2, 2, 2, 2}), vec({1, 0, 0, 0, 1, 0, 0, 0, 1})}, {9})
                  .lane(0),
              {1, 0, 0, 0, 1, 0, 0, 0, 1});
    // boolean outputs (two inputs): the comparison itself
    checkNear(run("mx_ifgreater", {{1}, {0}}, {1}).lane(0), {1});
    checkNear(run("mx_ifgreater", {{0}, {0}}, {1}).lane(0), {0});
    checkNear(run("mx_ifgreatereq", {{0}, {0}}, {1}).lane(0), {1});
    checkNear(run("mx_ifequal", {{3}, {4}}, {1}).lane(0), {0});
    checkNear(run("mx_ifequal", {{1}, {1}}, {1}).lane(0), {1});  // ND_ifequal_booleanB: true == true
}

TEST_CASE("conditional: switch follows the official chain of ifgreater nodes") {
    // in_k = (k, 10 k); which per lane:
    //   -3 -> in1 (1 > -3); 0 -> in1; 0.99 -> in1; 1 -> in2; 2.5 -> in3; 9 -> in10; 9.9 -> in10; 10 -> 0; 12 -> 0
    std::vector<Input> inputs;
    for (int k = 1; k <= 10; ++k) inputs.push_back({static_cast<float>(k), 10.0f * static_cast<float>(k)});
    inputs.push_back(scalars({-3, 0, 0.99f, 1, 2.5f, 9, 9.9f, 10, 12}));
    auto r = run("mx_switch", inputs, {2}, 9);
    const float picked[] = {1, 1, 1, 2, 3, 10, 10, 0, 0};
    for (int i = 0; i < 9; ++i) checkNear(r.lane(i), {picked[i], 10 * picked[i]});
}

TEST_CASE("conditional: switch with a constant which decided by prepare()") {
    // in_k = (k, -k); the `which` port holds 0, but the prepared constant decides:
    //   2.7 -> in3 (3 > 2.7 is the first true test); -1 -> in1; 10 -> zero; 9.5 -> in10
    std::vector<Input> inputs;
    std::vector<mxkit::eval::PrepareContext::Input> prepare;
    for (int k = 1; k <= 10; ++k) {
        inputs.push_back({static_cast<float>(k), -static_cast<float>(k)});
        prepare.push_back({"in" + std::to_string(k), "vector2", false, {}, "", "", {}});
    }
    inputs.push_back({0});
    prepare.push_back({"which", "float", true, {0}, "", "", {}});
    const float whiches[] = {2.7f, -1, 10, 9.5f};
    const float picked[] = {3, 1, 0, 10};
    for (int t = 0; t < 4; ++t) {
        prepare.back().value = {whiches[t]};
        checkNear(run("mx_switch", inputs, {2}, 3, nullptr, prepare).lane(2), {picked[t], -picked[t]});
    }
}

TEST_CASE("conditional: switch of matrices with an integer which") {
    std::vector<Input> inputs;
    for (int k = 1; k <= 10; ++k) {
        std::vector<float> m(16, 0.0f);
        m[0] = static_cast<float>(k);
        m[15] = -static_cast<float>(k);
        inputs.push_back(vec(m));
    }
    inputs.push_back({4});  // integer which 4 -> in5
    auto out = run("mx_switch", inputs, {16}).lane(0);
    CHECK(out[0] == doctest::Approx(5));
    CHECK(out[15] == doctest::Approx(-5));
    CHECK(out[5] == doctest::Approx(0));
}

TEST_CASE("conditional: and, or, xor, not truth tables") {
    // lanes (a, b) = (0,0), (0,1), (1,0), (1,1)
    const Input a = scalars({0, 0, 1, 1});
    const Input b = scalars({0, 1, 0, 1});
    auto andR = run("mx_and", {a, b}, {1}, 4);
    auto orR = run("mx_or", {a, b}, {1}, 4);
    auto xorR = run("mx_xor", {a, b}, {1}, 4);
    auto notR = run("mx_not", {a}, {1}, 4);
    const float andT[] = {0, 0, 0, 1}, orT[] = {0, 1, 1, 1}, xorT[] = {0, 1, 1, 0}, notT[] = {1, 1, 0, 0};
    for (int i = 0; i < 4; ++i) {
        checkNear(andR.lane(i), {andT[i]});
        checkNear(orR.lane(i), {orT[i]});
        checkNear(xorR.lane(i), {xorT[i]});
        checkNear(notR.lane(i), {notT[i]});
    }
}

TEST_CASE("organization: dot passes its input through") {
    checkNear(run("mx_dot", {{1, 2, 3}, Input::string("a note")}, {3}).lane(0), {1, 2, 3});
    checkNear(run("mx_dot", {vec({1, 0, 0, 0, 1, 0, 0, 0, 1}), Input::string("")}, {9}).lane(0), {1, 0, 0, 0, 1, 0, 0, 0, 1});
}

TEST_CASE("application: frame and time come from the batch") {
    mxkit::eval::GeometryBatch geometry;
    geometry.frame = 42;
    geometry.time = 1.75f;
    checkNear(run("mx_frame", {}, {1}, 2, &geometry).lane(1), {42});
    // time ignores fps (24 here): the host time as is
    checkNear(run("mx_time", {{24}}, {1}, 2, &geometry).lane(1), {1.75f});
    // the defaults of an empty batch: frame 1, time 0
    checkNear(run("mx_frame", {}, {1}).lane(0), {1});
    checkNear(run("mx_time", {{24}}, {1}).lane(0), {0});
}
