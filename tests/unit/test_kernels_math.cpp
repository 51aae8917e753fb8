// Kernels of nodegroup "math". Every expected value is worked out by hand from the formula in the comment
// next to it (the official GLSL/OSL implementation's formula where it differs from the spec's prose).

#include <cmath>

#include "kernel_harness.h"

using kernel_test::checkNear;
using kernel_test::Input;
using kernel_test::run;
using kernel_test::scalars;
using kernel_test::vec;

namespace {

const float kPi = 3.14159265358979f;
const std::vector<float> kIdentity3 = {1, 0, 0, 0, 1, 0, 0, 0, 1};
const std::vector<float> kIdentity4 = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

}  // namespace

TEST_CASE("math: add, subtract per component, with float broadcast and matrices") {
    // ND_add_color3: (1, 2, 3) + (0.5, -1, 4) = (1.5, 1, 7)
    checkNear(run("mx_add", {{1, 2, 3}, {0.5f, -1, 4}}, {3}).lane(0), {1.5f, 1, 7});
    // ND_add_vector4FA: (1, 2, 3, 4) + 10 = (11, 12, 13, 14)
    checkNear(run("mx_add", {{1, 2, 3, 4}, {10}}, {4}).lane(0), {11, 12, 13, 14});
    // ND_add_integer: 3 + 4 = 7
    checkNear(run("mx_add", {{3}, {4}}, {1}).lane(0), {7});
    // ND_add_matrix33FA: identity + 2 = 3 on the diagonal, 2 elsewhere
    checkNear(run("mx_add", {vec(kIdentity3), {2}}, {9}).lane(0), {3, 2, 2, 2, 3, 2, 2, 2, 3});
    // ND_subtract_vector2: (5, 1) - (2, 3) = (3, -2); ND_subtract_color3FA: (1, 2, 3) - 1 = (0, 1, 2)
    checkNear(run("mx_subtract", {{5, 1}, {2, 3}}, {2}).lane(0), {3, -2});
    checkNear(run("mx_subtract", {{1, 2, 3}, {1}}, {3}).lane(0), {0, 1, 2});
}

TEST_CASE("math: several lanes are computed independently") {
    // lanes: 1+10, 2+20, 3+30
    auto r = run("mx_add", {scalars({1, 2, 3}), scalars({10, 20, 30})}, {1}, 3);
    checkNear(r.lane(0), {11});
    checkNear(r.lane(1), {22});
    checkNear(r.lane(2), {33});
}

TEST_CASE("math: multiply and divide, per component and as matrices") {
    // (2, 3, 4) * (0.5, 2, -1) = (1, 6, -4); (2, 3) * 3 = (6, 9)
    checkNear(run("mx_multiply", {{2, 3, 4}, {0.5f, 2, -1}}, {3}).lane(0), {1, 6, -4});
    checkNear(run("mx_multiply", {{2, 3}, {3}}, {2}).lane(0), {6, 9});
    // (1, 6) / (4, 3) = (0.25, 2); (3, 6, 9, 12) / 3 = (1, 2, 3, 4)
    checkNear(run("mx_divide", {{1, 6}, {4, 3}}, {2}).lane(0), {0.25f, 2});
    checkNear(run("mx_divide", {{3, 6, 9, 12}, {3}}, {4}).lane(0), {1, 2, 3, 4});

    // matrix33 product, row-major: A = [1 2 0; 0 1 0; 0 0 2], B = [1 0 0; 3 1 0; 0 0 1]
    // A*B row 0 = 1*(1,0,0) + 2*(3,1,0) = (7, 2, 0); row 1 = (3, 1, 0); row 2 = 2*(0,0,1) = (0, 0, 2)
    const std::vector<float> a3 = {1, 2, 0, 0, 1, 0, 0, 0, 2};
    const std::vector<float> b3 = {1, 0, 0, 3, 1, 0, 0, 0, 1};
    checkNear(run("mx_multiply", {vec(a3), vec(b3)}, {9}).lane(0), {7, 2, 0, 3, 1, 0, 0, 0, 2});
    // matrix44: scale(2) * translate(1, 2, 3) = [2 0 0 0; 0 2 0 0; 0 0 2 0; 1 2 3 1]
    const std::vector<float> s4 = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
    const std::vector<float> t4 = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1};
    checkNear(run("mx_multiply", {vec(s4), vec(t4)}, {16}).lane(0), {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1});
    // divide = in1 * inverse(in2): (S*T) / T = S; inverse(T) is the translation by (-1, -2, -3)
    const std::vector<float> st4 = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1};
    checkNear(run("mx_divide", {vec(st4), vec(t4)}, {16}).lane(0), s4);
    // A / B with B = [1 0 0; 3 1 0; 0 0 1], inverse(B) = [1 0 0; -3 1 0; 0 0 1]
    // A * inverse(B): row 0 = 1*(1,0,0) + 2*(-3,1,0) = (-5, 2, 0); row 1 = (-3, 1, 0); row 2 = (0, 0, 2)
    checkNear(run("mx_divide", {vec(a3), vec(b3)}, {9}).lane(0), {-5, 2, 0, -3, 1, 0, 0, 0, 2});
}

