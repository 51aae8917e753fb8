#include "mxkit/bake/image_writer.h"

#include "mxkit/image/image_io.h"


#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>

namespace mxkit::bake {

namespace {
std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}
}  // namespace

std::optional<ImageFormat> parseImageFormat(std::string_view name) {
    std::string n = lower(name);
    if (n == "png") return ImageFormat::Png;
    if (n == "exr") return ImageFormat::Exr;
    if (n == "tif" || n == "tiff") return ImageFormat::Tiff;
    if (n == "jpg" || n == "jpeg") return ImageFormat::Jpeg;
    return std::nullopt;
}

std::optional<ImageFormat> imageFormatOfPath(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    if (ext.empty()) return std::nullopt;
    return parseImageFormat(std::string_view(ext).substr(1));
}

std::string_view extensionOf(ImageFormat format) {
    switch (format) {
    case ImageFormat::Png: return "png";
    case ImageFormat::Exr: return "exr";
    case ImageFormat::Tiff: return "tif";
    case ImageFormat::Jpeg: return "jpg";
    }
    return "png";
}

std::optional<BitDepth> parseBitDepth(std::string_view name) {
    std::string n = lower(name);
    if (n == "8") return BitDepth::Uint8;
    if (n == "16") return BitDepth::Uint16;
    if (n == "half") return BitDepth::Half;
    if (n == "float" || n == "32") return BitDepth::Float;
    return std::nullopt;
}

std::string_view bitDepthName(BitDepth depth) {
    switch (depth) {
    case BitDepth::Uint8: return "8";
    case BitDepth::Uint16: return "16";
    case BitDepth::Half: return "half";
    case BitDepth::Float: return "float";
    }
    return "8";
}

BitDepth defaultBitDepth(ImageFormat format) { return format == ImageFormat::Exr ? BitDepth::Half : BitDepth::Uint8; }

bool formatSupports(ImageFormat format, BitDepth depth) {
    switch (format) {
    case ImageFormat::Png: return depth == BitDepth::Uint8 || depth == BitDepth::Uint16;
    case ImageFormat::Jpeg: return depth == BitDepth::Uint8;
    case ImageFormat::Exr: return depth == BitDepth::Half || depth == BitDepth::Float;
    case ImageFormat::Tiff: return true;
    }
    return false;
}

int bytesPerChannel(BitDepth depth) {
    switch (depth) {
    case BitDepth::Uint8: return 1;
    case BitDepth::Uint16: return 2;
    case BitDepth::Half: return 2;
    case BitDepth::Float: return 4;
    }
    return 4;
}

namespace {
const char* oiioFormatName(ImageFormat format) {
    switch (format) {
    case ImageFormat::Png: return "png";
    case ImageFormat::Exr: return "openexr";
    case ImageFormat::Tiff: return "tiff";
    case ImageFormat::Jpeg: return "jpeg";
    }
    return "png";
}
image::PixelDepth pixelDepth(BitDepth depth) {
    switch (depth) {
    case BitDepth::Uint8: return image::PixelDepth::UInt8;
    case BitDepth::Uint16: return image::PixelDepth::UInt16;
    case BitDepth::Half: return image::PixelDepth::Half;
    case BitDepth::Float: return image::PixelDepth::Float;
    }
    return image::PixelDepth::Float;
}
}  // namespace

struct ImageWriter::State {
    std::unique_ptr<image::ImageWriter> output;
    ImageSpecification spec;
    bool tiled = false;
    // Scanline formats: one row of tiles, as integer codes (bytes) for integer depths, else as floats.
    std::vector<float> strip;
    std::vector<std::uint8_t> stripCodes;
    int stripRow = -1;
    bool outOfRange = false;
    std::filesystem::path file;
    image::WriteSpec out;
    bool started = false;  // the layout (tiled or strips) chosen
};

