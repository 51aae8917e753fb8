// libmxkit_oiio: mxkit's image reading and writing through OpenImageIO, loaded by libmxkit on first use
// (see lib/mxkit/image/image_io.h for why it is a plugin).

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/color.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string_view>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <system_error>

#include "mipmapped_input.h"
#include "mxkit/image/image_io.h"
#include "mxkit/model/colorspaces.h"

namespace {

using namespace mxkit::image;

// OIIO keeps a per-thread error string; taking it keeps it from growing (and from OIIO printing it at exit).
std::string takeOiioError(const OIIO::ImageInput* in) {
    std::string message = in ? in->geterror() : std::string();
    std::string global = OIIO::geterror();
    if (message.empty()) message = global;
    if (message.empty()) message = "unknown error";
    // OIIO messages may end in a newline.
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    return message;
}

// Where a channel's suffix (after "<layer>.") ranks: R/X first, then G/Y, B/Z, A/W; others keep file order.
int channelRank(std::string_view suffix) {
    if (suffix.size() == 1) {
        switch (suffix[0]) {
            case 'R': case 'r': case 'X': case 'x': return 0;
            case 'G': case 'g': case 'Y': case 'y': return 1;
            case 'B': case 'b': case 'Z': case 'z': return 2;
            case 'A': case 'a': case 'W': case 'w': return 3;
            default: break;
        }
    }
    return 4;
}

// The subimage and the file channels (at most four) that become r, g, b, a: the first four of subimage 0,
// or those of `layer` (a subimage of that name, else the channels "<layer>.*" of subimage 0 in rank
// order). False, with `error` set, when there is no such layer.
bool selectChannels(OIIO::ImageInput& in, const std::string& layer, int& subimage, std::vector<int>& channels,
                    std::string& error) {
    subimage = 0;
    channels.clear();
    if (!layer.empty()) {
        bool found = false;
        for (int s = 0; !found && in.seek_subimage(s, 0); ++s)
            if (std::string_view(in.spec().get_string_attribute("oiio:subimagename")) == layer) {
                subimage = s;
                found = true;
            }
        if (found) {
            for (int c = 0; c < std::min(in.spec().nchannels, 4); ++c) channels.push_back(c);
        } else if (in.seek_subimage(0, 0)) {
            const std::string prefix = std::string(layer) + ".";
            std::vector<std::pair<int, int>> ranked;  // (rank, channel)
            const auto& names = in.spec().channelnames;
            for (int c = 0; c < static_cast<int>(names.size()); ++c)
                if (names[c].size() > prefix.size() && names[c].compare(0, prefix.size(), prefix) == 0)
                    ranked.emplace_back(channelRank(std::string_view(names[c]).substr(prefix.size())), c);
            std::stable_sort(ranked.begin(), ranked.end(),
                             [](const auto& a, const auto& b) { return a.first < b.first; });
            for (std::size_t i = 0; i < ranked.size() && i < 4; ++i) channels.push_back(ranked[i].second);
        }
        if (channels.empty()) {
            error = "no layer '" + std::string(layer) + "'";
            takeOiioError(&in);
            return false;
        }
    } else {
        for (int c = 0; c < std::min(in.spec().nchannels, 4); ++c) channels.push_back(c);
    }
    if (!in.seek_subimage(subimage, 0)) {
        error = takeOiioError(&in);
        return false;
    }
    const OIIO::ImageSpec& spec = in.spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || channels.empty()) {
        error = "the image has no pixels";
        return false;
    }
    // A header can claim any size: check it before anything takes the memory.
    if (std::string tooLarge = mxkit::image::checkImageSize(spec.width, spec.height, spec.nchannels); !tooLarge.empty()) {
        error = tooLarge;
        return false;
    }
    return true;
}