TEST_CASE("math: modulo follows mod(x, y) = x - y * floor(x / y)") {
    // 7.5 mod 2 = 7.5 - 2*3 = 1.5; -1 mod 3 = -1 - 3*(-1) = 2; 5 mod -3 = 5 - (-3)*floor(-1.67) = 5 - 6 = -1
    checkNear(run("mx_modulo", {{7.5f, -1, 5}, {2, 3, -3}}, {3}).lane(0), {1.5f, 2, -1});
    // vector2FA: (2.5, -0.25) mod 1 = (0.5, 0.75)
    checkNear(run("mx_modulo", {{2.5f, -0.25f}, {1}}, {2}).lane(0), {0.5f, 0.75f});
}

TEST_CASE("math: fract, invert, absval, sign, floor, ceil, round") {
    // fract(x) = x - floor(x): 1.25 -> 0.25, -1.25 -> 0.75, 3 -> 0
    checkNear(run("mx_fract", {{1.25f, -1.25f, 3}}, {3}).lane(0), {0.25f, 0.75f, 0});
    // invert = amount - in: (1, 1, 1) - (0.25, 0.5, 2) = (0.75, 0.5, -1); FA: 2 - (0.5, 3) = (1.5, -1)
    checkNear(run("mx_invert", {{0.25f, 0.5f, 2}, {1, 1, 1}}, {3}).lane(0), {0.75f, 0.5f, -1});
    checkNear(run("mx_invert", {{0.5f, 3}, {2}}, {2}).lane(0), {1.5f, -1});
    checkNear(run("mx_absval", {{-2, 0, 3.5f}}, {3}).lane(0), {2, 0, 3.5f});
    checkNear(run("mx_sign", {{-2, 0, 3.5f, -0.0f}}, {4}).lane(0), {-1, 0, 1, 0});
    checkNear(run("mx_floor", {{1.7f, -1.2f, 2}}, {3}).lane(0), {1, -2, 2});
    checkNear(run("mx_ceil", {{1.2f, -1.7f, 2}}, {3}).lane(0), {2, -1, 2});
    // round: halves away from zero (OSL round): 2.5 -> 3, -2.5 -> -3, 1.4 -> 1, -1.6 -> -2
    checkNear(run("mx_round", {{2.5f, -2.5f, 1.4f, -1.6f}}, {4}).lane(0), {3, -3, 1, -2});
    // ND_floor_integer: float in, integer out: floor(-0.5) = -1
    checkNear(run("mx_floor", {{-0.5f}}, {1}).lane(0), {-1});
}