namespace {
// The first texel (x, y, channel) inside `tile` whose value an integer depth with `levels` code values
// cannot hold: one that would round outside [0, levels - 1], or NaN.
std::optional<std::array<int, 3>> unrepresentable(const Tile& tile, const std::vector<float>& texels, int tileSize,
                                                  double levels) {
    const double half = 0.5 / (levels - 1.0);
    for (int y = 0; y < tile.height; ++y)
        for (int x = 0; x < tile.width; ++x)
            for (int c = 0; c < tile.components; ++c) {
                const float v = texels[(static_cast<std::size_t>(y) * tileSize + x) * tile.components + c];
                if (!(v >= -half && v < 1.0 + half)) return std::array<int, 3>{tile.x + x, tile.y + y, c};
            }
    return std::nullopt;
}
}  // namespace

ImageWriter::ImageWriter() : state_(std::make_unique<State>()) {}
// An output never closed is abandoned by the image plugin, which removes what it had written.
ImageWriter::~ImageWriter() = default;

bool ImageWriter::open(const std::filesystem::path& file, const ImageSpecification& spec, std::string& error) {
    State& s = *state_;
    s.spec = spec;
    image::WriteSpec out;
    out.width = spec.width;
    out.height = spec.height;
    out.channels = spec.channels;
    out.depth = pixelDepth(spec.depth);
    out.format = oiioFormatName(spec.format);
    if (!spec.colorspace.empty()) out.colorspace = spec.colorspace == "srgb_texture" ? "sRGB" : spec.colorspace;
    out.attributes.emplace_back("Software", "mxbake");
    if (spec.format == ImageFormat::Jpeg) out.attributes.emplace_back("Compression", "jpeg:95");
    if (spec.format == ImageFormat::Png) {
        // zlib's level 4 and every row filtered by its difference to the row above ("Up"): on baked
        // 1024x1024 images a third of the CPU time of OpenImageIO's default (level 6, a filter chosen per
        // row), which was as long as the whole render of a fractal-noise marble, for files 3% smaller
        // (marble) to 30% larger (a painted ramp). docs/mxbake.md has the figures.
        out.attributes.emplace_back("png:compressionLevel", "4");
        out.attributes.emplace_back("png:filter", "32");
    }
    s.file = file;
    s.out = std::move(out);
    // What the image plugin would refuse whatever the pixels, refused before any is rendered.
    error = image::checkImageSize(spec.width, spec.height, spec.channels);
    return error.empty();
}

// The file is opened with the first tile: what needs the image plugin then waits for a tile, so that the
// rendering starts while the plugin loads (image::BackgroundLoad); and an integer-depth file is opened
// only once that tile is known to be representable (a file opened and abandoned before any pixel makes
// libpng complain on stderr about an image with no data).
bool ImageWriter::openOutput(State& s, std::string& error) {
    if (s.output) return true;
    std::string why;
    s.output = image::openImageWriter(s.file, s.out, why);
    if (!s.output) error = "cannot open '" + s.file.string() + "' for writing: " + why;
    return s.output != nullptr;
}

namespace {
double levelsOf(BitDepth depth) { return depth == BitDepth::Uint8 ? 256.0 : 65536.0; }
}  // namespace

void ImageWriter::encode(Tile& tile) const {
    const State& s = *state_;
    const int ts = s.spec.tileSize, ch = s.spec.channels;
    std::vector<float>& texels = tile.texels;
    if (s.spec.encode && ch >= 3) {
        // The transform works on component-major arrays: de-interleave the tile's colour channels.
        const std::size_t n = static_cast<std::size_t>(ts) * ts;
        std::vector<float> planar(3 * n);
        for (std::size_t t = 0; t < n; ++t)
            for (int c = 0; c < 3; ++c) planar[c * n + t] = texels[t * ch + c];
        eval::applyColorTransform(*s.spec.encode, planar.data(), planar.data(), 3, static_cast<int>(n), static_cast<int>(n));
        for (std::size_t t = 0; t < n; ++t)
            for (int c = 0; c < 3; ++c) texels[t * ch + c] = planar[c * n + t];
    }
    if (s.spec.encodeNormal)
        for (std::size_t t = 0; t < texels.size(); t += static_cast<std::size_t>(ch))
            for (int c = 0; c < std::min(ch, 3); ++c) texels[t + c] = 0.5f * texels[t + c] + 0.5f;
    // The file's integer codes, made here rather than by the thread writing the file; none for a tile
    // holding a value they cannot store (writeEncoded then says which).
    tile.codes.clear();
    if (isIntegerDepth(s.spec.depth) && !unrepresentable(tile, texels, ts, levelsOf(s.spec.depth))) {
        tile.codes.resize(texels.size() * static_cast<std::size_t>(bytesPerChannel(s.spec.depth)));
        image::quantize(texels.data(), texels.size(), pixelDepth(s.spec.depth), tile.codes.data());
    }
}