ReadResult readWithOiio(const std::filesystem::path& file, const std::string& layer) {
    const std::string path = file.string();
    ReadResult result;
    auto in = OIIO::ImageInput::open(path, &mxkit::oiio::straightAlpha());
    if (!in) {
        result.error = takeOiioError(nullptr);
        return result;
    }
    int subimage = 0;
    std::vector<int> channels;
    if (!selectChannels(*in, layer, subimage, channels, result.error)) return result;
    const OIIO::ImageSpec spec = in->spec();
    std::vector<float> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(subimage, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data())) {
        result.error = takeOiioError(in.get());
        return result;
    }
    in->close();

    // The chosen channels (at most four), in their rank order, interleaved.
    Image image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = static_cast<int>(channels.size());
    image.colorspace = spec.get_string_attribute("oiio:ColorSpace");
    image.bitsPerChannel = static_cast<int>(spec.format.size() * 8);
    const std::size_t texels = static_cast<std::size_t>(spec.width) * spec.height;
    image.pixels.resize(texels * channels.size());
    for (std::size_t t = 0; t < texels; ++t)
        for (std::size_t i = 0; i < channels.size(); ++i)
            image.pixels[t * channels.size() + i] = pixels[t * static_cast<std::size_t>(spec.nchannels) + static_cast<std::size_t>(channels[i])];
    result.image = std::move(image);
    return result;
}

OIIO::TypeDesc typeOf(PixelDepth depth) {
    switch (depth) {
        case PixelDepth::UInt8: return OIIO::TypeDesc::UINT8;
        case PixelDepth::UInt16: return OIIO::TypeDesc::UINT16;
        case PixelDepth::Half: return OIIO::TypeDesc::HALF;
        case PixelDepth::Float: return OIIO::TypeDesc::FLOAT;
    }
    return OIIO::TypeDesc::FLOAT;
}

class OiioWriter : public ImageWriter {
public:
    OiioWriter(std::unique_ptr<OIIO::ImageOutput> out, std::filesystem::path finalPath, std::filesystem::path temporary,
               WriteSpec spec)
        : out_(std::move(out)), final_(std::move(finalPath)), temporary_(std::move(temporary)), spec_(spec) {}
    ~OiioWriter() override {
        if (out_) {
            out_->close();
            std::error_code ec;
            std::filesystem::remove(temporary_, ec);  // never finished: leave nothing behind
        }
    }
    bool writeRows(int y, int rows, const float* pixels) override {
        if (!out_) return false;
        if (!out_->write_scanlines(y, y + rows, 0, OIIO::TypeDesc::FLOAT, pixels)) return fail();
        return true;
    }
    bool writeCodes(int y, int rows, const void* codes) override {
        if (!out_) return false;
        if (spec_.depth != PixelDepth::UInt8 && spec_.depth != PixelDepth::UInt16) {
            error_ = "integer codes given for an image of half or float pixels";
            return false;
        }
        if (!out_->write_scanlines(y, y + rows, 0, typeOf(spec_.depth), codes)) return fail();
        return true;
    }
    bool writeTile(int x, int y, const float* pixels) override {
        if (!out_) return false;
        const int t = spec_.tileSize;
        const std::size_t stride = static_cast<std::size_t>(spec_.channels) * sizeof(float);
        if (!out_->write_tile(x, y, 0, OIIO::TypeDesc::FLOAT, pixels, static_cast<OIIO::stride_t>(stride),
                              static_cast<OIIO::stride_t>(stride * static_cast<std::size_t>(t))))
            return fail();
        return true;
    }
    bool writeTileCodes(int x, int y, const void* codes) override {
        if (!out_) return false;
        if (spec_.depth != PixelDepth::UInt8 && spec_.depth != PixelDepth::UInt16) {
            error_ = "integer codes given for an image of half or float pixels";
            return false;
        }
        const OIIO::TypeDesc type = typeOf(spec_.depth);
        const std::size_t stride = static_cast<std::size_t>(spec_.channels) * type.size();
        if (!out_->write_tile(x, y, 0, type, codes, static_cast<OIIO::stride_t>(stride),
                              static_cast<OIIO::stride_t>(stride * static_cast<std::size_t>(spec_.tileSize))))
            return fail();
        return true;
    }
    bool close() override {
        if (!out_) return false;
        bool ok = out_->close();
        if (!ok) {
            error_ = out_->geterror();
        }
        out_.reset();
        std::error_code ec;
        if (ok) {
            std::filesystem::rename(temporary_, final_, ec);
            if (ec) {
                error_ = "cannot rename into place: " + ec.message();
                ok = false;
            }
        }
        if (!ok) std::filesystem::remove(temporary_, ec);
        return ok;
    }
    std::string error() const override { return error_; }

private:
    bool fail() {
        error_ = out_->geterror();
        if (error_.empty()) error_ = "write failed";
        return false;
    }
    std::unique_ptr<OIIO::ImageOutput> out_;
    std::filesystem::path final_, temporary_;
    WriteSpec spec_;
    std::string error_;
};

