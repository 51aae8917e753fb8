#pragma once
// Reading and writing image files.
//
// The work is done by OpenImageIO, in a plugin (libmxkit_oiio.so) that libmxkit loads on first use rather
// than links: Debian's OpenImageIO pulls in some 260 shared libraries (OpenCV, GDAL, FFmpeg, OpenVDB...)
// and costs most of a second to start, which every mxlint or mxeval run would otherwise pay before doing
// anything. Only the processes that really read or write an image load it.
//
// PNG files are written by a second plugin (libmxkit_png.so) that links libpng alone: OpenImageIO's
// format readers and writers are all inside libOpenImageIO.so, so even a PNG written through it costs the
// whole load (~0.2 s of CPU binding its libraries), as long as the whole render of a 1024x1024 material;
// libpng (which OpenImageIO's own PNG writer calls) loads in well under a millisecond. A bake that writes
// PNG and reads no texture never loads OpenImageIO.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <vector>

namespace mxkit::image {

// Loads the plugin on a thread of its own, so that the dynamic loader's work (binding OpenImageIO's
// libraries: ~0.2 s of CPU on the build machines) overlaps the caller's instead of delaying its first image;
// every function below waits for the load to finish. The object waits for a load under way when it goes:
// a process must not exit while the plugin's libraries are being initialised, since exit would destroy their
// static objects under the initialisation; an exit handler is too late for that, as those libraries register
// theirs after any of ours, and they run first. So keep the object until the work it overlaps is done (a
// local of main, of bake()).
class BackgroundLoad {
public:
    BackgroundLoad() = default;
    ~BackgroundLoad();
    BackgroundLoad(const BackgroundLoad&) = delete;
    BackgroundLoad& operator=(const BackgroundLoad&) = delete;
    // Starts the load, once per process: later calls, on this object or another, do nothing.
    void start();
};

// The largest image mxkit reads or writes, checked before any pixel memory is taken (a file's header can
// claim any size): 16384 x 16384 texels, no side over 65536, and at most 4 Gi floats of pixel data.
inline constexpr std::int64_t kMaxImageTexels = std::int64_t(16384) * 16384;
inline constexpr std::int64_t kMaxImageSide = 65536;
inline constexpr std::int64_t kMaxImageValues = std::int64_t(1) << 30;
// Empty when an image of that size is within the limits, else the message saying which one it breaks.
std::string checkImageSize(std::int64_t width, std::int64_t height, std::int64_t channels);

// Pixels as floats, row-major, the top scanline first, channels interleaved.
struct Image {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<float> pixels;
    std::string colorspace;  // what the file says about itself (OIIO's oiio:ColorSpace), may be empty
    int bitsPerChannel = 0;  // of the file: 8, 16, 32 (float), 16 for half

    float at(int x, int y, int c) const {
        return pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                          static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)];
    }
};

struct ReadResult {
    std::optional<Image> image;
    std::string error;  // why not, when there is no image
};

// Reads the whole image: its first four channels, or those of the named layer when `layer` is not empty
// (a subimage of that name, else the channels "layer.R", "layer.G", ... in R, G, B, A order).
ReadResult readImage(const std::filesystem::path& path, const std::string& layer = {});

enum class PixelDepth { UInt8, UInt16, Half, Float };

struct WriteSpec {
    int width = 0;
    int height = 0;
    int channels = 0;
    PixelDepth depth = PixelDepth::UInt8;
    std::string colorspace;  // tagged into the file's metadata when the format keeps it
    int tileSize = 0;        // > 0: a tiled file (EXR, TIFF) written tile by tile
    std::vector<std::string> channelNames;  // optional ("R", "G", "B", or "diffuse.R", ...)
    std::string format;  // "png", "openexr", "tiff", "jpeg", ...; empty: from the path's extension
    std::vector<std::pair<std::string, std::string>> attributes;  // metadata ("Software", "Compression")
};

// A value as an integer depth's code: v (max) rounded to the nearest integer, halves up, clamped to
// [0, max], max = 255 for UInt8 and 65535 for UInt16 (what OpenImageIO's conversion from float gives).
// Writes `count` codes (bytes, or native-order uint16) to `codes`; `depth` must be an integer depth.
void quantize(const float* values, std::size_t count, PixelDepth depth, void* codes);