TEST_CASE("math: power, exp, ln, sqrt") {
    // 2^3 = 8, 9^0.5 = 3, 4^-1 = 0.25; FA: (2, 3)^2 = (4, 9)
    checkNear(run("mx_power", {{2, 9, 4}, {3, 0.5f, -1}}, {3}).lane(0), {8, 3, 0.25f});
    checkNear(run("mx_power", {{2, 3}, {2}}, {2}).lane(0), {4, 9});
    // exp(0) = 1, exp(1) = e = 2.718281828
    checkNear(run("mx_exp", {{0, 1}}, {2}).lane(0), {1, 2.718281828f});
    // ln(1) = 0, ln(e^2) = 2
    checkNear(run("mx_ln", {{1, 7.389056099f}}, {2}).lane(0), {0, 2});
    checkNear(run("mx_sqrt", {{4, 2.25f, 0}}, {3}).lane(0), {2, 1.5f, 0});
}

TEST_CASE("math: trigonometry in radians") {
    // sin(pi/6) = 0.5, sin(pi/2) = 1
    checkNear(run("mx_sin", {{kPi / 6, kPi / 2}}, {2}).lane(0), {0.5f, 1});
    // cos(pi/3) = 0.5, cos(pi) = -1
    checkNear(run("mx_cos", {{kPi / 3, kPi}}, {2}).lane(0), {0.5f, -1});
    // tan(pi/4) = 1
    checkNear(run("mx_tan", {{kPi / 4}}, {1}).lane(0), {1});
    // asin(0.5) = pi/6 = 0.5235988, acos(0.5) = pi/3 = 1.0471976
    checkNear(run("mx_asin", {{0.5f, 1}}, {2}).lane(0), {0.5235988f, kPi / 2});
    checkNear(run("mx_acos", {{0.5f, -1}}, {2}).lane(0), {1.0471976f, kPi});
    // atan2(iny, inx): (1, 1) -> pi/4; (1, -1) -> 3pi/4; (-1, 0) -> -pi/2
    checkNear(run("mx_atan2", {{1, 1, -1}, {1, -1, 0}}, {3}).lane(0), {kPi / 4, 3 * kPi / 4, -kPi / 2});
}

TEST_CASE("math: clamp, min, max") {
    // clamp(x, low, high) = min(max(x, low), high): (-1, 0.5, 2) in [0, 1] -> (0, 0.5, 1)
    checkNear(run("mx_clamp", {{-1, 0.5f, 2}, {0}, {1}}, {3}).lane(0), {0, 0.5f, 1});
    // per-component bounds: x=(5, 5), low=(0, 6), high=(4, 9) -> (4, 6)
    checkNear(run("mx_clamp", {{5, 5}, {0, 6}, {4, 9}}, {2}).lane(0), {4, 6});
    checkNear(run("mx_min", {{1, 5, -2}, {3, 2, -1}}, {3}).lane(0), {1, 2, -2});
    checkNear(run("mx_max", {{1, 5, -2}, {3, 2, -1}}, {3}).lane(0), {3, 5, -1});
    // FA: min((1, 4), 2) = (1, 2); max((1, 4), 2) = (2, 4)
    checkNear(run("mx_min", {{1, 4}, {2}}, {2}).lane(0), {1, 2});
    checkNear(run("mx_max", {{1, 4}, {2}}, {2}).lane(0), {2, 4});
}

TEST_CASE("math: mincomponent, maxcomponent") {
    checkNear(run("mx_mincomponent", {{3, -1, 2}}, {1}).lane(0), {-1});
    checkNear(run("mx_maxcomponent", {{3, -1, 2, 7}}, {1}).lane(0), {7});
    checkNear(run("mx_maxcomponent", {{0.5f, 0.25f}}, {1}).lane(0), {0.5f});
}

TEST_CASE("math: trianglewave = 0.5 - |mod(|x|, 1) - 0.5|") {
    // x=0 -> 0.5-0.5 = 0; 0.25 -> 0.5-0.25 = 0.25; 0.5 -> 0.5; 0.75 -> 0.25; 1.1 -> 0.5-|0.1-0.5| = 0.1;
    // -0.25 -> |x| = 0.25 -> 0.25
    auto r = run("mx_trianglewave", {scalars({0, 0.25f, 0.5f, 0.75f, 1.1f, -0.25f})}, {1}, 6);
    const float expected[] = {0, 0.25f, 0.5f, 0.25f, 0.1f, 0.25f};
    for (int i = 0; i < 6; ++i) checkNear(r.lane(i), {expected[i]});
}

