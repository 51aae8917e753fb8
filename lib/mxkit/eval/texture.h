#pragma once
// Images for the texture kernels: a file (or the UDIM tiles of a tiled name) read once into float RGBA
// memory, and sampled per lane with MaterialX's address modes and filters.
//
// Loading happens in a kernel's prepare(); what it builds is read-only afterwards, so one Texture is
// sampled by every thread that runs the program. Sampling allocates nothing and takes no lock.
// docs/evaluator-textures.md describes every choice (orientation, channel expansion, filters, UDIMs).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/model/diagnostic.h"

namespace mxkit::eval {

enum class AddressMode { Constant, Clamp, Periodic, Mirror };
enum class FilterType { Closest, Linear, Cubic };

std::optional<AddressMode> parseAddressMode(std::string_view name);
std::optional<FilterType> parseFilterType(std::string_view name);

struct SamplerSettings {
    AddressMode u = AddressMode::Periodic;
    AddressMode v = AddressMode::Periodic;
    FilterType filter = FilterType::Linear;
};

// One image in memory: width x height texels of 4 floats, the file's first scanline (its top row) first.
// Files with fewer channels are expanded as MaterialX's GLSL renderer does: one channel -> (r, r, r, 1),
// two -> (r, g, 0, 1), three -> (r, g, b, 1).
struct Image {
    int width = 0;
    int height = 0;
    std::vector<float> rgba;

    const float* texel(int x, int y) const { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
};

struct ImageReadResult {
    std::optional<Image> image;
    std::string error;  // why the file could not be read, when image is empty
};

// Reads a file with OpenImageIO. An empty `layer` takes subimage 0's first channels; a named layer is the
// subimage of that name, else the channels "<layer>.*" of subimage 0 (ordered R, G, B, A / X, Y, Z, W).
ImageReadResult readImage(const std::string& path, std::string_view layer);

struct TextureOptions {
    std::string layer;
    // Convert the texels' RGB from `sourceColorspace` to `targetColorspace` once, when both are set and
    // differ (only for colour outputs: the kernels leave this empty for float and vector images).
    std::string sourceColorspace;
    std::string targetColorspace;
};

// What a texture kernel samples: nothing (no file, or it could not be read: every sample is the
// fallback), one image, or the UDIM tiles 1001..1100 of a name holding <UDIM> or <UVTILE>.
class Texture {
public:
    // Loads `filename`, as the compiler located it (semantics/file_reference.h: absolute). Problems (an
    // unreadable file, an unknown layer, no tile of a UDIM set, an unknown colour space) are warnings at
    // `where`; the texture is then empty or, for a colour space problem, unconverted.
    static Texture load(const std::string& filename, const TextureOptions& options, const SourceLocation& where,
                        Diagnostics* diagnostics);

    bool empty() const { return images_.empty(); }

    // Samples at texture coordinate (u, v), v = 0 at the bottom of the image (MaterialX's convention),
    // into out[0..3]. `fallback` (4 floats) is the value where there is no image, no tile, or (address mode
    // constant) outside the image; it may be `out`'s storage only if the caller does not need it after.
    void sample(float u, float v, const SamplerSettings& settings, const float* fallback, float* out) const;

private:
    std::vector<Image> images_;
    bool tiled_ = false;
    std::array<std::int16_t, 100> tileIndex_{};  // UDIM 1001 + i -> index into images_, or -1
};

// Samples one image at texture-space coordinates (s, t), t = 0 at the image's first scanline.
void sampleImage(const Image& image, float s, float t, const SamplerSettings& settings, const float* fallback,
                 float* out);

}  // namespace mxkit::eval