// Writes an image piece by piece: scanline bands, or tiles for a tiled spec. The file appears under its
// final name only when close() succeeds: it is written beside it under a temporary name and renamed.
class ImageWriter {
public:
    virtual ~ImageWriter() = default;
    // Rows [y, y + rows) of the whole width, `channels` floats per pixel, top row first; an integer depth
    // stores them as quantize() does.
    virtual bool writeRows(int y, int rows, const float* pixels) = 0;
    // The same for an integer-depth spec, the values already its codes (quantize): bytes for UInt8,
    // native-order uint16 for UInt16.
    virtual bool writeCodes(int y, int rows, const void* codes) = 0;
    // One tile whose top-left texel is (x, y); pixels are tileSize x tileSize (clipped at the edges).
    virtual bool writeTile(int x, int y, const float* pixels) = 0;
    // The same for an integer-depth spec, as codes (see writeCodes).
    virtual bool writeTileCodes(int x, int y, const void* codes) = 0;
    // Finishes the file and renames it into place; false (and the temporary file removed) on failure.
    virtual bool close() = 0;
    virtual std::string error() const = 0;
};

// Opens a writer for `path` (format from its extension). Null, with `error` set, when it cannot. PNG
// (8 or 16 bits; the attributes "png:compressionLevel", "png:filter" and plain text keys such as
// "Software") goes to libmxkit_png, every other format to OpenImageIO.
std::unique_ptr<ImageWriter> openImageWriter(const std::filesystem::path& path, const WriteSpec& spec, std::string& error);

// Whether a format ("openexr") or the format of a file name ("x.exr") can be written tile by tile.
bool supportsTiles(const std::string& formatOrFile);
// Whether writing it loads the OpenImageIO plugin: every format but PNG.
bool writesThroughImagePlugin(const std::string& formatOrFile);

// ---------------------------------------------------------------------------------------------------------
// Filtered texture lookups through OpenImageIO's TextureSystem: one cache per process, shared by every
// thread, that reads a file's tiles on demand, makes its MIP levels on the fly when the file has none, and
// keeps at most kTextureCacheMegabytes of texels, whatever the size of the files.
inline constexpr int kTextureCacheMegabytes = 48;

enum class Wrap { Black, Clamp, Periodic, Mirror };
enum class Interpolation { Closest, Linear, Cubic };

struct Lookup {
    Wrap s = Wrap::Periodic;
    Wrap t = Wrap::Periodic;
    Interpolation interpolation = Interpolation::Linear;
};

// Where a lookup lands in texture space (s across, t down from the first scanline, the image [0, 1]^2)
// and how far apart its neighbouring sample points are: the change of (s, t) one point further in x and
// in y. A zero footprint is a point: the full-resolution image, interpolated as asked. Otherwise the
// footprint picks MIP levels and, where it is longer one way than the other, filters anisotropically
// along it (closest: the one nearest level, nearest texel).
struct Footprint {
    float s = 0.0f, t = 0.0f;
    float dsdx = 0.0f, dtdx = 0.0f, dsdy = 0.0f, dtdy = 0.0f;
};

// One image file (or one layer of it) in the texture cache. Thread-safe: lookups take no lock of mxkit's.
class TextureFile {
public:
    virtual ~TextureFile() = default;
    int width = 0, height = 0;
    int channels = 0;  // 1..4: the file's first four channels, or the layer's
    // Writes `channels` floats to `out`; false when the texels cannot be read (a file truncated after its
    // header), `out` then unspecified.
    virtual bool sample(const Lookup& lookup, const Footprint& at, float* out) const = 0;
};

struct TextureOpenResult {
    std::shared_ptr<const TextureFile> file;
    std::string error;  // why not, when there is no file
};

// Opens a texture: reads its header (and checks that its first texels can be read), picks the layer as
// readImage does. The texels are read by lookups, a tile at a time.
TextureOpenResult openTexture(const std::filesystem::path& path, const std::string& layer = {});

// ---------------------------------------------------------------------------------------------------------
// Colour spaces beyond the built-in ones: OpenImageIO's colour configuration, which is OpenColorIO's
// config named by $OCIO when it is set (else OpenImageIO's own few names).
class ColorProcessor {
public:
    virtual ~ColorProcessor() = default;
    // Converts `count` RGB colours in place, stored component-major: component c of colour i at
    // rgb[c * stride + i].
    virtual void apply(float* rgb, int count, int stride) const = 0;
};