bool ImageWriter::write(const Tile& tile, std::string& error) {
    Tile encoded = tile;
    encode(encoded);
    return writeEncoded(encoded, error);
}

bool ImageWriter::writeEncoded(const Tile& tile, std::string& error) {
    State& s = *state_;
    const int ts = s.spec.tileSize, ch = s.spec.channels;
    const bool integer = isIntegerDepth(s.spec.depth);
    const std::size_t valueBytes = static_cast<std::size_t>(bytesPerChannel(s.spec.depth));
    if (!s.started) {
        s.tiled = image::supportsTiles(s.out.format);
        if (s.tiled) s.out.tileSize = ts;
        else if (integer) s.stripCodes.assign(static_cast<std::size_t>(s.spec.width) * ts * ch * valueBytes, 0);
        else s.strip.assign(static_cast<std::size_t>(s.spec.width) * ts * ch, 0.0f);
        s.started = true;
    }
    const std::vector<float>& texels = tile.texels;
    if (integer && tile.codes.empty()) {
        if (auto at = unrepresentable(tile, texels, ts, levelsOf(s.spec.depth))) {
            const float v = texels[(static_cast<std::size_t>((*at)[1] - tile.y) * ts + ((*at)[0] - tile.x)) * ch + (*at)[2]];
            error = fmt::format("texel ({}, {}) channel {} is {}{}, which {}-bit pixels cannot hold (they store [0, 1]); "
                                "bake to --depth half or float (exr, tif), or remap the value in the graph",
                                (*at)[0], (*at)[1], (*at)[2], v, s.spec.encode || s.spec.encodeNormal ? " once encoded" : "",
                                bitDepthName(s.spec.depth));
            s.outOfRange = true;
            return false;
        }
        error = "a tile reached the image writer without its encoding (ImageWriter::encode)";
        return false;
    }
    if (!openOutput(s, error)) return false;
    if (s.tiled) {
        if (!(integer ? s.output->writeTileCodes(tile.x, tile.y, tile.codes.data())
                      : s.output->writeTile(tile.x, tile.y, texels.data()))) {
            error = "cannot write a tile: " + s.output->error();
            return false;
        }
        return true;
    }
    const int row = tile.y / ts;
    if (row != s.stripRow) {
        std::fill(s.strip.begin(), s.strip.end(), 0.0f);
        std::fill(s.stripCodes.begin(), s.stripCodes.end(), std::uint8_t(0));
        s.stripRow = row;
    }
    // One row of the tile at a time into the strip, as bytes of either kind.
    const auto* from = integer ? tile.codes.data() : reinterpret_cast<const std::uint8_t*>(texels.data());
    auto* to = integer ? s.stripCodes.data() : reinterpret_cast<std::uint8_t*>(s.strip.data());
    const std::size_t texelBytes = static_cast<std::size_t>(ch) * (integer ? valueBytes : sizeof(float));
    for (int y = 0; y < tile.height; ++y)
        std::copy_n(from + static_cast<std::size_t>(y) * ts * texelBytes, static_cast<std::size_t>(tile.width) * texelBytes,
                    to + (static_cast<std::size_t>(y) * s.spec.width + tile.x) * texelBytes);
    if (tile.x + tile.width >= s.spec.width) {
        if (!(integer ? s.output->writeCodes(tile.y, tile.height, s.stripCodes.data())
                      : s.output->writeRows(tile.y, tile.height, s.strip.data()))) {
            error = "cannot write scanlines: " + s.output->error();
            return false;
        }
    }
    return true;
}

bool ImageWriter::outOfRange() const { return state_->outOfRange; }

bool ImageWriter::close(std::string& error) {
    State& s = *state_;
    if (!s.output) return false;
    bool ok = s.output->close();
    if (!ok) error = "cannot finish the image: " + s.output->error();
    s.output.reset();
    return ok;
}

}  // namespace mxkit::bake