std::unique_ptr<ImageWriter> openWithOiio(const std::filesystem::path& finalPath, const std::filesystem::path& temporary,
                                          const WriteSpec& spec, std::string& error) {
    auto out = OIIO::ImageOutput::create(spec.format.empty() ? finalPath.string() : spec.format);
    if (!out) {
        OIIO::geterror();  // taken, so that OIIO does not print it at exit
        error = "no image format for '" + (spec.format.empty() ? finalPath.extension().string() : spec.format) + "'";
        return nullptr;
    }
    OIIO::ImageSpec s(spec.width, spec.height, spec.channels, typeOf(spec.depth));
    if (!spec.colorspace.empty()) s.attribute("oiio:ColorSpace", spec.colorspace);
    if (static_cast<int>(spec.channelNames.size()) == spec.channels) s.channelnames = spec.channelNames;
    for (const auto& [name, value] : spec.attributes) s.attribute(name, value);
    if (spec.tileSize > 0) {
        s.tile_width = spec.tileSize;
        s.tile_height = spec.tileSize;
    }
    if (!out->open(temporary.string(), s)) {
        error = out->geterror();
        if (error.empty()) error = "cannot open for writing";
        std::error_code ec;
        std::filesystem::remove(temporary, ec);
        return nullptr;
    }
    return std::make_unique<OiioWriter>(std::move(out), finalPath, temporary, spec);
}

bool tilesSupported(const std::string& formatOrFile) {
    auto out = OIIO::ImageOutput::create(formatOrFile);
    if (!out) {
        OIIO::geterror();
        return false;
    }
    return out->supports("tiles") != 0;
}

// ---- textures -------------------------------------------------------------------------------------------

// The process's texture cache, made on first use and never destroyed: OIIO's own at-exit teardown order
// is not something mxkit should depend on.
OIIO::TextureSystem& textureSystem() {
    static OIIO::TextureSystem* system = [] {
        OIIO::TextureSystem* ts = OIIO::TextureSystem::create(false);
        ts->attribute("max_memory_MB", static_cast<float>(kTextureCacheMegabytes));
        ts->attribute("unassociatedalpha", 1);  // see mxkit::oiio::straightAlpha()
        ts->attribute("automip", 1);         // MIP levels of a file without any, made tile by tile
        ts->attribute("autotile", 64);       // a scanline file is cached in 64 x 64 tiles
        ts->attribute("accept_untiled", 1);
        ts->attribute("accept_unmipped", 1);
        ts->attribute("max_open_files", 64);
        return ts;
    }();
    return *system;
}

OIIO::TextureOpt::Wrap wrapOf(Wrap w) {
    switch (w) {
        case Wrap::Black: return OIIO::TextureOpt::WrapBlack;
        case Wrap::Clamp: return OIIO::TextureOpt::WrapClamp;
        case Wrap::Periodic: return OIIO::TextureOpt::WrapPeriodic;
        case Wrap::Mirror: return OIIO::TextureOpt::WrapMirror;
    }
    return OIIO::TextureOpt::WrapPeriodic;
}

