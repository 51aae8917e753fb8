#pragma once
// MaterialX's default colour spaces and the transforms between them.
//
// A colour space is a transfer function (how encoded values relate to linear light) and a set of RGB
// primaries, given as the 3x3 matrix that takes its linear values to linear Rec.709, the hub the official
// colour-management library (cmlib) converts through. A transform from one space to another decodes with
// the source's transfer function, applies one combined matrix (source -> lin_rec709 -> target), and encodes
// with the target's transfer function. The names, transfer functions and matrices are the specification's
// list and the official cmlib nodegraphs; docs/evaluator-color-and-adjustment.md lists them.
//
// Any other name is looked up in OpenImageIO's colour configuration (the OpenColorIO config $OCIO names):
// a transform between two names of which one is not MaterialX's is the configuration's, from the first
// name to the second, both as the configuration spells them (docs/colour-management.md).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/eval/kernel.h"

namespace mxkit::image {
class ColorProcessor;
}

namespace mxkit::eval {

struct TransferFunction {
    enum class Kind {
        Linear,  // no encoding
        Srgb,    // the sRGB piecewise curve: linear below 0.04045 (encoded), exponent 2.4 above
        Gamma,   // a pure power law: linear = max(encoded, 0)^gamma
    };
    Kind kind = Kind::Linear;
    float gamma = 1.0f;  // for Kind::Gamma
};

// Encoded -> linear, and its inverse.
float decodeTransfer(const TransferFunction& transfer, float encoded);
float encodeTransfer(const TransferFunction& transfer, float linear);

// 3x3, row-major, acting on column vectors: out[r] = sum over c of m[3r + c] * in[c].
using Matrix3 = std::array<double, 9>;

struct ColorSpace {
    std::string_view name;
    TransferFunction transfer;
    Matrix3 toLinearRec709;  // linear values of this space -> linear Rec.709
};

// The named colour space (aliases included: lin_ap1 = acescg, lin_srgb = lin_rec709), or null.
const ColorSpace* findColorSpace(std::string_view name);
// Every name findColorSpace accepts, aliases included.
std::vector<std::string_view> colorSpaceNames();

struct ColorTransform {
    TransferFunction decode;                // the source's transfer function
    std::array<float, 9> matrix{};          // source linear -> target linear, as Matrix3
    TransferFunction encode;                // the target's transfer function, applied inverted
    bool matrixIsIdentity = true;
    bool isIdentity = true;                 // nothing to do at all (same space, or "none")
    // Set for a transform of the colour configuration (OpenColorIO), which replaces the three steps above.
    std::shared_ptr<const image::ColorProcessor> processor;
};

struct ColorTransformResult {
    std::optional<ColorTransform> transform;
    std::string error;  // "unknown colour space 'acescc' (...)" when transform is empty
    explicit operator bool() const { return transform.has_value(); }
};

// Whether values and images of a type are colour-managed: color3 and color4 only, as MaterialX's shader
// generators convert nothing else (vectors and floats are data).
inline bool isColorManagedType(std::string_view type) { return type == "color3" || type == "color4"; }

// The transform from `source` to `target`. "none" or an empty name on either side means no colour
// management: the identity; so do two equal names. Two of MaterialX's names never reach the colour
// configuration (nor load the image plugin).
ColorTransformResult colorTransform(std::string_view source, std::string_view target);

// Applies `transform` to `count` colours stored component-major with `stride` floats between components
// (kBatchSize for registers): `components` is 3 (color3) or 4 (color4, alpha copied untouched). `in` and
// `out` may be the same array.
void applyColorTransform(const ColorTransform& transform, const float* in, float* out, int components, int count,
                         int stride = kBatchSize);

}  // namespace mxkit::eval
