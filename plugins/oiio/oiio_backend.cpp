// libmxkit_oiio: mxkit's image reading and writing through OpenImageIO, loaded by libmxkit on first use
// (see lib/mxkit/image/image_io.h for why it is a plugin).

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdio>
#include <system_error>

#include "mxkit/image/image_io.h"

namespace {

using namespace mxkit::image;

ReadResult readWithOiio(const std::filesystem::path& path, const std::string& layer) {
    ReadResult result;
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) {
        std::string e = OIIO::geterror();
        result.error = e.empty() ? "cannot open the image" : e;
        return result;
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 ||
        static_cast<long long>(spec.width) * spec.height > (1LL << 28)) {
        result.error = "the image has an unusable size";
        return result;
    }
    int first = 0, count = spec.nchannels;
    if (!layer.empty()) {
        first = -1;
        count = 0;
        for (int c = 0; c < spec.nchannels; ++c) {
            const std::string& n = spec.channelnames[static_cast<std::size_t>(c)];
            if (n.size() > layer.size() && n.compare(0, layer.size(), layer) == 0 && n[layer.size()] == '.') {
                if (first < 0) first = c;
                count = c - first + 1;
            }
        }
        if (first < 0) {
            result.error = "the image has no layer '" + layer + "'";
            return result;
        }
    }
    Image image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = count;
    image.colorspace = spec.get_string_attribute("oiio:ColorSpace");
    image.bitsPerChannel = static_cast<int>(spec.format.size() * 8);
    image.pixels.resize(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) *
                        static_cast<std::size_t>(count));
    if (!in->read_image(0, 0, first, first + count, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
        std::string e = in->geterror();
        result.error = e.empty() ? "cannot read the image" : e;
        return result;
    }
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
    auto out = OIIO::ImageOutput::create(finalPath.string());
    if (!out) {
        error = "no image format for '" + finalPath.extension().string() + "'";
        return nullptr;
    }
    OIIO::ImageSpec s(spec.width, spec.height, spec.channels, typeOf(spec.depth));
    if (!spec.colorspace.empty()) s.attribute("oiio:ColorSpace", spec.colorspace);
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

bool tilesSupported(const std::string& extension) {
    std::string e = extension;
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e == ".exr" || e == ".tif" || e == ".tiff";
}

const Backend kBackend{&readWithOiio, &openWithOiio, &tilesSupported};

}  // namespace

extern "C" __attribute__((visibility("default"))) const mxkit::image::Backend* mxkit_image_backend_v1() { return &kBackend; }
