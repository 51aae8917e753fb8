// libmxkit_oiio: mxkit's image reading and writing through OpenImageIO, loaded by libmxkit on first use
// (see lib/mxkit/image/image_io.h for why it is a plugin).

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <string_view>
#include <cstdio>
#include <system_error>

#include "mxkit/image/image_io.h"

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

ReadResult readWithOiio(const std::filesystem::path& file, const std::string& layer) {
    const std::string path = file.string();
    ReadResult result;
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        result.error = takeOiioError(nullptr);
        return result;
    }
    int subimage = 0;
    std::vector<int> channels;  // the file channels that become r, g, b, a (up to four)
    if (!layer.empty()) {
        bool found = false;
        for (int s = 0; !found && in->seek_subimage(s, 0); ++s)
            if (std::string_view(in->spec().get_string_attribute("oiio:subimagename")) == layer) {
                subimage = s;
                found = true;
            }
        if (found) {
            for (int c = 0; c < std::min(in->spec().nchannels, 4); ++c) channels.push_back(c);
        } else if (in->seek_subimage(0, 0)) {
            const std::string prefix = std::string(layer) + ".";
            std::vector<std::pair<int, int>> ranked;  // (rank, channel)
            const auto& names = in->spec().channelnames;
            for (int c = 0; c < static_cast<int>(names.size()); ++c)
                if (names[c].size() > prefix.size() && names[c].compare(0, prefix.size(), prefix) == 0)
                    ranked.emplace_back(channelRank(std::string_view(names[c]).substr(prefix.size())), c);
            std::stable_sort(ranked.begin(), ranked.end(),
                             [](const auto& a, const auto& b) { return a.first < b.first; });
            for (std::size_t i = 0; i < ranked.size() && i < 4; ++i) channels.push_back(ranked[i].second);
        }
        if (channels.empty()) {
            result.error = "no layer '" + std::string(layer) + "'";
            takeOiioError(in.get());
            return result;
        }
    } else {
        for (int c = 0; c < std::min(in->spec().nchannels, 4); ++c) channels.push_back(c);
    }
    if (!in->seek_subimage(subimage, 0)) {
        result.error = takeOiioError(in.get());
        return result;
    }
    const OIIO::ImageSpec spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || channels.empty()) {
        result.error = "the image has no pixels";
        return result;
    }
    // A header can claim any size: check it before taking the memory.
    if (std::string tooLarge = mxkit::image::checkImageSize(spec.width, spec.height, spec.nchannels); !tooLarge.empty()) {
        result.error = tooLarge;
        return result;
    }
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
    bool writeTile(int x, int y, const float* pixels) override {
        if (!out_) return false;
        const int t = spec_.tileSize;
        const std::size_t stride = static_cast<std::size_t>(spec_.channels) * sizeof(float);
        if (!out_->write_tile(x, y, 0, OIIO::TypeDesc::FLOAT, pixels, static_cast<OIIO::stride_t>(stride),
                              static_cast<OIIO::stride_t>(stride * static_cast<std::size_t>(t))))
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

const Backend kBackend{&readWithOiio, &openWithOiio, &tilesSupported};

}  // namespace

extern "C" __attribute__((visibility("default"))) const mxkit::image::Backend* mxkit_image_backend_v1() { return &kBackend; }