TEST_CASE("math: vector reductions and products") {
    // |(3, 4)| = 5; |(1, 2, 2)| = 3; |(1, 1, 1, 1)| = 2
    checkNear(run("mx_magnitude", {{3, 4}}, {1}).lane(0), {5});
    checkNear(run("mx_magnitude", {{1, 2, 2}}, {1}).lane(0), {3});
    checkNear(run("mx_magnitude", {{1, 1, 1, 1}}, {1}).lane(0), {2});
    // distance((1, 1, 1), (2, 3, 3)) = |(1, 2, 2)| = 3
    checkNear(run("mx_distance", {{1, 1, 1}, {2, 3, 3}}, {1}).lane(0), {3});
    // dot((1, 2, 3), (4, -5, 6)) = 4 - 10 + 18 = 12; dot((1, 2), (3, 4)) = 11
    checkNear(run("mx_dotproduct", {{1, 2, 3}, {4, -5, 6}}, {1}).lane(0), {12});
    checkNear(run("mx_dotproduct", {{1, 2}, {3, 4}}, {1}).lane(0), {11});
    // cross((1, 0, 0), (0, 1, 0)) = (0, 0, 1); cross((1, 2, 3), (4, 5, 6)) = (2*6-3*5, 3*4-1*6, 1*5-2*4) = (-3, 6, -3)
    checkNear(run("mx_crossproduct", {{1, 0, 0}, {0, 1, 0}}, {3}).lane(0), {0, 0, 1});
    checkNear(run("mx_crossproduct", {{1, 2, 3}, {4, 5, 6}}, {3}).lane(0), {-3, 6, -3});
    // normalize((3, 4)) = (0.6, 0.8); (0, 0, 2) -> (0, 0, 1); (1, 1, 1, 1) -> 0.5 each; zero stays zero
    checkNear(run("mx_normalize", {{3, 4}}, {2}).lane(0), {0.6f, 0.8f});
    checkNear(run("mx_normalize", {{0, 0, 2}}, {3}).lane(0), {0, 0, 1});
    checkNear(run("mx_normalize", {{1, 1, 1, 1}}, {4}).lane(0), {0.5f, 0.5f, 0.5f, 0.5f});
    checkNear(run("mx_normalize", {{0, 0, 0}}, {3}).lane(0), {0, 0, 0});
}

TEST_CASE("math: transformpoint/vector/normal in mxkit's single space") {
    // object = model = world: points and vectors pass through; normals are renormalised: (0, 3, 4) / 5
    checkNear(run("mx_transformpoint", {{1, 2, 3}, Input::string("object"), Input::string("world")}, {3}).lane(0), {1, 2, 3});
    checkNear(run("mx_transformvector", {{1, 2, 3}, Input::string("world"), Input::string("model")}, {3}).lane(0), {1, 2, 3});
    checkNear(run("mx_transformnormal", {{0, 3, 4}, Input::string(""), Input::string("world")}, {3}).lane(0), {0, 0.6f, 0.8f});

    // An unknown space is reported by prepare() and the value is left untransformed.
    const auto* k = mxkit::eval::findKernel("mx_transformpoint");
    REQUIRE(k);
    REQUIRE((k->prepare != nullptr));
    mxkit::Diagnostics diagnostics;
    mxkit::eval::PrepareContext context;
    context.inputs = {{"in", "vector3", false, {}, "", "", {}}, {"fromspace", "string", true, {}, "camera", "", {}},
                      {"tospace", "string", true, {}, "world", "", {}}};
    context.diagnostics = &diagnostics;
    k->prepare(context);
    REQUIRE(diagnostics.size() == 1);
    CHECK(diagnostics[0].severity == mxkit::Severity::Warning);
    CHECK(diagnostics[0].message.find("camera") != std::string::npos);

    diagnostics.clear();
    context.inputs[1].text = "object";
    k->prepare(context);
    CHECK(diagnostics.empty());
}

