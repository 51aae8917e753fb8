#include "mxkit/eval/texture.h"

#include <algorithm>
#include <cmath>

#include "mxkit/image/image_io.h"
#include "mxkit/resolve/filename.h"

namespace mxkit::eval {

std::optional<AddressMode> parseAddressMode(std::string_view name) {
    if (name == "constant") return AddressMode::Constant;
    if (name == "clamp") return AddressMode::Clamp;
    if (name == "periodic") return AddressMode::Periodic;
    if (name == "mirror") return AddressMode::Mirror;
    return std::nullopt;
}

std::optional<FilterType> parseFilterType(std::string_view name) {
    if (name == "closest") return FilterType::Closest;
    if (name == "linear") return FilterType::Linear;
    if (name == "cubic") return FilterType::Cubic;
    return std::nullopt;
}

TexcoordFootprint texcoordFootprint(const GeometryBatch* geometry, const InPort& texcoord, const InPort* shiftedU,
                                    const InPort* shiftedV, int lane) {
    if (!geometry || !geometry->footprint || !shiftedU || !shiftedV || !shiftedU->data || !shiftedV->data) return {};
    const float u = texcoord.at(0, lane), v = texcoord.at(1, lane);
    return {shiftedU->at(0, lane) - u, shiftedU->at(1, lane) - v, shiftedV->at(0, lane) - u, shiftedV->at(1, lane) - v};
}

PointUv pointUv(const GeometryBatch* geometry, int lane) {
    if (!geometry || !geometry->texcoord) return {};
    return {geometry->texcoord[lane], geometry->texcoord[kBatchSize + lane]};
}

namespace {
constexpr std::string_view kUsingTheDefault = "; using the default value";
}  // namespace

Diagnostic missingTexture(std::string problem, const SourceLocation& where) {
    return Diagnostic{Severity::Warning, kMissingTextureCode, std::move(problem) + std::string(kUsingTheDefault), where, {}};
}

bool isMissingTexture(const Diagnostic& d) { return d.code == kMissingTextureCode; }

std::string missingTextureProblem(const Diagnostic& d) {
    std::string_view message = d.message;
    if (message.size() >= kUsingTheDefault.size() &&
        message.substr(message.size() - kUsingTheDefault.size()) == kUsingTheDefault)
        message.remove_suffix(kUsingTheDefault.size());
    return std::string(message);
}

namespace {

void missing(Diagnostics* diagnostics, const SourceLocation& where, std::string problem) {
    if (diagnostics) diagnostics->push_back(missingTexture(std::move(problem), where));
}

void warn(Diagnostics* diagnostics, const SourceLocation& where, std::string message) {
    if (diagnostics) diagnostics->push_back(Diagnostic{Severity::Warning, "eval/image", std::move(message), where, {}});
}

image::Wrap wrapOf(AddressMode mode) {
    switch (mode) {
        case AddressMode::Constant: return image::Wrap::Black;  // the default is blended in by coverage()
        case AddressMode::Clamp: return image::Wrap::Clamp;
        case AddressMode::Periodic: return image::Wrap::Periodic;
        case AddressMode::Mirror: return image::Wrap::Mirror;
    }
    return image::Wrap::Periodic;
}

image::Interpolation interpolationOf(FilterType filter) {
    switch (filter) {
        case FilterType::Closest: return image::Interpolation::Closest;
        case FilterType::Linear: return image::Interpolation::Linear;
        case FilterType::Cubic: return image::Interpolation::Cubic;
    }
    return image::Interpolation::Linear;
}

// Brings a coordinate into a range where the texture system's texel arithmetic stays exact, without
// changing what is sampled: periodic by whole periods, mirror by pairs of periods, clamp and constant
// into [-1, 2].
inline float reduceCoordinate(float x, AddressMode mode) {
    switch (mode) {
        case AddressMode::Periodic: return x - std::floor(x);
        case AddressMode::Mirror: return x - 2.0f * std::floor(x * 0.5f);
        default: return std::clamp(x, -1.0f, 2.0f);
    }
}

// The integral of the quadratic B-spline (centred, support [-1.5, 1.5]) from -infinity to y.
inline float quadraticBsplineIntegral(float y) {
    if (y <= -1.5f) return 0.0f;
    if (y >= 1.5f) return 1.0f;
    if (y > 0.0f) return 1.0f - quadraticBsplineIntegral(-y);
    if (y <= -0.5f) {
        const float a = y + 1.5f;
        return a * a * a / 6.0f;
    }
    return 1.0f / 6.0f + 0.75f * (y + 0.5f) - (y * y * y + 0.125f) / 3.0f;
}

// How much of one axis's filter falls inside the image, for constant mode: the texture system samples
// with black outside, and the default fills what the filter took from outside, as OpenGL's border colour
// does. `x` is the position in texels (0 at the image's edge, n at the other), `width` the footprint in
// texels (0: a point). For a point the weights are exactly the filter's: closest takes one texel,
// bilinear a tent whose in-image weights sum to a one-texel box's overlap, the B-spline its quadratic
// integral. A footprint (MIP levels, anisotropy) is taken as a box of its width: an approximation at the
// edge only.
inline float coverage(float x, float n, float width, FilterType filter) {
    if (width > 1.0f) {
        const float lo = x - 0.5f * width, hi = x + 0.5f * width;
        return std::max(0.0f, std::min(hi, n) - std::max(lo, 0.0f)) / width;
    }
    switch (filter) {
        case FilterType::Closest: return x >= 0.0f && x < n ? 1.0f : 0.0f;
        case FilterType::Linear: return std::max(0.0f, std::min(x + 0.5f, n) - std::max(x - 0.5f, 0.0f));
        case FilterType::Cubic: return quadraticBsplineIntegral(x) - quadraticBsplineIntegral(x - n);
    }
    return 1.0f;
}

// Samples one file at texture-space (s, t), t = 0 at its first scanline, and expands its channels to RGBA
// as MaterialX's GLSL renderer does: one channel -> (r, r, r, 1), two -> (r, g, 0, 1), three -> (r, g, b, 1).
// The filtered colour is then converted (`transform`, as MaterialX converts an image node's output) and,
// in constant mode, blended with the default, which is a value in the working space already.
void sampleFile(const image::TextureFile& file, float s, float t, const TexcoordFootprint& fp,
                const SamplerSettings& settings, const ColorTransform* transform, const float* fallback, float* out) {
    s = reduceCoordinate(s, settings.u);
    t = reduceCoordinate(t, settings.v);
    // Texture space runs down the image, texcoords up it: t's derivatives change sign.
    const image::Footprint at{s, t, fp.dudx, -fp.dvdx, fp.dudy, -fp.dvdy};
    const image::Lookup lookup{wrapOf(settings.u), wrapOf(settings.v), interpolationOf(settings.filter)};
    float texels[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    if (!file.sample(lookup, at, texels)) {
        for (int k = 0; k < 4; ++k) out[k] = fallback[k];
        return;
    }
    float inside = 1.0f;
    if (settings.u == AddressMode::Constant) {
        const float w = static_cast<float>(file.width);
        inside *= coverage(s * w, w, (std::fabs(at.dsdx) + std::fabs(at.dsdy)) * w, settings.filter);
    }
    if (settings.v == AddressMode::Constant) {
        const float h = static_cast<float>(file.height);
        inside *= coverage(t * h, h, (std::fabs(at.dtdx) + std::fabs(at.dtdy)) * h, settings.filter);
    }
    // A channel the file does not have is 0 (alpha 1) inside the image: with black outside, that is the
    // coverage for alpha.
    const int n = file.channels;
    if (n == 1) {
        out[0] = out[1] = out[2] = texels[0];
    } else {
        for (int k = 0; k < 3; ++k) out[k] = k < n ? texels[k] : 0.0f;
    }
    out[3] = n == 4 ? texels[3] : inside;
    if (transform) applyColorTransform(*transform, out, out, 3, 1, 1);
    if (inside < 1.0f)
        for (int k = 0; k < 4; ++k) out[k] += (1.0f - inside) * fallback[k];
}

}  // namespace

Texture Texture::load(const std::string& filename, const TextureOptions& options, const SourceLocation& where,
                      Diagnostics* diagnostics) {
    Texture texture;
    texture.tileIndex_.fill(-1);
    if (filename.empty()) return texture;  // no file asked for: the default, silently

    if (!options.sourceColorspace.empty() && !options.targetColorspace.empty() &&
        options.sourceColorspace != options.targetColorspace) {
        ColorTransformResult found = colorTransform(options.sourceColorspace, options.targetColorspace);
        if (!found)
            warn(diagnostics, where, "image '" + filename + "' is not colour-converted: " + found.error);
        else if (!found.transform->isIdentity)
            texture.transform_ = *found.transform;
    }

    if (!isTilePattern(filename)) {
        image::TextureOpenResult opened = image::openTexture(filename, options.layer);
        if (!opened.file) {
            missing(diagnostics, where, "cannot read image '" + filename + "': " + opened.error);
            return texture;
        }
        texture.files_.push_back(std::move(opened.file));
        return texture;
    }

    // A UDIM set: the tiles that exist, as every tool sees them (resolve/filename.h).
    texture.tiled_ = true;
    std::vector<std::string> failures;
    for (const FileTile& tile : existingTiles(filename)) {
        image::TextureOpenResult opened = image::openTexture(tile.file, options.layer);
        if (!opened.file) {
            failures.push_back("cannot read image '" + tile.file.string() + "': " + opened.error);
            continue;
        }
        texture.tileIndex_[static_cast<std::size_t>(tile.udim - 1001)] = static_cast<std::int16_t>(texture.files_.size());
        texture.files_.push_back(std::move(opened.file));
    }
    for (std::string& f : failures) missing(diagnostics, where, std::move(f) + " (a tile of '" + filename + "')");
    if (texture.files_.empty() && failures.empty())
        missing(diagnostics, where, "no tile of image '" + filename + "' (1001 to 1100) exists");
    return texture;
}

void Texture::sample(PointUv point, float u, float v, const TexcoordFootprint& footprint,
                     const SamplerSettings& settings, const float* fallback, float* out) const {
    if (files_.empty() || !std::isfinite(u) || !std::isfinite(v)) {
        for (int k = 0; k < 4; ++k) out[k] = fallback[k];
        return;
    }
    if (!tiled_) {
        sampleFile(*files_.front(), u, 1.0f - v, footprint, settings, transform_ ? &*transform_ : nullptr, fallback, out);
        return;
    }
    const float fu = std::floor(point.u), fv = std::floor(point.v);
    if (!(fu >= 0.0f && fu <= 9.0f && fv >= 0.0f && fv <= 9.0f)) {  // also a point uv that is not a number
        for (int k = 0; k < 4; ++k) out[k] = fallback[k];
        return;
    }
    const int index = tileIndex_[static_cast<std::size_t>(static_cast<int>(fu) + 10 * static_cast<int>(fv))];
    if (index < 0) {
        for (int k = 0; k < 4; ++k) out[k] = fallback[k];
        return;
    }
    sampleFile(*files_[static_cast<std::size_t>(index)], u - fu, 1.0f - (v - fv), footprint, settings,
               transform_ ? &*transform_ : nullptr, fallback, out);
}

}  // namespace mxkit::eval
