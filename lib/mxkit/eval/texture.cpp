#include "mxkit/eval/texture.h"

#include <algorithm>
#include <cmath>

#include "mxkit/eval/colorspace.h"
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

ImageReadResult readImage(const std::string& path, std::string_view layer) {
    ImageReadResult result;
    image::ReadResult read = image::readImage(path, std::string(layer));
    if (!read.image) {
        result.error = read.error;
        return result;
    }
    const image::Image& file = *read.image;
    Image image;
    image.width = file.width;
    image.height = file.height;
    image.rgba.resize(static_cast<std::size_t>(file.width) * file.height * 4);
    const std::size_t texels = static_cast<std::size_t>(file.width) * file.height;
    const int n = std::min(file.channels, 4);
    for (std::size_t t = 0; t < texels; ++t) {
        const float* src = file.pixels.data() + t * static_cast<std::size_t>(file.channels);
        float* dst = image.rgba.data() + t * 4;
        if (n == 1) {
            dst[0] = dst[1] = dst[2] = src[0];
            dst[3] = 1.0f;
        } else {
            for (int i = 0; i < 4; ++i) dst[i] = i < n ? src[i] : (i == 3 ? 1.0f : 0.0f);
        }
    }
    result.image = std::move(image);
    return result;
}

namespace {

void warn(Diagnostics* diagnostics, const SourceLocation& where, std::string message) {
    if (diagnostics) diagnostics->push_back(Diagnostic{Severity::Warning, "eval/image", std::move(message), where, {}});
}

void convertImage(Image& image, const ColorTransform& transform) {
    // One texel at a time: its four components are 1 float apart, which is applyColorTransform's stride.
    const std::size_t texels = static_cast<std::size_t>(image.width) * image.height;
    for (std::size_t t = 0; t < texels; ++t) {
        float* px = image.rgba.data() + t * 4;
        applyColorTransform(transform, px, px, 4, 1, 1);
    }
}

}  // namespace

Texture Texture::load(const std::string& filename, const TextureOptions& options, const SourceLocation& where,
                      Diagnostics* diagnostics) {
    Texture texture;
    texture.tileIndex_.fill(-1);
    if (filename.empty()) return texture;  // no file asked for: the default, silently

    std::optional<ColorTransform> transform;
    if (!options.sourceColorspace.empty() && !options.targetColorspace.empty() &&
        options.sourceColorspace != options.targetColorspace) {
        ColorTransformResult found = colorTransform(options.sourceColorspace, options.targetColorspace);
        if (!found)
            warn(diagnostics, where, "image '" + filename + "' is not colour-converted: " + found.error);
        else if (!found.transform->isIdentity)
            transform = *found.transform;
    }

    auto add = [&](Image image) {
        if (transform) convertImage(image, *transform);
        texture.images_.push_back(std::move(image));
    };

    if (!isTilePattern(filename)) {
        ImageReadResult read = readImage(filename, options.layer);
        if (!read.image) {
            warn(diagnostics, where, "cannot read image '" + filename + "': " + read.error + "; using the default value");
            return texture;
        }
        add(std::move(*read.image));
        return texture;
    }

    // A UDIM set: the tiles that exist, as every tool sees them (resolve/filename.h).
    texture.tiled_ = true;
    std::vector<std::string> failures;
    for (const FileTile& tile : existingTiles(filename)) {
        ImageReadResult read = readImage(tile.file.string(), options.layer);
        if (!read.image) {
            failures.push_back("cannot read image '" + tile.file.string() + "': " + read.error);
            continue;
        }
        texture.tileIndex_[static_cast<std::size_t>(tile.udim - 1001)] = static_cast<std::int16_t>(texture.images_.size());
        add(std::move(*read.image));
    }
    for (const std::string& f : failures) warn(diagnostics, where, f + "; its tile gets the default value");
    if (texture.images_.empty() && failures.empty())
        warn(diagnostics, where, "no tile of image '" + filename + "' (1001 to 1100) exists; using the default value");
    return texture;
}

