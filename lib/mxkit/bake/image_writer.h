#pragma once
// Writing baked images through the image plugin (OpenImageIO), tile by tile as they are rendered.
//
// Formats that store tiles (OpenEXR, TIFF) get a tiled file and each tile is written as it arrives. PNG
// and JPEG store scanlines: a strip of one tile row (width x tile size texels) is assembled and written
// when complete, so memory holds one strip, not the image (OpenImageIO's PNG and JPEG writers pass
// scanlines on to libpng/libjpeg as they come).

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/bake/tile_renderer.h"
#include "mxkit/eval/colorspace.h"

namespace mxkit::bake {

enum class ImageFormat { Png, Exr, Tiff, Jpeg };
enum class BitDepth { Uint8, Uint16, Half, Float };

std::optional<ImageFormat> parseImageFormat(std::string_view name);  // png, exr, tif/tiff, jpg/jpeg
std::optional<ImageFormat> imageFormatOfPath(const std::filesystem::path& path);  // by extension
std::string_view extensionOf(ImageFormat format);                     // "png", "exr", "tif", "jpg"
std::optional<BitDepth> parseBitDepth(std::string_view name);         // 8, 16, half, float
std::string_view bitDepthName(BitDepth depth);
BitDepth defaultBitDepth(ImageFormat format);                         // 8 for png/tif/jpg, half for exr
bool formatSupports(ImageFormat format, BitDepth depth);
int bytesPerChannel(BitDepth depth);
// Integer depths store encoded colour (sRGB); half and float store linear values.
inline bool isIntegerDepth(BitDepth depth) { return depth == BitDepth::Uint8 || depth == BitDepth::Uint16; }

struct ImageSpecification {
    int width = 0, height = 0, channels = 0;
    int tileSize = kDefaultTileSize;
    ImageFormat format = ImageFormat::Png;
    BitDepth depth = BitDepth::Uint8;
    // Applied to the first three channels of every texel before writing (the working space -> sRGB for
    // integer colour images); none for data and float images.
    std::optional<eval::ColorTransform> encode;
    // Maps the first three channels from [-1, 1] to [0, 1] (0.5 v + 0.5): a normal map's encoding.
    bool encodeNormal = false;
    std::string colorspace;  // what the pixels are, for the file's metadata ("srgb_texture", "lin_rec709", "")
};

class ImageWriter {
public:
    ImageWriter();
    ~ImageWriter();
    ImageWriter(const ImageWriter&) = delete;
    ImageWriter& operator=(const ImageWriter&) = delete;

    // Prepares `file` (a temporary name; the format comes from the specification, not the name). The file
    // itself is opened with the first tile (write), which reports the errors of opening it.
    bool open(const std::filesystem::path& file, const ImageSpecification& spec, std::string& error);
    // Tiles in index order (as renderTiles delivers them). An integer-depth image refuses a value it cannot
    // hold (outside [0, 1] once encoded, or not a number) rather than clip it: false, with outOfRange().
    bool write(const Tile& tile, std::string& error);
    // write() in two steps: encode() applies the image's encoding (sRGB, a normal map's 0.5 n + 0.5) to a
    // tile in place, needs no order and may run on several threads at once, each on its own tile (a bake runs
    // it on the thread that rendered the tile: RenderRequest::finishTile); writeEncoded() takes the encoded
    // tiles in index order.
    void encode(Tile& tile) const;
    bool writeEncoded(const Tile& tile, std::string& error);
    bool outOfRange() const;
    bool close(std::string& error);

private:
    struct State;
    static bool openOutput(State& s, std::string& error);
    std::unique_ptr<State> state_;
};

}  // namespace mxkit::bake