class OiioTexture : public TextureFile {
public:
    OiioTexture(OIIO::ustring name, OIIO::TextureSystem::TextureHandle* handle, int subimage, std::vector<int> selected)
        : name_(name), handle_(handle), subimage_(subimage), channels_(std::move(selected)) {
        first_ = *std::min_element(channels_.begin(), channels_.end());
        span_ = *std::max_element(channels_.begin(), channels_.end()) - first_ + 1;
        contiguous_ = span_ == static_cast<int>(channels_.size());
        for (std::size_t i = 0; i < channels_.size() && contiguous_; ++i)
            contiguous_ = channels_[i] == first_ + static_cast<int>(i);
        channels = static_cast<int>(channels_.size());
    }

    bool sample(const Lookup& lookup, const Footprint& at, float* out) const override {
        OIIO::TextureSystem& ts = textureSystem();
        OIIO::TextureOpt opt;
        opt.subimage = subimage_;
        opt.firstchannel = first_;
        opt.swrap = wrapOf(lookup.s);
        opt.twrap = wrapOf(lookup.t);
        const bool point = at.dsdx == 0.0f && at.dtdx == 0.0f && at.dsdy == 0.0f && at.dtdy == 0.0f;
        switch (lookup.interpolation) {
            case Interpolation::Closest:
                opt.interpmode = OIIO::TextureOpt::InterpClosest;
                opt.mipmode = point ? OIIO::TextureOpt::MipModeNoMIP : OIIO::TextureOpt::MipModeOneLevel;
                break;
            case Interpolation::Linear:
                opt.interpmode = OIIO::TextureOpt::InterpBilinear;
                opt.mipmode = point ? OIIO::TextureOpt::MipModeNoMIP : OIIO::TextureOpt::MipModeAniso;
                break;
            case Interpolation::Cubic:
                opt.interpmode = OIIO::TextureOpt::InterpBicubic;
                opt.mipmode = point ? OIIO::TextureOpt::MipModeNoMIP : OIIO::TextureOpt::MipModeAniso;
                break;
        }
        OIIO::TextureSystem::Perthread* thread = ts.get_perthread_info();
        float texels[16];
        float* dst = contiguous_ ? out : texels;
        const bool ok = ts.texture(handle_, thread, opt, at.s, at.t, at.dsdx, at.dtdx, at.dsdy, at.dtdy, span_, dst);
        if (!ok) {
            ts.geterror();  // taken, so that it does not pile up
            return false;
        }
        if (!contiguous_)
            for (std::size_t i = 0; i < channels_.size(); ++i) out[i] = texels[channels_[i] - first_];
        return true;
    }

private:
    OIIO::ustring name_;
    OIIO::TextureSystem::TextureHandle* handle_;
    int subimage_ = 0;
    std::vector<int> channels_;
    int first_ = 0, span_ = 1;
    bool contiguous_ = true;
};

