#include "mxkit/eval/transform.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>

namespace mxkit::eval {

namespace {

using Matrix3 = double[3][3];

double determinant(const Matrix3& a) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

void store(const Matrix3& from, float (&to)[3][3]) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) to[r][c] = static_cast<float>(from[r][c]);
}

// One lane's vector through a 3x3 matrix.
inline void apply3(const float (&m)[3][3], float x, float y, float z, float& ox, float& oy, float& oz) {
    ox = m[0][0] * x + m[0][1] * y + m[0][2] * z;
    oy = m[1][0] * x + m[1][1] * y + m[1][2] * z;
    oz = m[2][0] * x + m[2][1] * y + m[2][2] * z;
}

}  // namespace

SpaceTransformResult makeSpaceTransform(const std::array<double, 16>& m) {
    SpaceTransformResult result;
    for (std::size_t i = 0; i < 16; ++i)
        if (!std::isfinite(m[i])) {
            result.error = fmt::format("number {} of the matrix is not finite ({})", i + 1, m[i]);
            return result;
        }
    if (m[3] != 0.0 || m[7] != 0.0 || m[11] != 0.0 || m[15] != 1.0) {
        result.error = fmt::format("the matrix's last column is ({}, {}, {}, {}), not (0, 0, 0, 1): a projection is no "
                                   "placement in the world (numbers 4, 8, 12 and 16; the translation is 13 to 15)",
                                   m[3], m[7], m[11], m[15]);
        return result;
    }
    // Row vectors times M: world_c = sum_r p_r M[r][c] + M[3][c]. As column vectors, linear[c][r] = M[r][c].
    Matrix3 a;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) a[c][r] = m[static_cast<std::size_t>(r * 4 + c)];
    const double det = determinant(a);
    double scale = 1.0;
    for (int r = 0; r < 3; ++r) scale *= std::sqrt(a[r][0] * a[r][0] + a[r][1] * a[r][1] + a[r][2] * a[r][2]);
    if (!(std::abs(det) > 1e-9 * scale) || !std::isfinite(det)) {
        result.error = fmt::format("the matrix is singular (the determinant of its 3x3 part is {}): it flattens the "
                                   "object, and normals have no transform",
                                   det);
        return result;
    }
    Matrix3 inv;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            // The cofactor of a[c][r] over the determinant.
            const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
            inv[r][c] = (a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1]) / det;
        }
    Matrix3 normal, inverseNormal;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            normal[r][c] = inv[c][r];
            inverseNormal[r][c] = a[c][r];
        }
    SpaceTransform t{};
    store(a, t.linear);
    store(inv, t.inverseLinear);
    store(normal, t.normalMatrix);
    store(inverseNormal, t.inverseNormalMatrix);
    for (int r = 0; r < 3; ++r) {
        t.translation[r] = static_cast<float>(m[static_cast<std::size_t>(12 + r)]);
        double back = 0.0;
        for (int c = 0; c < 3; ++c) back -= inv[r][c] * m[static_cast<std::size_t>(12 + c)];
        t.inverseTranslation[r] = static_cast<float>(back);
    }
    result.transform = t;
    result.matrix = m;
    return result;
}

