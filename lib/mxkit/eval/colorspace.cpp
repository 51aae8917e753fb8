#include "mxkit/eval/colorspace.h"
#include "mxkit/image/image_io.h"
#include "mxkit/model/colorspaces.h"

#include <algorithm>
#include <cmath>

namespace mxkit::eval {
namespace {

// The matrices below are the official cmlib values (their `matrix33` constants), which MaterialX applies to
// row vectors (out = in * M); this turns one into the column-vector form Matrix3 uses.
constexpr Matrix3 fromRowVectorForm(const Matrix3& m) {
    return {m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]};
}

constexpr Matrix3 kIdentity = {1, 0, 0, 0, 1, 0, 0, 0, 1};

// ACEScg (AP1 primaries) -> lin_rec709: cmlib's acescg_to_lin_rec709.
constexpr Matrix3 kAp1 = fromRowVectorForm({1.705050992658, -0.130256417507, -0.024003356805,    //
                                            -0.621792120657, 1.140804736575, -0.128968976065,    //
                                            -0.083258872001, -0.010548319068, 1.15297233287});
// Adobe RGB (1998) -> lin_rec709: cmlib's lin_adobergb_to_lin_rec709.
constexpr Matrix3 kAdobe = fromRowVectorForm({1.39835574e+00, -2.50233861e-16, 2.77555756e-17,   //
                                              -3.98355744e-01, 1.00000000e+00, -4.29289893e-02,  //
                                              0.00000000e+00, 0.00000000e+00, 1.04292899e+00});
// Display P3 -> lin_rec709: cmlib's lin_displayp3_to_lin_rec709.
constexpr Matrix3 kDisplayP3 = fromRowVectorForm({1.22493029, -0.04205868, -0.01964128,  //
                                                  -0.22492968, 1.04205894, -0.07864794,  //
                                                  0.00000006, -0.00000001, 1.09828925});

constexpr TransferFunction kLinear{TransferFunction::Kind::Linear, 1.0f};
constexpr TransferFunction kSrgb{TransferFunction::Kind::Srgb, 2.4f};
constexpr TransferFunction gamma(float g) { return {TransferFunction::Kind::Gamma, g}; }

// The specification's list of default colour spaces, plus cmlib's rec709_display. g18_ap1 and lin_srgb are
// named by the specification but have no cmlib node; they are built from the same parts.
const ColorSpace kColorSpaces[] = {
    {"lin_rec709", kLinear, kIdentity},
    {"lin_srgb", kLinear, kIdentity},
    {"srgb_texture", kSrgb, kIdentity},
    {"g22_rec709", gamma(2.2f), kIdentity},
    {"g18_rec709", gamma(1.8f), kIdentity},
    {"rec709_display", gamma(2.4f), kIdentity},
    {"acescg", kLinear, kAp1},
    {"lin_ap1", kLinear, kAp1},
    {"g22_ap1", gamma(2.2f), kAp1},
    {"g18_ap1", gamma(1.8f), kAp1},
    {"adobergb", gamma(563.0f / 256.0f), kAdobe},
    {"lin_adobergb", kLinear, kAdobe},
    {"srgb_displayp3", kSrgb, kDisplayP3},
    {"lin_displayp3", kLinear, kDisplayP3},
};

bool isUnmanaged(std::string_view name) { return isUnmanagedColorSpace(name); }

Matrix3 multiply(const Matrix3& a, const Matrix3& b) {
    Matrix3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) r[3 * i + j] += a[3 * i + k] * b[3 * k + j];
    return r;
}

// Inverse by cofactors; the primaries matrices are far from singular.
Matrix3 inverse(const Matrix3& m) {
    const double c00 = m[4] * m[8] - m[5] * m[7];
    const double c01 = m[5] * m[6] - m[3] * m[8];
    const double c02 = m[3] * m[7] - m[4] * m[6];
    const double det = m[0] * c00 + m[1] * c01 + m[2] * c02;
    return {c00 / det,
            (m[2] * m[7] - m[1] * m[8]) / det,
            (m[1] * m[5] - m[2] * m[4]) / det,
            c01 / det,
            (m[0] * m[8] - m[2] * m[6]) / det,
            (m[2] * m[3] - m[0] * m[5]) / det,
            c02 / det,
            (m[1] * m[6] - m[0] * m[7]) / det,
            (m[0] * m[4] - m[1] * m[3]) / det};
}

// The sRGB curve's breakpoints: 0.04045 encoded is 0.04045 / 12.92 = 0.0031308 linear.
constexpr float kSrgbEncodedBreak = 0.04045f;
constexpr float kSrgbLinearBreak = 0.0031308f;

// cmlib's srgb_texture_to_lin_rec709: above the breakpoint ((x + 0.055) / 1.055)^2.4, at or below it x / 12.92.
inline float srgbDecode(float x) {
    return x > kSrgbEncodedBreak ? std::pow(std::max(x + 0.055f, 0.0f) / 1.055f, 2.4f) : x / 12.92f;
}

// Its inverse.
inline float srgbEncode(float y) { return y > kSrgbLinearBreak ? 1.055f * std::pow(y, 1.0f / 2.4f) - 0.055f : y * 12.92f; }