struct ColorProcessorResult {
    std::shared_ptr<const ColorProcessor> processor;
    std::string error;  // why not, when there is no processor
};

// The conversion from one colour space of the configuration to another.
ColorProcessorResult colorProcessor(const std::string& source, const std::string& target);

// Whether the colour configuration colorProcessor converts with has a colour space, alias or role named
// `name`. Only an OpenColorIO config counts: without $OCIO (unset or empty) nothing is looked up and the
// image plugin is not loaded.
struct ConfigColorSpace {
    bool known = false;
    std::string config;  // "the OpenColorIO config 'name' ($OCIO)"; empty without one
    std::string error;   // why there is no configuration to look in: $OCIO's file cannot be read, no plugin
};
ConfigColorSpace findConfigColorSpace(const std::string& name);
// ---------------------------------------------------------------------------------------------------------
// Contact sheets (mxbake --preview, mxdiff --images): pictures laid out in rows on a grey background,
// resized and labelled by OpenImageIO (ImageBufAlgo::resize, paste, render_text).

// The image in `path` (any format OpenImageIO reads, whatever the name's extension) resized to fit within
// maxSide x maxSide texels, its aspect kept (a smaller image is enlarged): its first four channels, as the
// file stores them (no colour conversion). The file is read through a private cache of a few megabytes,
// so a large image is never held whole.
ReadResult readThumbnail(const std::filesystem::path& path, int maxSide);

struct SheetCell {
    std::string label;  // drawn under the picture when a font is found; may be empty
    Image picture;      // display values in [0, 1] (1 channel: grey; 2: red, green; 3 or 4: RGB, alpha unused)
};

struct ContactSheet {
    // Each row starts a new line of cells, and wraps after maxColumns cells.
    std::vector<std::vector<SheetCell>> rows;
    int cellSize = 256;  // every picture is resized to fit cellSize x cellSize, its aspect kept
    int gap = 4;         // texels around and between cells
    int maxColumns = 10;
    float background = 0.1f;
};

inline constexpr int kSheetFontSize = 12;
inline constexpr int kSheetLabelHeight = 16;  // the band under each line of cells, when labels are drawn

struct SheetResult {
    std::string error;      // empty: written
    bool labelled = false;  // false when no font was found: the cells are unlabelled (their order is documented)
};

// Writes the sheet as an 8-bit RGB PNG to `file` (the name's extension does not matter). Cell (line l,
// column c) has its top-left corner at (gap + c (cellSize + gap), gap + l (cellSize + band + gap)), band
// being kSheetLabelHeight when some cell has a label and a font was found, else 0. Values are clamped to
// [0, 1]; non-finite ones show black.
SheetResult writeContactSheet(const ContactSheet& sheet, const std::filesystem::path& file);

// Whether the image plugin can be loaded here; `why` says what went wrong when not.
bool available(std::string* why = nullptr);

// ---------------------------------------------------------------------------------------------------------
// The PNG plugin's side: what libmxkit_png.so exports (as mxkit_png_backend_v1, with C linkage).
struct PngBackend {
    std::unique_ptr<ImageWriter> (*openWriter)(const std::filesystem::path& finalPath,
                                               const std::filesystem::path& temporaryPath, const WriteSpec& spec,
                                               std::string& error);
};

// The plugin's side: what libmxkit_oiio.so exports (as mxkit_image_backend_v5, with C linkage).
struct Backend {
    ReadResult (*read)(const std::filesystem::path& path, const std::string& layer);
    std::unique_ptr<ImageWriter> (*openWriter)(const std::filesystem::path& finalPath,
                                               const std::filesystem::path& temporaryPath, const WriteSpec& spec,
                                               std::string& error);
    bool (*supportsTiles)(const std::string& formatOrFile);
    TextureOpenResult (*openTexture)(const std::filesystem::path& path, const std::string& layer);
    ColorProcessorResult (*colorProcessor)(const std::string& source, const std::string& target);
    ConfigColorSpace (*findConfigColorSpace)(const std::string& name);
    ReadResult (*thumbnail)(const std::filesystem::path& path, int maxSide);
    SheetResult (*contactSheet)(const ContactSheet& sheet, const std::filesystem::path& file);
};

}  // namespace mxkit::image