TextureOpenResult openTextureWithOiio(const std::filesystem::path& file, const std::string& layer) {
    TextureOpenResult result;
    const std::string path = file.string();
    int subimage = 0;
    std::vector<int> channels;
    int width = 0, height = 0;
    bool makeMipLevels = false;
    {
        auto in = OIIO::ImageInput::open(path, &mxkit::oiio::straightAlpha());
        if (!in) {
            result.error = takeOiioError(nullptr);
            return result;
        }
        if (!selectChannels(*in, layer, subimage, channels, result.error)) return result;
        width = in->spec().width;
        height = in->spec().height;
        makeMipLevels = mxkit::oiio::wantsMipLevels(*in, subimage);
        if (*std::max_element(channels.begin(), channels.end()) - *std::min_element(channels.begin(), channels.end()) >= 16) {
            result.error = "the layer's channels are too far apart in the file";
            return result;
        }
    }
    OIIO::TextureSystem& ts = textureSystem();
    const OIIO::ustring name(path);
    // Only the first reference to a name decides how the cache reads it (ImageCache::add_file).
    if (makeMipLevels) ts.imagecache()->add_file(name, &mxkit::oiio::createMipMappedInput);
    OIIO::TextureSystem::TextureHandle* handle = ts.get_texture_handle(name, ts.get_perthread_info());
    if (!handle) {
        result.error = ts.geterror();
        if (result.error.empty()) result.error = "cannot open it as a texture";
        return result;
    }
    auto texture = std::make_shared<OiioTexture>(name, handle, subimage, channels);
    texture->width = width;
    texture->height = height;
    // The header is not the pixels: a lookup at a point reads a tile of the full-resolution level, and one
    // over the whole image the coarsest level (for a file without MIP levels: every row of it), so that a
    // file that breaks off after its header is reported now rather than sampled as the fallback in silence.
    float probe[4];
    if (!texture->sample(Lookup{}, Footprint{0.5f, 0.5f}, probe) ||
        !texture->sample(Lookup{}, Footprint{0.5f, 0.5f, 1.0f, 0.0f, 0.0f, 1.0f}, probe)) {
        result.error = "its texels cannot be read";
        return result;
    }
    result.file = std::move(texture);
    return result;
}

// ---- colour configuration -------------------------------------------------------------------------------

class OiioColorProcessor : public ColorProcessor {
public:
    explicit OiioColorProcessor(OIIO::ColorProcessorHandle p) : processor_(std::move(p)) {}
    void apply(float* rgb, int count, int stride) const override {
        // OpenColorIO takes interleaved pixels only: component-major colours go through a buffer.
        constexpr int kChunk = 64;
        float pixels[3 * kChunk];
        for (int start = 0; start < count; start += kChunk) {
            const int n = std::min(kChunk, count - start);
            for (int i = 0; i < n; ++i)
                for (int c = 0; c < 3; ++c) pixels[3 * i + c] = rgb[c * stride + start + i];
            try {
                processor_->apply(pixels, n, 1, 3, sizeof(float), 3 * sizeof(float), 3 * n * sizeof(float));
            } catch (const std::exception&) {
                return;  // left as they are: OCIO's processors throw only on a malformed image description
            }
            for (int i = 0; i < n; ++i)
                for (int c = 0; c < 3; ++c) rgb[c * stride + start + i] = pixels[3 * i + c];
        }
    }

private:
    OIIO::ColorProcessorHandle processor_;
};

// The configuration $OCIO names (else OIIO's built-in names), read again when $OCIO changes. Processors
// made from an older one stay valid (OIIO holds them by shared pointer).
// `unreadable` says why $OCIO's file could not be read (OIIO then falls back to its built-in names).
OIIO::ColorConfig& colorConfig(std::string& unreadable) {
    static std::unique_ptr<OIIO::ColorConfig> config;
    static std::string readFrom, readError;
    const char* ocio = std::getenv("OCIO");
    const std::string now = ocio ? ocio : "";
    if (!config || now != readFrom) {
        config = std::make_unique<OIIO::ColorConfig>(now);
        readFrom = now;
        readError.clear();
        if (!now.empty() && (config->has_error() || config->configname() == "built-in")) {
            readError = config->geterror();
            if (readError.empty()) readError = "not an OpenColorIO config";
            while (!readError.empty() && (readError.back() == '\n' || readError.back() == ' ')) readError.pop_back();
        }
    }
    unreadable = readError;
    return *config;
}