TEST_CASE("math: transformmatrix uses row vectors, v' = v * M") {
    // vector3 x matrix33: M = [1 2 0; 0 1 0; 0 0 2], v = (1, 1, 1): out_j = sum_i v_i M[i][j] = (1, 3, 2)
    checkNear(run("mx_transformmatrix", {{1, 1, 1}, vec({1, 2, 0, 0, 1, 0, 0, 0, 2})}, {3}).lane(0), {1, 3, 2});
    // vector2 x matrix33 (homogeneous 1): M = [2 0 0; 0 3 0; 5 7 1], v = (1, 1): (1*2 + 5, 1*3 + 7) = (7, 10)
    checkNear(run("mx_transformmatrix", {{1, 1}, vec({2, 0, 0, 0, 3, 0, 5, 7, 1})}, {2}).lane(0), {7, 10});
    // vector3 x matrix44 (homogeneous 1): translation row (1, 2, 3): (1, 1, 1) -> (2, 3, 4)
    const std::vector<float> t4 = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1};
    checkNear(run("mx_transformmatrix", {{1, 1, 1}, vec(t4)}, {3}).lane(0), {2, 3, 4});
    // vector4 x matrix44: (1, 1, 1, 0) * T = (1, 1, 1, 0) (w = 0 ignores translation); (1, 1, 1, 2) -> (3, 5, 7, 2)
    checkNear(run("mx_transformmatrix", {{1, 1, 1, 0}, vec(t4)}, {4}).lane(0), {1, 1, 1, 0});
    checkNear(run("mx_transformmatrix", {{1, 1, 1, 2}, vec(t4)}, {4}).lane(0), {3, 5, 7, 2});
}