void decodeSpan(const TransferFunction& t, const float* in, float* out, int n) {
    switch (t.kind) {
        case TransferFunction::Kind::Linear:
            std::copy_n(in, n, out);
            break;
        case TransferFunction::Kind::Srgb:
            for (int i = 0; i < n; ++i) out[i] = srgbDecode(in[i]);
            break;
        case TransferFunction::Kind::Gamma:
            for (int i = 0; i < n; ++i) out[i] = std::pow(std::max(in[i], 0.0f), t.gamma);
            break;
    }
}

void encodeSpan(const TransferFunction& t, float* values, int n) {
    switch (t.kind) {
        case TransferFunction::Kind::Linear:
            break;
        case TransferFunction::Kind::Srgb:
            for (int i = 0; i < n; ++i) values[i] = srgbEncode(values[i]);
            break;
        case TransferFunction::Kind::Gamma: {
            const float inv = 1.0f / t.gamma;
            for (int i = 0; i < n; ++i) values[i] = std::pow(std::max(values[i], 0.0f), inv);
            break;
        }
    }
}

}  // namespace

float decodeTransfer(const TransferFunction& transfer, float encoded) {
    switch (transfer.kind) {
        case TransferFunction::Kind::Linear:
            return encoded;
        case TransferFunction::Kind::Srgb:
            return srgbDecode(encoded);
        case TransferFunction::Kind::Gamma:
            return std::pow(std::max(encoded, 0.0f), transfer.gamma);
    }
    return encoded;
}

float encodeTransfer(const TransferFunction& transfer, float linear) {
    switch (transfer.kind) {
        case TransferFunction::Kind::Linear:
            return linear;
        case TransferFunction::Kind::Srgb:
            return srgbEncode(linear);
        case TransferFunction::Kind::Gamma:
            return std::pow(std::max(linear, 0.0f), 1.0f / transfer.gamma);
    }
    return linear;
}

const ColorSpace* findColorSpace(std::string_view name) {
    for (const ColorSpace& space : kColorSpaces)
        if (space.name == name) return &space;
    return nullptr;
}

std::vector<std::string_view> colorSpaceNames() {
    // The model layer's list is the one every layer agrees on; each of its names has a transform here
    // (tests/unit/test_colorspace.cpp checks it).
    return {std::begin(kStandardColorSpaces), std::end(kStandardColorSpaces)};
}

ColorTransformResult colorTransform(std::string_view source, std::string_view target) {
    ColorTransformResult result;
    if (isUnmanaged(source) || isUnmanaged(target)) {
        result.transform = ColorTransform{};
        return result;
    }
    if (source == target) {
        result.transform = ColorTransform{};
        return result;
    }
    const ColorSpace* from = findColorSpace(source);
    const ColorSpace* to = findColorSpace(target);
    if (!from || !to) {
        // Not MaterialX's: the colour configuration's (OpenColorIO through OpenImageIO), if it knows both.
        image::ColorProcessorResult configured = image::colorProcessor(std::string(source), std::string(target));
        if (!configured.processor) {
            result.error = configured.error;
            return result;
        }
        ColorTransform t;
        t.isIdentity = false;
        t.matrixIsIdentity = false;
        t.processor = std::move(configured.processor);
        result.transform = std::move(t);
        return result;
    }
    ColorTransform t;
    t.decode = from->transfer;
    t.encode = to->transfer;
    const Matrix3 m = from->toLinearRec709 == to->toLinearRec709 ? kIdentity
                                                                 : multiply(inverse(to->toLinearRec709), from->toLinearRec709);
    for (int i = 0; i < 9; ++i) t.matrix[static_cast<size_t>(i)] = static_cast<float>(m[static_cast<size_t>(i)]);
    t.matrixIsIdentity = m == kIdentity;
    const bool sameTransfer = from->transfer.kind == to->transfer.kind && from->transfer.gamma == to->transfer.gamma;
    t.isIdentity = t.matrixIsIdentity && sameTransfer;
    result.transform = t;
    return result;
}

void applyColorTransform(const ColorTransform& transform, const float* in, float* out, int components, int count,
                         int stride) {
    const bool copyAlpha = components == 4 && in != out;
    if (transform.isIdentity) {
        if (in != out)
            for (int c = 0; c < components; ++c) std::copy_n(in + c * stride, count, out + c * stride);
        return;
    }
    if (transform.processor) {
        if (in != out)
            for (int c = 0; c < components; ++c) std::copy_n(in + c * stride, count, out + c * stride);
        transform.processor->apply(out, count, stride);
        return;
    }
    // Chunks of kBatchSize lanes through a stack buffer, so that `in` may alias `out`.
    float linear[3][kBatchSize];
    const std::array<float, 9>& m = transform.matrix;
    for (int start = 0; start < count; start += kBatchSize) {
        const int n = std::min(kBatchSize, count - start);
        for (int c = 0; c < 3; ++c) decodeSpan(transform.decode, in + c * stride + start, linear[c], n);
        for (int r = 0; r < 3; ++r) {
            float* o = out + r * stride + start;
            if (transform.matrixIsIdentity) {
                std::copy_n(linear[r], n, o);
            } else {
                const float m0 = m[static_cast<size_t>(3 * r)], m1 = m[static_cast<size_t>(3 * r + 1)],
                            m2 = m[static_cast<size_t>(3 * r + 2)];
                for (int i = 0; i < n; ++i) o[i] = m0 * linear[0][i] + m1 * linear[1][i] + m2 * linear[2][i];
            }
            encodeSpan(transform.encode, o, n);
        }
    }
    if (copyAlpha) std::copy_n(in + 3 * stride, count, out + 3 * stride);
}

}  // namespace mxkit::eval