// A colour space's name, alias or role in the configuration.
bool knows(const OIIO::ColorConfig& config, const std::string& name) {
    for (const std::string& n : config.getColorSpaceNames()) {
        if (n == name) return true;
        for (const std::string& alias : config.getAliases(n))
            if (alias == name) return true;
    }
    for (const std::string& role : config.getRoles())
        if (role == name) return true;
    return false;
}

// One configuration at a time, and its error state is not for several threads.
std::mutex colorConfigMutex;

std::string describe(const OIIO::ColorConfig& config) { return "the OpenColorIO config '" + config.configname() + "' ($OCIO)"; }

ConfigColorSpace findConfigColorSpaceWithOiio(const std::string& name) {
    std::lock_guard<std::mutex> lock(colorConfigMutex);
    ConfigColorSpace result;
    OIIO::ColorConfig& config = colorConfig(result.error);
    if (!result.error.empty()) {
        result.error = "$OCIO's '" + std::string(std::getenv("OCIO")) + "' cannot be read: " + result.error;
        return result;
    }
    result.config = describe(config);
    result.known = knows(config, name);
    return result;
}

ColorProcessorResult colorProcessorWithOiio(const std::string& source, const std::string& target) {
    ColorProcessorResult result;
    std::lock_guard<std::mutex> lock(colorConfigMutex);
    std::string unreadable;
    OIIO::ColorConfig& config = colorConfig(unreadable);
    const bool ocio = std::getenv("OCIO") && *std::getenv("OCIO") && unreadable.empty();
    const std::string configName = ocio ? describe(config) : std::string("OpenImageIO's built-in colour names");
    // The name that is not MaterialX's is the one the user meant the configuration for: checked first.
    const bool sourceIsMaterialX = mxkit::isStandardColorSpace(source);
    const std::string* order[2] = {sourceIsMaterialX ? &target : &source, sourceIsMaterialX ? &source : &target};
    for (const std::string* name : order) {
        if (knows(config, *name)) continue;
        const std::string& other = name == &source ? target : source;
        if (mxkit::isStandardColorSpace(*name))
            result.error = "no colour space '" + *name + "' in " + configName + " to convert '" + other + "' " +
                           (name == &source ? "from" : "to");
        else
            result.error = "unknown colour space '" + *name + "' (" +
                           (ocio ? "in neither MaterialX's colour spaces nor " + configName
                                 : !unreadable.empty()
                                       ? "not one of MaterialX's colour spaces, and $OCIO's '" + std::string(std::getenv("OCIO")) +
                                             "' cannot be read: " + unreadable
                                       : std::string("not one of MaterialX's colour spaces, and $OCIO names no OpenColorIO config")) +
                           ")";
        return result;
    }
    OIIO::ColorProcessorHandle processor = config.createColorProcessor(source, target);
    if (!processor) {
        result.error = "no conversion from '" + source + "' to '" + target + "' in the colour configuration";
        if (config.has_error()) result.error += ": " + config.geterror();
        return result;
    }
    result.processor = std::make_shared<OiioColorProcessor>(std::move(processor));
    return result;
}

// The size a width x height picture takes to fit within side x side, its aspect kept.
std::pair<int, int> fitted(int width, int height, int side) {
    const double scale = double(side) / double(std::max(width, height));
    return {std::max(1, int(std::lround(width * scale))), std::max(1, int(std::lround(height * scale)))};
}

// `source` at width x height: when it shrinks, each new texel the average of the texels under it (a box
// filter one new texel wide: a resize from 4096 to 256 texels reads 256 texels for each, where the default
// filter reads 2,300 and takes ten times longer); when it grows, the nearest texel, so that a small bake
// shows its texels as blocks rather than a blur. `threads` as ImageBufAlgo takes them (0: all).
OIIO::ImageBuf resized(const OIIO::ImageBuf& source, int width, int height, int threads = 0) {
    const OIIO::ImageSpec& spec = source.spec();
    if (spec.width == width && spec.height == height) return source;
    OIIO::ImageBuf out(OIIO::ImageSpec(width, height, spec.nchannels, OIIO::TypeDesc::FLOAT));
    if (width < spec.width || height < spec.height) OIIO::ImageBufAlgo::resize(out, source, "box", 1.0f, {}, threads);
    else OIIO::ImageBufAlgo::resample(out, source, false, {}, threads);
    return out;
}