TEST_CASE("math: transpose, determinant, invertmatrix") {
    checkNear(run("mx_transpose", {vec({1, 2, 3, 4, 5, 6, 7, 8, 9})}, {9}).lane(0), {1, 4, 7, 2, 5, 8, 3, 6, 9});
    std::vector<float> m4(16);
    for (int i = 0; i < 16; ++i) m4[static_cast<size_t>(i)] = static_cast<float>(i);
    checkNear(run("mx_transpose", {vec(m4)}, {16}).lane(0), {0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15});

    // det [2 0 1; 1 3 2; 1 1 2] = 2*(3*2 - 2*1) - 0 + 1*(1*1 - 3*1) = 2*4 - 2 = 6
    checkNear(run("mx_determinant", {vec({2, 0, 1, 1, 3, 2, 1, 1, 2})}, {1}).lane(0), {6});
    // det of scale(2) * translate = 2*2*2*1 = 8; det of a permutation swapping rows 0 and 1 = -1
    checkNear(run("mx_determinant", {vec({2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1})}, {1}).lane(0), {8});
    checkNear(run("mx_determinant", {vec({0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})}, {1}).lane(0), {-1});
    // det [1 2 0 0; 3 4 0 0; 0 0 5 6; 0 0 7 8] = (4 - 6) * (40 - 42) = 4
    checkNear(run("mx_determinant", {vec({1, 2, 0, 0, 3, 4, 0, 0, 0, 0, 5, 6, 0, 0, 7, 8})}, {1}).lane(0), {4});

    // inverse [2 0 1; 1 3 2; 1 1 2] = adj / 6; cofactors row by row:
    // C00 = 3*2-2*1 = 4, C01 = -(1*2-2*1) = 0, C02 = 1*1-3*1 = -2
    // C10 = -(0*2-1*1) = 1, C11 = 2*2-1*1 = 3, C12 = -(2*1-0*1) = -2
    // C20 = 0*2-1*3 = -3, C21 = -(2*2-1*1) = -3, C22 = 2*3-0*1 = 6
    // adj = transpose(C) = [4 1 -3; 0 3 -3; -2 -2 6]
    checkNear(run("mx_invertmatrix", {vec({2, 0, 1, 1, 3, 2, 1, 1, 2})}, {9}).lane(0),
              {4.0f / 6, 1.0f / 6, -3.0f / 6, 0, 3.0f / 6, -3.0f / 6, -2.0f / 6, -2.0f / 6, 1});
    // inverse of [1 2 0 0; 3 4 0 0; 0 0 5 6; 0 0 7 8]: block-diagonal, each 2x2 block [a b; c d] inverts to
    // [d -b; -c a] / (ad - bc): [1 2; 3 4] -> [-2 1; 1.5 -0.5]; [5 6; 7 8] -> [-4 3; 3.5 -2.5]
    checkNear(run("mx_invertmatrix", {vec({1, 2, 0, 0, 3, 4, 0, 0, 0, 0, 5, 6, 0, 0, 7, 8})}, {16}).lane(0),
              {-2, 1, 0, 0, 1.5f, -0.5f, 0, 0, 0, 0, -4, 3, 0, 0, 3.5f, -2.5f});
    // inverse of scale(2) then translate(1, 2, 3): scale 0.5 and translation -(1, 2, 3) * 0.5
    checkNear(run("mx_invertmatrix", {vec({2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1})}, {16}).lane(0),
              {0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 0.5f, 0, -0.5f, -1, -1.5f, 1});
    // a matrix mixing every row: [1 1 0 0; 0 1 1 0; 0 0 1 1; 1 0 0 2], det by expansion along column 0: 1*det[1 1 0; 0 1 1; 0 0 2] - 0 + 0 - 1*det[1 0 0; 1 1 0; 0 1 1] = 1*2 - 1*1 = 1
    checkNear(run("mx_determinant", {vec({1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 1, 1, 1, 0, 0, 2})}, {1}).lane(0), {1});
    // its inverse (det 1, so inverse = adjugate), solved row by row from M * X = I:
    // X = [2 -2 2 -1; -1 2 -2 1; 1 -1 2 -1; -1 1 -1 1]
    // check: row 0 of M (1 1 0 0) * X = (2-1, -2+2, 2-2, -1+1) = (1, 0, 0, 0)
    //        row 3 of M (1 0 0 2) * X = (2-2, -2+2, 2-2, -1+2) = (0, 0, 0, 1)
    checkNear(run("mx_invertmatrix", {vec({1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 1, 1, 1, 0, 0, 2})}, {16}).lane(0),
              {2, -2, 2, -1, -1, 2, -2, 1, 1, -1, 2, -1, -1, 1, -1, 1});
}

TEST_CASE("math: creatematrix rows") {
    // vector3 rows -> matrix33
    checkNear(run("mx_creatematrix", {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}, {9}).lane(0), {1, 2, 3, 4, 5, 6, 7, 8, 9});
    // vector3 rows -> matrix44: rows appended with 0, 0, 0 and 1 for in4
    checkNear(run("mx_creatematrix", {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}}, {16}).lane(0),
              {1, 2, 3, 0, 4, 5, 6, 0, 7, 8, 9, 0, 10, 11, 12, 1});
    // vector4 rows -> matrix44
    checkNear(run("mx_creatematrix", {{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}, {13, 14, 15, 16}}, {16}).lane(0),
              {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});
}