namespace {

// The texel index `i` of an axis of `n` texels after the address mode; false when it lies outside the
// image in constant mode (the fallback colour then stands in for the texel, like OpenGL's border colour).
inline bool addressTexel(int i, int n, AddressMode mode, int& out) {
    switch (mode) {
        case AddressMode::Constant:
            if (i < 0 || i >= n) return false;
            out = i;
            return true;
        case AddressMode::Clamp:
            out = std::clamp(i, 0, n - 1);
            return true;
        case AddressMode::Periodic:
            out = ((i % n) + n) % n;
            return true;
        case AddressMode::Mirror: {
            const int period = 2 * n;
            int p = ((i % period) + period) % period;
            out = p < n ? p : period - 1 - p;
            return true;
        }
    }
    return false;
}

// Brings a coordinate into a range where texel indices fit an int, without changing what is sampled:
// periodic by whole periods, mirror by pairs of periods, clamp and constant into [-1, 2].
inline float reduceCoordinate(float x, AddressMode mode) {
    switch (mode) {
        case AddressMode::Periodic: return x - std::floor(x);
        case AddressMode::Mirror: return x - 2.0f * std::floor(x * 0.5f);
        default: return std::clamp(x, -1.0f, 2.0f);
    }
}

inline void accumulate(const Image& image, int x, int y, const SamplerSettings& settings, const float* fallback,
                       float weight, float* sum) {
    int ix, iy;
    const float* c = fallback;
    if (addressTexel(x, image.width, settings.u, ix) && addressTexel(y, image.height, settings.v, iy))
        c = image.texel(ix, iy);
    for (int k = 0; k < 4; ++k) sum[k] += weight * c[k];
}

// Uniform cubic B-spline weights at fraction f (OpenImageIO's bicubic texture filter uses the same).
inline void bsplineWeights(float f, float* w) {
    const float f2 = f * f, f3 = f2 * f;
    const float g = 1.0f - f;
    w[0] = g * g * g / 6.0f;
    w[1] = (3.0f * f3 - 6.0f * f2 + 4.0f) / 6.0f;
    w[2] = (-3.0f * f3 + 3.0f * f2 + 3.0f * f + 1.0f) / 6.0f;
    w[3] = f3 / 6.0f;
}

}  // namespace

void sampleImage(const Image& image, float s, float t, const SamplerSettings& settings, const float* fallback,
                 float* out) {
    if (!std::isfinite(s) || !std::isfinite(t)) {
        for (int k = 0; k < 4; ++k) out[k] = fallback[k];
        return;
    }
    s = reduceCoordinate(s, settings.u);
    t = reduceCoordinate(t, settings.v);
    const float x = s * static_cast<float>(image.width);
    const float y = t * static_cast<float>(image.height);
    float sum[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    switch (settings.filter) {
        case FilterType::Closest: {
            accumulate(image, static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y)), settings, fallback, 1.0f, sum);
            break;
        }
        case FilterType::Linear: {
            const float fx = x - 0.5f, fy = y - 0.5f;
            const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
            const float ax = fx - static_cast<float>(x0), ay = fy - static_cast<float>(y0);
            accumulate(image, x0, y0, settings, fallback, (1.0f - ax) * (1.0f - ay), sum);
            accumulate(image, x0 + 1, y0, settings, fallback, ax * (1.0f - ay), sum);
            accumulate(image, x0, y0 + 1, settings, fallback, (1.0f - ax) * ay, sum);
            accumulate(image, x0 + 1, y0 + 1, settings, fallback, ax * ay, sum);
            break;
        }
        case FilterType::Cubic: {
            const float fx = x - 0.5f, fy = y - 0.5f;
            const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
            float wx[4], wy[4];
            bsplineWeights(fx - static_cast<float>(x0), wx);
            bsplineWeights(fy - static_cast<float>(y0), wy);
            for (int j = 0; j < 4; ++j)
                for (int i = 0; i < 4; ++i)
                    accumulate(image, x0 - 1 + i, y0 - 1 + j, settings, fallback, wx[i] * wy[j], sum);
            break;
        }
    }
    for (int k = 0; k < 4; ++k) out[k] = sum[k];
}

void Texture::sample(float u, float v, const SamplerSettings& settings, const float* fallback, float* out) const {
    if (images_.empty() || !std::isfinite(u) || !std::isfinite(v)) {
        for (int k = 0; k < 4; ++k) out[k] = fallback[k];
        return;
    }
    if (!tiled_) {
        sampleImage(images_.front(), u, 1.0f - v, settings, fallback, out);
        return;
    }
    const float fu = std::floor(u), fv = std::floor(v);
    if (fu < 0.0f || fu > 9.0f || fv < 0.0f || fv > 9.0f) {
        for (int k = 0; k < 4; ++k) out[k] = fallback[k];
        return;
    }
    const int index = tileIndex_[static_cast<std::size_t>(static_cast<int>(fu) + 10 * static_cast<int>(fv))];
    if (index < 0) {
        for (int k = 0; k < 4; ++k) out[k] = fallback[k];
        return;
    }
    sampleImage(images_[static_cast<std::size_t>(index)], u - fu, 1.0f - (v - fv), settings, fallback, out);
}

}  // namespace mxkit::eval