ReadResult thumbnailWithOiio(const std::filesystem::path& file, int maxSide) {
    ReadResult result;
    // A private cache, small and tiled (untiled files are read in strips of 64 scanlines), so that a
    // thumbnail of an 8K bake never holds the whole image. (Its automip, MIP levels made on the fly, would
    // be faster, but holds the whole image as floats: 400 MB at 4096 x 4096 RGB.) The cache lives as long as
    // the process: OpenImageIO's worker threads keep per-thread records of a cache and touch them when they
    // end, after a destroyed cache is gone.
    static OIIO::ImageCache* const cache = [] {
        OIIO::ImageCache* c = OIIO::ImageCache::create(false);
        c->attribute("max_memory_MB", 16.0f);
        c->attribute("unassociatedalpha", 1);  // see mxkit::oiio::straightAlpha()
        c->attribute("autotile", 64);
        c->attribute("autoscanline", 1);
        return c;
    }();
    // Nothing of the file stays cached or open after its thumbnail (the bake renames it next).
    struct Forget {
        const std::string& name;
        ~Forget() { cache->invalidate(OIIO::ustring(name)); }
    };
    const std::string name = file.string();
    Forget forget{name};
    OIIO::ImageBuf source(name, 0, 0, cache);
    if (!source.init_spec(name, 0, 0) || source.has_error()) {
        result.error = "cannot read '" + file.string() + "': " + source.geterror();
        OIIO::geterror();
        return result;
    }
    const OIIO::ImageSpec& spec = source.spec();
    const int channels = std::min(spec.nchannels, 4);
    auto [width, height] = fitted(spec.width, spec.height, maxSide);
    // A scanline file (PNG, JPEG) cannot be read backwards: threads reading strips out of order would make
    // the cache decode it again from the top for each; one thread reads it once, top to bottom.
    OIIO::ImageBuf picture = resized(source, width, height, source.nativespec().tile_width > 0 ? 0 : 1);
    Image image;
    image.width = width;
    image.height = height;
    image.channels = channels;
    image.pixels.resize(std::size_t(width) * std::size_t(height) * std::size_t(channels));
    if (picture.has_error() || !picture.get_pixels(OIIO::ROI(0, width, 0, height, 0, 1, 0, channels), OIIO::TypeDesc::FLOAT,
                                                   image.pixels.data())) {
        result.error = "cannot read '" + file.string() + "': " + picture.geterror();
        OIIO::geterror();
        return result;
    }
    result.image = std::move(image);
    return result;
}

// The font labels are drawn in: OpenImageIO's default (DroidSans) is not in Debian, DejaVu Sans usually is.
// Empty when none can be loaded: the sheet is then unlabelled.
const std::optional<std::string>& labelFont() {
    static const std::optional<std::string> font = []() -> std::optional<std::string> {
        for (const char* name : {"DejaVuSans", ""}) {
            OIIO::ROI size = OIIO::ImageBufAlgo::text_size("Ag", kSheetFontSize, name);
            OIIO::geterror();
            if (size.defined()) return std::string(name);
        }
        return std::nullopt;
    }();
    return font;
}

// A picture as RGB: grey repeated, red and green with blue 0, the first three channels of RGB(A).
OIIO::ImageBuf rgbOf(const Image& picture) {
    OIIO::ImageBuf source(OIIO::ImageSpec(picture.width, picture.height, picture.channels, OIIO::TypeDesc::FLOAT),
                          const_cast<float*>(picture.pixels.data()));
    const int order[4][3] = {{0, 0, 0}, {0, 1, -1}, {0, 1, 2}, {0, 1, 2}};
    const float fill[3] = {0.0f, 0.0f, 0.0f};
    return OIIO::ImageBufAlgo::channels(source, 3, order[std::clamp(picture.channels, 1, 4) - 1], fill);
}