TEST_CASE("math: rotate2d and rotate3d follow the official implementation") {
    // rotate2d: (cos a * x + sin a * y, -sin a * x + cos a * y), a in degrees
    // a = 90: (1, 0) -> (0, -1); a = 30, (2, 0) -> (2 cos30, -2 sin30) = (1.7320508, -1)
    checkNear(run("mx_rotate2d", {{1, 0}, {90}}, {2}).lane(0), {0, -1});
    checkNear(run("mx_rotate2d", {{2, 0}, {30}}, {2}).lane(0), {1.7320508f, -1});
    // rotate3d: v c + cross(v, k) s + k (k . v)(1 - c), k = normalize(axis)
    // v = (1, 0, 0), k = (0, 0, 1), a = 90: 0 + cross((1,0,0),(0,0,1)) * 1 + 0 = (0*1-0*0, 0*0-1*1, 0) = (0, -1, 0)
    checkNear(run("mx_rotate3d", {{1, 0, 0}, {90}, {0, 0, 5}}, {3}).lane(0), {0, -1, 0});
    // v = (1, 2, 3) about k = (0, 1, 0) by 180: c = -1, s = 0: -(1, 2, 3) + (0, 1, 0) * 2 * 2 = (-1, 2, -3)
    checkNear(run("mx_rotate3d", {{1, 2, 3}, {180}, {0, 1, 0}}, {3}).lane(0), {-1, 2, -3});
    // amount 0 leaves v unchanged
    checkNear(run("mx_rotate3d", {{1, 2, 3}, {0}, {0, 1, 0}}, {3}).lane(0), {1, 2, 3});
}

TEST_CASE("math: reflect and refract") {
    // reflect: I - 2 (N . I) N; I = (1, -1, 0), N = (0, 1, 0): N.I = -1 -> (1, -1 + 2, 0) = (1, 1, 0)
    checkNear(run("mx_reflect", {{1, -1, 0}, {0, 1, 0}}, {3}).lane(0), {1, 1, 0});
    // refract with ior 1 passes straight through: k = 1 - 1*(1 - d^2) = d^2, I - (d + |d|) N;
    // I = (0.6, -0.8, 0), N = (0, 1, 0): d = -0.8, k = 0.64, sqrt(k) = 0.8: I - (-0.8 + 0.8) N = I
    checkNear(run("mx_refract", {{0.6f, -0.8f, 0}, {0, 1, 0}, {1}}, {3}).lane(0), {0.6f, -0.8f, 0});
    // ior 0.5: k = 1 - 0.25 * (1 - 0.64) = 0.91, sqrt = 0.9539392; ior*d = -0.4
    // out = 0.5 I - (-0.4 + 0.9539392) N = (0.3, -0.4 - 0.5539392, 0) = (0.3, -0.9539392, 0)
    checkNear(run("mx_refract", {{0.6f, -0.8f, 0}, {0, 1, 0}, {0.5f}}, {3}).lane(0), {0.3f, -0.9539392f, 0});
    // total internal reflection: ior 2, I = (0.8, -0.6, 0): k = 1 - 4 * (1 - 0.36) = -1.56 < 0 -> zero vector
    checkNear(run("mx_refract", {{0.8f, -0.6f, 0}, {0, 1, 0}, {2}}, {3}).lane(0), {0, 0, 0});
}

TEST_CASE("math: normalmap decodes and maps to the given frame") {
    // v = in * 2 - 1; out = normalize(T v.x sx + B v.y sy + N v.z)
    // in = (0.5, 0.5, 1) -> v = (0, 0, 1) -> N
    checkNear(run("mx_normalmap", {{0.5f, 0.5f, 1}, {1}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {3}).lane(0), {0, 0, 1});
    // in = (1, 0.5, 1) -> v = (1, 0, 1); T = x, N = z: (1, 0, 1) / sqrt2 = (0.7071068, 0, 0.7071068)
    checkNear(run("mx_normalmap", {{1, 0.5f, 1}, {1}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {3}).lane(0),
              {0.7071068f, 0, 0.7071068f});
    // vector2 scale (0.5, 3): in = (1, 0, 1) -> v = (1, -1, 1) -> (0.5, -3, 1) / sqrt(0.25 + 9 + 1)
    // sqrt(10.25) = 3.2015621: (0.1561738, -0.9370426, 0.3123475)
    checkNear(run("mx_normalmap", {{1, 0, 1}, {0.5f, 3}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {3}).lane(0),
              {0.1561738f, -0.9370426f, 0.3123475f});
    // an all-zero input means "no perturbation": (0, 0, 1) -> N
    checkNear(run("mx_normalmap", {{0, 0, 0}, {1}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}}, {3}).lane(0), {0, 1, 0});
}
