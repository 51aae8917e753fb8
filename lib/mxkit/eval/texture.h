#pragma once
// Images for the texture kernels: a file (or the UDIM tiles of a tiled name) opened once in OpenImageIO's
// texture cache (image/image_io.h: tiles read on demand, MIP levels made on the fly, memory bounded), and
// looked up per lane with MaterialX's address modes and filters, over the footprint of the lane when the
// points are texels of a grid.
//
// Opening happens in a kernel's prepare(); what it builds is read-only afterwards, so one Texture is
// sampled by every thread that runs the program. Sampling allocates nothing and takes no lock of mxkit's.
// docs/evaluator-textures.md describes every choice (orientation, channel expansion, filters, UDIMs).

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/eval/colorspace.h"
#include "mxkit/eval/kernel.h"
#include "mxkit/model/diagnostic.h"

namespace mxkit::image {
class TextureFile;
}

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

// How far a lane's texture coordinate is from its neighbours' in the grid the points belong to: the
// change of (u, v) one point further in x, and one further in y. Zero: a point on its own.
struct TexcoordFootprint {
    float dudx = 0.0f, dvdx = 0.0f, dudy = 0.0f, dvdy = 0.0f;
};

// The footprint of lane i from its texcoord at the unshifted point and the same one texel further in u and
// in v (the ports a kernel with KernelDefinition::differentiatedInput gets), when `geometry->footprint`
// says the points are texels of a grid; else zero.
TexcoordFootprint texcoordFootprint(const GeometryBatch* geometry, const InPort& texcoord, const InPort* shiftedU,
                                    const InPort* shiftedV, int lane);

// The geometric uv of the point being shaded: texcoord set 0, what a <texcoord> node with index 0 reads
// there; (0, 0) when the geometry has none, as <texcoord> then gives. It, not the coordinate an image is
// looked up at, picks the tile of a UDIM set (MaterialX 1.39 specification, the <UDIM> filename token), so
// that a lookup at a transformed coordinate (uv * 4, a rotation) still reads the tile the point lies in.
struct PointUv {
    float u = 0.0f, v = 0.0f;
};
PointUv pointUv(const GeometryBatch* geometry, int lane);

// A texture file that cannot be read — not found, not a local file, tokens with no value, not an image,
// truncated, no such layer, no tile of a UDIM set, an unreadable tile — is said by one diagnostic, whoever
// finds out (the compiler locating the file, a kernel opening it): a warning at the input naming the file,
// the node then giving its default. The tools tell it by its code, never by its words: mxbake makes it an
// error unless --allow-missing and lists it in its report's `missing`; mxeval prints it and evaluates on.
inline constexpr const char* kMissingTextureCode = "eval/missing-texture";

// The warning for `problem` ("image 'a.png' is not found (...)"), at `where`.
Diagnostic missingTexture(std::string problem, const SourceLocation& where);
bool isMissingTexture(const Diagnostic& d);
// What could not be read and why, without what the evaluator does instead: for a tool that does not
// evaluate the default (mxbake's error).
std::string missingTextureProblem(const Diagnostic& d);

struct TextureOptions {
    std::string layer;
    // Convert the filtered RGB from `sourceColorspace` to `targetColorspace` (as MaterialX converts an
    // image node's output), when both are set and differ (only for colour outputs: the kernels leave this
    // empty for float and vector images).
    std::string sourceColorspace;
    std::string targetColorspace;
};

// What a texture kernel samples: nothing (no file, or it could not be read: every sample is the
// fallback), one image, or the UDIM tiles 1001..1100 of a name holding <UDIM> or <UVTILE>.
class Texture {
public:
    // Opens `filename`, as the compiler located it (semantics/file_reference.h: absolute). Problems (an
    // unreadable file, an unknown layer, no tile of a UDIM set, an unknown colour space) are warnings at
    // `where`; the texture is then empty or, for a colour space problem, unconverted.
    static Texture load(const std::string& filename, const TextureOptions& options, const SourceLocation& where,
                        Diagnostics* diagnostics);

    bool empty() const { return files_.empty(); }

    // Samples at texture coordinate (u, v), v = 0 at the bottom of the image (MaterialX's convention),
    // over `footprint`, into out[0..3]. Of a UDIM set, the tile is the one `point` lies in (1001 +
    // floor(u) + 10 floor(v) of the point's uv), and (u, v) is taken relative to that tile's corner
    // before the address modes apply. `fallback` (4 floats) is the value where there is no image, no
    // tile, or (address mode constant) outside the image; it may be `out`'s storage only if the caller
    // does not need it after.
    void sample(PointUv point, float u, float v, const TexcoordFootprint& footprint, const SamplerSettings& settings,
                const float* fallback, float* out) const;

private:
    std::vector<std::shared_ptr<const image::TextureFile>> files_;
    bool tiled_ = false;
    std::array<std::int16_t, 100> tileIndex_{};  // UDIM 1001 + i -> index into files_, or -1
    std::optional<ColorTransform> transform_;
};

}  // namespace mxkit::eval