SheetResult contactSheetWithOiio(const ContactSheet& sheet, const std::filesystem::path& file) {
    SheetResult result;
    const int cell = std::max(1, sheet.cellSize), gap = std::max(0, sheet.gap), perLine = std::max(1, sheet.maxColumns);
    int lines = 0, columns = 0;
    bool anyLabel = false;
    for (const auto& row : sheet.rows) {
        const int n = int(row.size());
        lines += (n + perLine - 1) / perLine;
        columns = std::max(columns, std::min(n, perLine));
        for (const SheetCell& c : row) anyLabel = anyLabel || !c.label.empty();
    }
    if (lines == 0) {
        result.error = "the contact sheet has no pictures";
        return result;
    }
    result.labelled = anyLabel && labelFont().has_value();
    const int band = result.labelled ? kSheetLabelHeight : 0;
    const int width = gap + columns * (cell + gap), height = gap + lines * (cell + band + gap);
    if (std::string tooLarge = checkImageSize(width, height, 3); !tooLarge.empty()) {
        result.error = "the contact sheet is too large: " + tooLarge;
        return result;
    }
    OIIO::ImageBuf canvas(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
    const float background[3] = {sheet.background, sheet.background, sheet.background};
    OIIO::ImageBufAlgo::fill(canvas, background);
    const float ink[3] = {0.9f, 0.9f, 0.9f};
    int line = 0;
    for (const auto& row : sheet.rows) {
        for (std::size_t i = 0; i < row.size(); ++i) {
            const SheetCell& c = row[i];
            const int x = gap + int(i % std::size_t(perLine)) * (cell + gap);
            const int y = gap + (line + int(i / std::size_t(perLine))) * (cell + band + gap);
            if (c.picture.width > 0 && c.picture.height > 0 && c.picture.channels > 0) {
                auto [w, h] = fitted(c.picture.width, c.picture.height, cell);
                OIIO::ImageBuf picture = resized(rgbOf(c.picture), w, h);
                OIIO::ImageBufAlgo::fixNonFinite(picture, picture, OIIO::ImageBufAlgo::NONFINITE_BLACK);
                picture = OIIO::ImageBufAlgo::clamp(picture, 0.0f, 1.0f);
                OIIO::ImageBufAlgo::paste(canvas, x, y, 0, 0, picture);
            }
            if (result.labelled && !c.label.empty())
                OIIO::ImageBufAlgo::render_text(canvas, x, y + cell + band - 4, c.label, kSheetFontSize, *labelFont(), ink,
                                                OIIO::ImageBufAlgo::TextAlignX::Left, OIIO::ImageBufAlgo::TextAlignY::Baseline, 0,
                                                OIIO::ROI(x, x + cell, y + cell, y + cell + band));
        }
        line += (int(row.size()) + perLine - 1) / perLine;
    }
    canvas.specmod().attribute("oiio:ColorSpace", "sRGB");
    if (canvas.has_error() || !canvas.write(file.string(), OIIO::TypeDesc::UINT8, "png")) {
        result.error = canvas.geterror();
        if (result.error.empty()) result.error = "cannot write '" + file.string() + "'";
        OIIO::geterror();
    }
    return result;
}

const Backend kBackend{&readWithOiio,           &openWithOiio,        &tilesSupported,
                       &openTextureWithOiio,    &colorProcessorWithOiio, &findConfigColorSpaceWithOiio,
                       &thumbnailWithOiio,      &contactSheetWithOiio};

}  // namespace

extern "C" __attribute__((visibility("default"))) const mxkit::image::Backend* mxkit_image_backend_v5() { return &kBackend; }
