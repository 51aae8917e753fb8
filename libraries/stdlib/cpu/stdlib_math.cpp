// CPU kernels for the stdlib nodes of nodegroup "math".
//
// One kernel per node, named mx_<node>, serves every type variant of that node: the kernel reads the ports'
// component counts. A one-component second operand broadcasts (the "FA" variants); matrices are row-major
// (component r * N + c is row r, column c) and transform row vectors (v' = v * M), as the official GLSL and
// OSL implementations do. Where a node's variants mean different things, the port sizes tell them apart:
//   multiply, divide      9 x 9 or 16 x 16 components: matrix product (in1 * in2, in1 * inverse(in2));
//                         anything else is per component.
//   transformmatrix       vector2 x matrix33 and vector3 x matrix44 append a homogeneous 1 to `in`.
// Numeric choices (which formula, what happens at the edges) are in docs/evaluator-numerics.md.

#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "kernel_loops.h"
#include "mxkit/eval/transform.h"

namespace mxkit::stdlib_cpu {
namespace {

constexpr float kDegreesToRadians = 3.14159265358979323846f / 180.0f;

// GLSL's min/max/floor-based definitions, spelled out so NaN and signed-zero behaviour is the same.
inline float minOf(float x, float y) { return y < x ? y : x; }
inline float maxOf(float x, float y) { return x < y ? y : x; }
inline float modOf(float x, float y) { return x - y * std::floor(x / y); }

// ---- per-component arithmetic ------------------------------------------------------------------------

void mx_add(const KernelCall& call) { perComponent2(call, [](float a, float b) { return a + b; }); }
void mx_subtract(const KernelCall& call) { perComponent2(call, [](float a, float b) { return a - b; }); }

// out = in1 * in2 for row-major N x N matrices, lane by lane.
template <int N>
void matrixProduct(const KernelCall& call, const float* const* a, const float* const* b) {
    const OutPort& out = call.out();
    for (int r = 0; r < N; ++r)
        for (int c = 0; c < N; ++c) {
            float* po = out.component(r * N + c);
            for (int i = 0; i < call.count; ++i) {
                float sum = 0.0f;
                for (int k = 0; k < N; ++k) sum += a[r * N + k][i] * b[k * N + c][i];
                po[i] = sum;
            }
        }
}

template <int N>
void componentPointers(const InPort& port, const float** into) {
    for (int k = 0; k < N * N; ++k) into[k] = port.component(k);
}

bool isMatrixPair(const KernelCall& call, int components) {
    return call.in(0).components == components && call.in(1).components == components;
}

void mx_multiply(const KernelCall& call) {
    const float* a[16];
    const float* b[16];
    if (isMatrixPair(call, 9)) {
        componentPointers<3>(call.in(0), a);
        componentPointers<3>(call.in(1), b);
        matrixProduct<3>(call, a, b);
    } else if (isMatrixPair(call, 16)) {
        componentPointers<4>(call.in(0), a);
        componentPointers<4>(call.in(1), b);
        matrixProduct<4>(call, a, b);
    } else {
        perComponent2(call, [](float x, float y) { return x * y; });
    }
}

// ---- matrix helpers -------------------------------------------------------------------------------------

float determinant3(const float* m) {
    return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
           m[2] * (m[3] * m[7] - m[4] * m[6]);
}

// Inverse by adjugate / determinant; a singular matrix gives infinities or NaNs, as GLSL's inverse() does.
void inverse3(const float* m, float* r) {
    const float c00 = m[4] * m[8] - m[5] * m[7];
    const float c01 = m[5] * m[6] - m[3] * m[8];
    const float c02 = m[3] * m[7] - m[4] * m[6];
    const float inv = 1.0f / (m[0] * c00 + m[1] * c01 + m[2] * c02);
    r[0] = c00 * inv;
    r[1] = (m[2] * m[7] - m[1] * m[8]) * inv;
    r[2] = (m[1] * m[5] - m[2] * m[4]) * inv;
    r[3] = c01 * inv;
    r[4] = (m[0] * m[8] - m[2] * m[6]) * inv;
    r[5] = (m[2] * m[3] - m[0] * m[5]) * inv;
    r[6] = c02 * inv;
    r[7] = (m[1] * m[6] - m[0] * m[7]) * inv;
    r[8] = (m[0] * m[4] - m[1] * m[3]) * inv;
}

// The 2 x 2 minors of the top two rows (s) and of the bottom two rows (c), from which both the determinant
// and the adjugate of a 4 x 4 matrix follow (Laplace expansion along row pairs).
struct Minors4 {
    float s0, s1, s2, s3, s4, s5, c0, c1, c2, c3, c4, c5;
    explicit Minors4(const float* m)
        : s0(m[0] * m[5] - m[4] * m[1]), s1(m[0] * m[6] - m[4] * m[2]), s2(m[0] * m[7] - m[4] * m[3]),
          s3(m[1] * m[6] - m[5] * m[2]), s4(m[1] * m[7] - m[5] * m[3]), s5(m[2] * m[7] - m[6] * m[3]),
          c0(m[8] * m[13] - m[12] * m[9]), c1(m[8] * m[14] - m[12] * m[10]), c2(m[8] * m[15] - m[12] * m[11]),
          c3(m[9] * m[14] - m[13] * m[10]), c4(m[9] * m[15] - m[13] * m[11]), c5(m[10] * m[15] - m[14] * m[11]) {}
    float determinant() const { return s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0; }
};

float determinant4(const float* m) { return Minors4(m).determinant(); }

void inverse4(const float* m, float* r) {
    const Minors4 k(m);
    const float inv = 1.0f / k.determinant();
    r[0] = (m[5] * k.c5 - m[6] * k.c4 + m[7] * k.c3) * inv;
    r[1] = (-m[1] * k.c5 + m[2] * k.c4 - m[3] * k.c3) * inv;
    r[2] = (m[13] * k.s5 - m[14] * k.s4 + m[15] * k.s3) * inv;
    r[3] = (-m[9] * k.s5 + m[10] * k.s4 - m[11] * k.s3) * inv;
    r[4] = (-m[4] * k.c5 + m[6] * k.c2 - m[7] * k.c1) * inv;
    r[5] = (m[0] * k.c5 - m[2] * k.c2 + m[3] * k.c1) * inv;
    r[6] = (-m[12] * k.s5 + m[14] * k.s2 - m[15] * k.s1) * inv;
    r[7] = (m[8] * k.s5 - m[10] * k.s2 + m[11] * k.s1) * inv;
    r[8] = (m[4] * k.c4 - m[5] * k.c2 + m[7] * k.c0) * inv;
    r[9] = (-m[0] * k.c4 + m[1] * k.c2 - m[3] * k.c0) * inv;
    r[10] = (m[12] * k.s4 - m[13] * k.s2 + m[15] * k.s0) * inv;
    r[11] = (-m[8] * k.s4 + m[9] * k.s2 - m[11] * k.s0) * inv;
    r[12] = (-m[4] * k.c3 + m[5] * k.c1 - m[6] * k.c0) * inv;
    r[13] = (m[0] * k.c3 - m[1] * k.c1 + m[2] * k.c0) * inv;
    r[14] = (-m[12] * k.s3 + m[13] * k.s1 - m[14] * k.s0) * inv;
    r[15] = (m[8] * k.s3 - m[9] * k.s1 + m[10] * k.s0) * inv;
}

// Gathers lane i of an N x N matrix port into a small row-major array.
template <int N>
void loadMatrix(const InPort& port, int lane, float* m) {
    for (int k = 0; k < N * N; ++k) m[k] = port.at(k, lane);
}

template <int N>
void storeMatrix(const OutPort& port, int lane, const float* m) {
    for (int k = 0; k < N * N; ++k) port.component(k)[lane] = m[k];
}

// in1 * inverse(in2), lane by lane.
template <int N>
void matrixDivide(const KernelCall& call) {
    for (int i = 0; i < call.count; ++i) {
        float a[N * N], b[N * N], bInv[N * N], r[N * N];
        loadMatrix<N>(call.in(0), i, a);
        loadMatrix<N>(call.in(1), i, b);
        if constexpr (N == 3) inverse3(b, bInv); else inverse4(b, bInv);
        for (int row = 0; row < N; ++row)
            for (int col = 0; col < N; ++col) {
                float sum = 0.0f;
                for (int k = 0; k < N; ++k) sum += a[row * N + k] * bInv[k * N + col];
                r[row * N + col] = sum;
            }
        storeMatrix<N>(call.out(), i, r);
    }
}

void mx_divide(const KernelCall& call) {
    if (isMatrixPair(call, 9)) matrixDivide<3>(call);
    else if (isMatrixPair(call, 16)) matrixDivide<4>(call);
    else perComponent2(call, [](float a, float b) { return a / b; });
}

void mx_modulo(const KernelCall& call) { perComponent2(call, modOf); }
void mx_fract(const KernelCall& call) { perComponent1(call, [](float x) { return x - std::floor(x); }); }
void mx_invert(const KernelCall& call) { perComponent2(call, [](float in, float amount) { return amount - in; }); }
void mx_absval(const KernelCall& call) { perComponent1(call, [](float x) { return std::fabs(x); }); }
void mx_sign(const KernelCall& call) {
    perComponent1(call, [](float x) { return static_cast<float>(x > 0.0f) - static_cast<float>(x < 0.0f); });
}
void mx_floor(const KernelCall& call) { perComponent1(call, [](float x) { return std::floor(x); }); }
void mx_ceil(const KernelCall& call) { perComponent1(call, [](float x) { return std::ceil(x); }); }
void mx_round(const KernelCall& call) { perComponent1(call, [](float x) { return std::round(x); }); }
void mx_power(const KernelCall& call) { perComponent2(call, [](float a, float b) { return std::pow(a, b); }); }

void mx_sin(const KernelCall& call) { perComponent1(call, [](float x) { return std::sin(x); }); }
void mx_cos(const KernelCall& call) { perComponent1(call, [](float x) { return std::cos(x); }); }
void mx_tan(const KernelCall& call) { perComponent1(call, [](float x) { return std::tan(x); }); }
void mx_asin(const KernelCall& call) { perComponent1(call, [](float x) { return std::asin(x); }); }
void mx_acos(const KernelCall& call) { perComponent1(call, [](float x) { return std::acos(x); }); }
void mx_atan2(const KernelCall& call) { perComponent2(call, [](float y, float x) { return std::atan2(y, x); }); }
void mx_sqrt(const KernelCall& call) { perComponent1(call, [](float x) { return std::sqrt(x); }); }
void mx_ln(const KernelCall& call) { perComponent1(call, [](float x) { return std::log(x); }); }
void mx_exp(const KernelCall& call) { perComponent1(call, [](float x) { return std::exp(x); }); }

void mx_clamp(const KernelCall& call) {
    perComponent3(call, [](float x, float low, float high) { return minOf(maxOf(x, low), high); });
}
void mx_min(const KernelCall& call) { perComponent2(call, minOf); }
void mx_max(const KernelCall& call) { perComponent2(call, maxOf); }

void mx_trianglewave(const KernelCall& call) {
    // The official nodegraph: 0.5 - |mod(|x|, 1) - 0.5|.
    perComponent1(call, [](float x) { return 0.5f - std::fabs(modOf(std::fabs(x), 1.0f) - 0.5f); });
}

// ---- reductions over the components of a vector ---------------------------------------------------------

template <class Op>
void reduceComponents(const KernelCall& call, Op op) {
    const InPort& in = call.in(0);
    float* po = call.out().component(0);
    const float* p0 = in.component(0);
    for (int i = 0; i < call.count; ++i) po[i] = p0[i];
    for (int c = 1; c < in.components; ++c) {
        const float* pc = in.component(c);
        for (int i = 0; i < call.count; ++i) po[i] = op(po[i], pc[i]);
    }
}

void mx_mincomponent(const KernelCall& call) { reduceComponents(call, minOf); }
void mx_maxcomponent(const KernelCall& call) { reduceComponents(call, maxOf); }

// out[i] = sum over components of a[c][i] * b[c][i].
void dotLanes(const InPort& a, const InPort& b, int count, float* out) {
    for (int i = 0; i < count; ++i) out[i] = 0.0f;
    for (int c = 0; c < a.components; ++c) {
        const float* pa = a.component(c);
        const float* pb = b.component(c);
        for (int i = 0; i < count; ++i) out[i] += pa[i] * pb[i];
    }
}

void mx_dotproduct(const KernelCall& call) { dotLanes(call.in(0), call.in(1), call.count, call.out().component(0)); }

void mx_magnitude(const KernelCall& call) {
    float* po = call.out().component(0);
    dotLanes(call.in(0), call.in(0), call.count, po);
    for (int i = 0; i < call.count; ++i) po[i] = std::sqrt(po[i]);
}

void mx_distance(const KernelCall& call) {
    const InPort& a = call.in(0);
    const InPort& b = call.in(1);
    float* po = call.out().component(0);
    for (int i = 0; i < call.count; ++i) po[i] = 0.0f;
    for (int c = 0; c < a.components; ++c) {
        const float* pa = a.component(c);
        const float* pb = b.component(c);
        for (int i = 0; i < call.count; ++i) {
            const float d = pa[i] - pb[i];
            po[i] += d * d;
        }
    }
    for (int i = 0; i < call.count; ++i) po[i] = std::sqrt(po[i]);
}

// 1 / |v|, or 0 for a zero vector so that normalising it gives zero rather than NaN.
inline float inverseLength(float squaredLength) {
    return squaredLength > 0.0f ? 1.0f / std::sqrt(squaredLength) : 0.0f;
}

// Writes in / |in| to out, component by component; `in` and `out` have the same component count.
void normalizeInto(const InPort& in, const OutPort& out, int count) {
    float scale[kBatchSize];
    dotLanes(in, in, count, scale);
    for (int i = 0; i < count; ++i) scale[i] = inverseLength(scale[i]);
    for (int c = 0; c < out.components; ++c) {
        const float* pi = in.component(c);
        float* po = out.component(c);
        for (int i = 0; i < count; ++i) po[i] = pi[i] * scale[i];
    }
}

void mx_normalize(const KernelCall& call) { normalizeInto(call.in(0), call.out(), call.count); }

void mx_crossproduct(const KernelCall& call) {
    const InPort& a = call.in(0);
    const InPort& b = call.in(1);
    const OutPort& out = call.out();
    for (int c = 0; c < 3; ++c) {
        const int j = (c + 1) % 3, k = (c + 2) % 3;
        const float* aj = a.component(j);
        const float* ak = a.component(k);
        const float* bj = b.component(j);
        const float* bk = b.component(k);
        float* po = out.component(c);
        for (int i = 0; i < call.count; ++i) po[i] = aj[i] * bk[i] - ak[i] * bj[i];
    }
}

// ---- spaces -----------------------------------------------------------------------------------------------
// Object (= model) and world space are one space unless the batch carries the object's placement
// (GeometryBatch::toWorld, --transform): then transformpoint moves by the whole matrix, transformvector by its
// linear part, transformnormal by its inverse transpose and renormalises, as the official GLSL does. Without a
// transform, or between a space and itself, points and vectors pass through and normals are renormalised.

// Whether the node moves values from object to world (toWorld), back, or not at all.
struct SpacePair {
    bool moves = false;
    bool toWorld = false;
};

std::shared_ptr<const void> prepareSpaces(const eval::PrepareContext& context) {
    std::optional<eval::GeometricSpace> spaces[2];
    const char* names[2] = {"fromspace", "tospace"};
    for (int k = 0; k < 2; ++k) {
        const eval::PrepareContext::Input* input = context.find(names[k]);
        if (!input && context.inputs.size() == 3) input = &context.inputs[static_cast<std::size_t>(1 + k)];
        if (!input || !input->constant) continue;
        spaces[k] = eval::geometricSpace(input->text);
        if (spaces[k] || !context.diagnostics) continue;
        Diagnostic d;
        d.severity = Severity::Warning;
        d.code = "eval/unknown-space";
        d.message = std::string("unknown space '") + input->text + "' in " + names[k] +
                    "; mxkit knows object, model and world, and leaves the value untransformed";
        d.location = context.location;
        context.diagnostics->push_back(std::move(d));
    }
    SpacePair pair;
    pair.moves = spaces[0] && spaces[1] && *spaces[0] != *spaces[1];
    pair.toWorld = pair.moves && *spaces[1] == eval::GeometricSpace::World;
    return std::make_shared<const SpacePair>(pair);
}

void transformBySpaces(const KernelCall& call, eval::VectorKind kind) {
    const SpacePair* pair = static_cast<const SpacePair*>(call.state);
    const bool moves = pair && pair->moves && call.geometry;
    eval::transformLanes(moves ? call.geometry->toWorld : nullptr, moves && pair->toWorld, kind, call.in(0).data,
                         call.out().data, call.count);
}

void mx_transformpoint(const KernelCall& call) { transformBySpaces(call, eval::VectorKind::Point); }
void mx_transformvector(const KernelCall& call) { transformBySpaces(call, eval::VectorKind::Vector); }
void mx_transformnormal(const KernelCall& call) { transformBySpaces(call, eval::VectorKind::Normal); }

// out_j = sum_i in_i * mat[i][j], with a homogeneous 1 appended to `in` when it is one shorter than the
// matrix (vector2 x matrix33, vector3 x matrix44).
void mx_transformmatrix(const KernelCall& call) {
    const InPort& in = call.in(0);
    const InPort& mat = call.in(1);
    const OutPort& out = call.out();
    const int n = mat.components == 16 ? 4 : 3;
    const bool homogeneous = in.components < n;
    for (int j = 0; j < out.components; ++j) {
        float* po = out.component(j);
        if (homogeneous) {
            const float* t = mat.component((n - 1) * n + j);
            for (int i = 0; i < call.count; ++i) po[i] = t[i];
        } else {
            for (int i = 0; i < call.count; ++i) po[i] = 0.0f;
        }
        for (int r = 0; r < in.components; ++r) {
            const float* pv = in.component(r);
            const float* pm = mat.component(r * n + j);
            for (int i = 0; i < call.count; ++i) po[i] += pv[i] * pm[i];
        }
    }
}

// ---- matrices -------------------------------------------------------------------------------------------

void mx_transpose(const KernelCall& call) {
    const InPort& in = call.in(0);
    const int n = in.components == 16 ? 4 : 3;
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const float* pi = in.component(c * n + r);
            float* po = call.out().component(r * n + c);
            for (int i = 0; i < call.count; ++i) po[i] = pi[i];
        }
}

void mx_determinant(const KernelCall& call) {
    float* po = call.out().component(0);
    for (int i = 0; i < call.count; ++i) {
        float m[16];
        if (call.in(0).components == 16) {
            loadMatrix<4>(call.in(0), i, m);
            po[i] = determinant4(m);
        } else {
            loadMatrix<3>(call.in(0), i, m);
            po[i] = determinant3(m);
        }
    }
}

void mx_invertmatrix(const KernelCall& call) {
    for (int i = 0; i < call.count; ++i) {
        float m[16], r[16];
        if (call.in(0).components == 16) {
            loadMatrix<4>(call.in(0), i, m);
            inverse4(m, r);
            storeMatrix<4>(call.out(), i, r);
        } else {
            loadMatrix<3>(call.in(0), i, m);
            inverse3(m, r);
            storeMatrix<3>(call.out(), i, r);
        }
    }
}

// Rows in1..in3 (matrix33) or in1..in4 (matrix44); vector3 rows of a matrix44 get a fourth column of
// 0, 0, 0, 1.
void mx_creatematrix(const KernelCall& call) {
    const OutPort& out = call.out();
    const int n = out.components == 16 ? 4 : 3;
    for (int r = 0; r < n; ++r) {
        const InPort& row = call.in(r);
        for (int c = 0; c < n; ++c) {
            float* po = out.component(r * n + c);
            if (c < row.components) {
                const float* pi = row.component(c);
                for (int i = 0; i < call.count; ++i) po[i] = pi[i];
            } else {
                const float fill = r == n - 1 ? 1.0f : 0.0f;
                for (int i = 0; i < call.count; ++i) po[i] = fill;
            }
        }
    }
}

// ---- rotations and optics -------------------------------------------------------------------------------

void mx_rotate2d(const KernelCall& call) {
    const float* x = call.in(0).component(0);
    const float* y = call.in(0).component(1);
    const float* amount = call.in(1).component(0);
    float* ox = call.out().component(0);
    float* oy = call.out().component(1);
    for (int i = 0; i < call.count; ++i) {
        const float a = amount[i] * kDegreesToRadians;
        const float s = std::sin(a), c = std::cos(a);
        const float vx = x[i], vy = y[i];
        ox[i] = c * vx + s * vy;
        oy[i] = -s * vx + c * vy;
    }
}

void mx_rotate3d(const KernelCall& call) {
    const InPort& in = call.in(0);
    const float* amount = call.in(1).component(0);
    const InPort& axis = call.in(2);
    const OutPort& out = call.out();
    for (int i = 0; i < call.count; ++i) {
        const float v[3] = {in.at(0, i), in.at(1, i), in.at(2, i)};
        float k[3] = {axis.at(0, i), axis.at(1, i), axis.at(2, i)};
        const float scale = inverseLength(k[0] * k[0] + k[1] * k[1] + k[2] * k[2]);
        for (float& kc : k) kc *= scale;
        const float a = amount[i] * kDegreesToRadians;
        const float s = std::sin(a), c = std::cos(a);
        const float kv = (k[0] * v[0] + k[1] * v[1] + k[2] * v[2]) * (1.0f - c);
        // v c + (v x k) s + k (k . v)(1 - c): Rodrigues' formula with the cross product reversed, as the
        // official implementation writes it for row vectors.
        const float cross[3] = {v[1] * k[2] - v[2] * k[1], v[2] * k[0] - v[0] * k[2], v[0] * k[1] - v[1] * k[0]};
        for (int comp = 0; comp < 3; ++comp) out.component(comp)[i] = v[comp] * c + cross[comp] * s + k[comp] * kv;
    }
}

void mx_reflect(const KernelCall& call) {
    const InPort& in = call.in(0);
    const InPort& normal = call.in(1);
    float d[kBatchSize];
    dotLanes(normal, in, call.count, d);
    for (int c = 0; c < 3; ++c) {
        const float* pi = in.component(c);
        const float* pn = normal.component(c);
        float* po = call.out().component(c);
        for (int i = 0; i < call.count; ++i) po[i] = pi[i] - 2.0f * d[i] * pn[i];
    }
}

void mx_refract(const KernelCall& call) {
    const InPort& in = call.in(0);
    const InPort& normal = call.in(1);
    const float* ior = call.in(2).component(0);
    float d[kBatchSize], nScale[kBatchSize], keep[kBatchSize];
    dotLanes(in, normal, call.count, d);
    for (int i = 0; i < call.count; ++i) {
        const float k = 1.0f - ior[i] * ior[i] * (1.0f - d[i] * d[i]);
        keep[i] = 0.0f > k ? 0.0f : 1.0f;  // total internal reflection gives the zero vector
        nScale[i] = ior[i] * d[i] + std::sqrt(maxOf(k, 0.0f));
    }
    for (int c = 0; c < 3; ++c) {
        const float* pi = in.component(c);
        const float* pn = normal.component(c);
        float* po = call.out().component(c);
        for (int i = 0; i < call.count; ++i) po[i] = keep[i] * (ior[i] * pi[i] - nScale[i] * pn[i]);
    }
}

// in (encoded in [0, 1]), scale (float or vector2), normal, tangent, bitangent.
void mx_normalmap(const KernelCall& call) {
    const InPort& in = call.in(0);
    const InPort& scale = call.in(1);
    const InPort& n = call.in(2);
    const InPort& t = call.in(3);
    const InPort& b = call.in(4);
    const OutPort& out = call.out();
    for (int i = 0; i < call.count; ++i) {
        float v[3] = {in.at(0, i), in.at(1, i), in.at(2, i)};
        const bool zero = v[0] * v[0] + v[1] * v[1] + v[2] * v[2] == 0.0f;
        for (float& vc : v) vc = vc * 2.0f - 1.0f;
        if (zero) v[0] = 0.0f, v[1] = 0.0f, v[2] = 1.0f;
        const float sx = scale.at(0, i);
        const float sy = scale.at(scale.components == 1 ? 0 : 1, i);
        float r[3];
        for (int c = 0; c < 3; ++c) r[c] = t.at(c, i) * v[0] * sx + b.at(c, i) * v[1] * sy + n.at(c, i) * v[2];
        const float inv = inverseLength(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        for (int c = 0; c < 3; ++c) out.component(c)[i] = r[c] * inv;
    }
}

const eval::KernelDefinition kKernels[] = {
    {"mx_add", mx_add},
    {"mx_subtract", mx_subtract},
    {"mx_multiply", mx_multiply},
    {"mx_divide", mx_divide},
    {"mx_modulo", mx_modulo},
    {"mx_fract", mx_fract},
    {"mx_invert", mx_invert},
    {"mx_absval", mx_absval},
    {"mx_sign", mx_sign},
    {"mx_floor", mx_floor},
    {"mx_ceil", mx_ceil},
    {"mx_round", mx_round},
    {"mx_power", mx_power},
    {"mx_sin", mx_sin},
    {"mx_cos", mx_cos},
    {"mx_tan", mx_tan},
    {"mx_asin", mx_asin},
    {"mx_acos", mx_acos},
    {"mx_atan2", mx_atan2},
    {"mx_sqrt", mx_sqrt},
    {"mx_ln", mx_ln},
    {"mx_exp", mx_exp},
    {"mx_clamp", mx_clamp},
    {"mx_min", mx_min},
    {"mx_max", mx_max},
    {"mx_trianglewave", mx_trianglewave},
    {"mx_mincomponent", mx_mincomponent},
    {"mx_maxcomponent", mx_maxcomponent},
    {"mx_normalize", mx_normalize},
    {"mx_magnitude", mx_magnitude},
    {"mx_distance", mx_distance},
    {"mx_dotproduct", mx_dotproduct},
    {"mx_crossproduct", mx_crossproduct},
    // They read the batch's transform, so a constant input does not make them constant.
    {"mx_transformpoint", mx_transformpoint, prepareSpaces, true},
    {"mx_transformvector", mx_transformvector, prepareSpaces, true},
    {"mx_transformnormal", mx_transformnormal, prepareSpaces, true},
    {"mx_transformmatrix", mx_transformmatrix},
    {"mx_transpose", mx_transpose},
    {"mx_determinant", mx_determinant},
    {"mx_invertmatrix", mx_invertmatrix},
    {"mx_creatematrix", mx_creatematrix},
    {"mx_rotate2d", mx_rotate2d},
    {"mx_rotate3d", mx_rotate3d},
    {"mx_reflect", mx_reflect},
    {"mx_refract", mx_refract},
    {"mx_normalmap", mx_normalmap},
};

const eval::KernelRegistration kRegistration(kKernels, sizeof(kKernels) / sizeof(kKernels[0]));

}  // namespace
}  // namespace mxkit::stdlib_cpu