SpaceTransformResult parseSpaceTransform(std::string_view text) {
    std::array<double, 16> m{};
    std::size_t count = 0;
    std::size_t i = 0;
    auto separator = [](char c) { return c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (i < text.size()) {
        while (i < text.size() && separator(text[i])) ++i;
        if (i >= text.size()) break;
        std::size_t end = i;
        while (end < text.size() && !separator(text[end])) ++end;
        const std::string word(text.substr(i, end - i));
        if (count == 16) {
            SpaceTransformResult r;
            r.error = fmt::format("a matrix has 16 numbers, this has more ('{}' is the 17th)", word);
            return r;
        }
        char* stop = nullptr;
        errno = 0;
        const double v = std::strtod(word.c_str(), &stop);
        if (stop != word.c_str() + word.size() || errno == ERANGE) {
            SpaceTransformResult r;
            r.error = fmt::format("'{}' (number {} of the matrix) is not a number", word, count + 1);
            return r;
        }
        m[count++] = v;
        i = end;
    }
    if (count != 16) {
        SpaceTransformResult r;
        r.error = fmt::format("a matrix has 16 numbers (4 rows of 4), this has {}", count);
        return r;
    }
    return makeSpaceTransform(m);
}

SpaceTransformResult readSpaceTransform(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    SpaceTransformResult result;
    if (!in) {
        result.error = fmt::format("{}: cannot be read", path.string());
        return result;
    }
    constexpr std::size_t kLimit = 64 << 10;
    std::string text(kLimit + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (text.size() > kLimit) {
        result.error = fmt::format("{}: larger than 64 KiB, not a matrix", path.string());
        return result;
    }
    result = parseSpaceTransform(text);
    if (!result.transform) result.error = path.string() + ": " + result.error;
    return result;
}

std::optional<GeometricSpace> geometricSpace(std::string_view name) {
    if (name.empty() || name == "object" || name == "model") return GeometricSpace::Object;
    if (name == "world") return GeometricSpace::World;
    return std::nullopt;
}

std::shared_ptr<const void> prepareGeometricSpace(const PrepareContext& context) {
    const PrepareContext::Input* input = context.find("space");
    const std::optional<GeometricSpace> space = input ? geometricSpace(input->text) : GeometricSpace::Object;
    if (!space && context.diagnostics) {
        Diagnostic d;
        d.severity = Severity::Warning;
        d.code = "eval/unknown-space";
        d.message = "unknown space '" + input->text + "'; mxkit knows object, model and world, and takes object";
        d.location = context.location;
        context.diagnostics->push_back(std::move(d));
    }
    return std::make_shared<const GeometricSpace>(space.value_or(GeometricSpace::Object));
}

GeometricSpace geometricSpaceOf(const KernelCall& call) {
    return call.state ? *static_cast<const GeometricSpace*>(call.state) : GeometricSpace::Object;
}

void transformLanes(const SpaceTransform* transform, bool toWorld, VectorKind kind, const float* in, float* out, int count) {
    const float* ix = in;
    const float* iy = in + kBatchSize;
    const float* iz = in + 2 * kBatchSize;
    float* ox = out;
    float* oy = out + kBatchSize;
    float* oz = out + 2 * kBatchSize;
    if (!transform) {
        if (out != in)
            for (int c = 0; c < 3; ++c)
                for (int i = 0; i < count; ++i) out[c * kBatchSize + i] = in[c * kBatchSize + i];
    } else {
        const float(&m)[3][3] = kind == VectorKind::Normal ? (toWorld ? transform->normalMatrix : transform->inverseNormalMatrix)
                                                           : (toWorld ? transform->linear : transform->inverseLinear);
        const float* t = toWorld ? transform->translation : transform->inverseTranslation;
        const float tx = kind == VectorKind::Point ? t[0] : 0.0f, ty = kind == VectorKind::Point ? t[1] : 0.0f,
                    tz = kind == VectorKind::Point ? t[2] : 0.0f;
        for (int i = 0; i < count; ++i) {
            float x, y, z;
            apply3(m, ix[i], iy[i], iz[i], x, y, z);
            ox[i] = x + tx;
            oy[i] = y + ty;
            oz[i] = z + tz;
        }
    }
    if (kind == VectorKind::Direction || kind == VectorKind::Normal)
        for (int i = 0; i < count; ++i) {
            const float l2 = ox[i] * ox[i] + oy[i] * oy[i] + oz[i] * oz[i];
            const float s = l2 > 0.0f ? 1.0f / std::sqrt(l2) : 0.0f;
            ox[i] *= s;
            oy[i] *= s;
            oz[i] *= s;
        }
}

void tangentSpaceLanes(const GeometryBatch& geometry, float* values, int count) {
    // The frame as the geometric nodes give it in world space; the unit plane's constants where the batch has
    // no array.
    float frame[3][3 * kBatchSize];
    const float* arrays[3] = {geometry.tangent, geometry.bitangent, geometry.normal};
    const VectorKind kinds[3] = {VectorKind::Direction, VectorKind::Direction, VectorKind::Normal};
    for (int k = 0; k < 3; ++k) {
        if (arrays[k]) {
            geometricLanes(geometry, arrays[k], kinds[k], GeometricSpace::World, OutPort{frame[k], 3}, count);
            continue;
        }
        for (int c = 0; c < 3; ++c)
            for (int i = 0; i < count; ++i) frame[k][c * kBatchSize + i] = c == k ? 1.0f : 0.0f;
    }
    auto at = [&](int k, int c, int i) { return frame[k][c * kBatchSize + i]; };
    for (int i = 0; i < count; ++i) {
        const float n[3] = {values[i], values[kBatchSize + i], values[2 * kBatchSize + i]};
        // Cramer's rule: c_k = n . (F_{k+1} x F_{k+2}) / det, det = T . (B x N).
        float out[3], cofactor[3][3];
        for (int k = 0; k < 3; ++k) {
            const int a = (k + 1) % 3, b = (k + 2) % 3;
            for (int c = 0; c < 3; ++c) {
                const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
                cofactor[k][c] = at(a, c1, i) * at(b, c2, i) - at(a, c2, i) * at(b, c1, i);
            }
        }
        const float det = at(0, 0, i) * cofactor[0][0] + at(0, 1, i) * cofactor[0][1] + at(0, 2, i) * cofactor[0][2];
        const bool solvable = std::abs(det) > 1e-6f;
        for (int k = 0; k < 3; ++k)
            out[k] = solvable ? (n[0] * cofactor[k][0] + n[1] * cofactor[k][1] + n[2] * cofactor[k][2]) / det
                              : n[0] * at(k, 0, i) + n[1] * at(k, 1, i) + n[2] * at(k, 2, i);
        for (int c = 0; c < 3; ++c) values[c * kBatchSize + i] = out[c];
    }
}

void geometricLanes(const GeometryBatch& geometry, const float* array, VectorKind kind, GeometricSpace space,
                    const OutPort& out, int count) {
    if (space == GeometricSpace::World && geometry.toWorld) {
        transformLanes(geometry.toWorld, true, kind, array, out.data, count);
        return;
    }
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < count; ++i) out.data[c * kBatchSize + i] = array[c * kBatchSize + i];
}

}  // namespace mxkit::eval
