// libmxkit_png: writes 8- and 16-bit PNG files with libpng, loaded by libmxkit when a PNG is written
// (lib/mxkit/image/image_io.h says why PNG does not go through the OpenImageIO plugin).
//
// libpng reports errors by longjmp out of the failing call: every call into it is made from a small
// function below that sets the jump point and holds no object with a destructor, so the jump skips none.

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "mxkit/image/image_io.h"

namespace {

using namespace mxkit::image;

// What libpng said last; a plain buffer, written by the error callback just before it jumps.
struct Complaint {
    char message[256] = {};
};

[[noreturn]] void onError(png_structp png, png_const_charp message) {
    auto* complaint = static_cast<Complaint*>(png_get_error_ptr(png));
    std::snprintf(complaint->message, sizeof(complaint->message), "%s", message ? message : "libpng error");
    png_longjmp(png, 1);
}

// Warnings (about chunks and text) change nothing in the file mxkit asked for.
void onWarning(png_structp, png_const_charp) {}

struct Settings {
    png_uint_32 width = 0, height = 0;
    int bitDepth = 8;
    int colorType = PNG_COLOR_TYPE_RGB;
    int compressionLevel = 6;
    int filters = PNG_ALL_FILTERS;
    bool srgb = false;  // the sRGB chunk (with the gAMA and cHRM that stand for it in older readers)
    std::vector<std::pair<std::string, std::string>> text;  // tEXt chunks, keys of at most 79 Latin-1 characters
};

bool writeHeader(png_structp png, png_infop info, std::FILE* file, const Settings& s, std::vector<png_text>& text) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_init_io(png, file);
    png_set_compression_level(png, s.compressionLevel);
    // zlib's default strategy, as OpenImageIO asks for (libpng's own choice for filtered rows, Z_FILTERED,
    // makes baked images ~1% larger).
    png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, s.filters);
    png_set_IHDR(png, info, s.width, s.height, s.bitDepth, s.colorType, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
                 PNG_FILTER_TYPE_BASE);
    if (s.srgb) png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
    if (!text.empty()) png_set_text(png, info, text.data(), static_cast<int>(text.size()));
    png_write_info(png, info);
    // PNG stores 16-bit samples big-endian; the rows mxkit hands over are in the machine's order.
    if (s.bitDepth == 16) {
        const unsigned probe = 1;
        unsigned char first = 0;
        std::memcpy(&first, &probe, 1);
        if (first == 1) png_set_swap(png);
    }
    return true;
}

bool writeRow(png_structp png, png_const_bytep row) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_write_row(png, row);
    return true;
}

bool finish(png_structp png, png_infop info) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_write_end(png, info);
    return true;
}

class PngWriter : public ImageWriter {
public:
    PngWriter(std::filesystem::path finalPath, std::filesystem::path temporary, const WriteSpec& spec)
        : final_(std::move(finalPath)), temporary_(std::move(temporary)), spec_(spec) {}

    ~PngWriter() override {
        if (!file_) return;
        release();
        std::error_code ec;
        std::filesystem::remove(temporary_, ec);  // never finished: leave nothing behind
    }

    bool open(const Settings& settings, std::string& error) {
        file_ = std::fopen(temporary_.c_str(), "wb");
        if (!file_) {
            error = "cannot create '" + temporary_.string() + "': " + std::strerror(errno);
            return false;
        }
        png_ = png_create_write_struct(PNG_LIBPNG_VER_STRING, &complaint_, &onError, &onWarning);
        if (png_) info_ = png_create_info_struct(png_);
        if (!png_ || !info_) {
            error = "libpng cannot start a file (out of memory)";
            return false;
        }
        std::vector<png_text> text;
        for (const auto& [key, value] : settings.text) {
            png_text t{};
            t.compression = PNG_TEXT_COMPRESSION_NONE;
            t.key = const_cast<char*>(key.c_str());
            t.text = const_cast<char*>(value.c_str());
            text.push_back(t);
        }
        if (!writeHeader(png_, info_, file_, settings, text)) {
            error = complaint_.message;
            return false;
        }
        rowBytes_ = static_cast<std::size_t>(spec_.width) * static_cast<std::size_t>(spec_.channels) *
                    (settings.bitDepth == 16 ? 2u : 1u);
        return true;
    }

    bool writeRows(int y, int rows, const float* pixels) override {
        const std::size_t values = static_cast<std::size_t>(spec_.width) * static_cast<std::size_t>(spec_.channels);
        codes_.resize(rowBytes_);
        for (int r = 0; r < rows; ++r) {
            quantize(pixels + static_cast<std::size_t>(r) * values, values, spec_.depth, codes_.data());
            if (!writeCodes(y + r, 1, codes_.data())) return false;
        }
        return true;
    }

    bool writeCodes(int y, int rows, const void* codes) override {
        if (!png_ || failed_) return fail("the file is not open");
        if (y != nextRow_) return fail("rows out of order: " + std::to_string(y) + " where " + std::to_string(nextRow_) + " is next");
        if (rows < 0 || y + rows > spec_.height) return fail("rows beyond the image's height");
        // The codes are stored as they are, alpha included: the last of two or four channels is a value
        // like the others (a color4's alpha, a vector2's y), never multiplied into or divided out of them.
        const auto* bytes = static_cast<const unsigned char*>(codes);
        for (int r = 0; r < rows; ++r) {
            const unsigned char* row = bytes + static_cast<std::size_t>(r) * rowBytes_;
            if (!writeRow(png_, row)) return fail(complaint_.message);
        }
        nextRow_ += rows;
        return true;
    }

    bool writeTile(int, int, const float*) override { return fail("PNG stores scanlines, not tiles"); }
    bool writeTileCodes(int, int, const void*) override { return fail("PNG stores scanlines, not tiles"); }

    bool close() override {
        if (!file_) return false;
        bool ok = !failed_;
        if (ok && nextRow_ != spec_.height) ok = fail("the image has " + std::to_string(spec_.height) + " rows, " +
                                                      std::to_string(nextRow_) + " were written");
        if (ok && !finish(png_, info_)) ok = fail(complaint_.message);
        png_destroy_write_struct(&png_, &info_);
        const bool flushed = std::fflush(file_) == 0;
        const int flushErrno = errno;
        const bool closed = std::fclose(file_) == 0;
        file_ = nullptr;
        if (ok && (!flushed || !closed)) ok = fail(std::string("cannot write the file: ") + std::strerror(flushed ? errno : flushErrno));
        std::error_code ec;
        if (ok) {
            std::filesystem::rename(temporary_, final_, ec);
            if (ec) ok = fail("cannot rename into place: " + ec.message());
        }
        if (!ok) std::filesystem::remove(temporary_, ec);
        return ok;
    }

    std::string error() const override { return error_; }

private:
    bool fail(std::string message) {
        failed_ = true;
        if (error_.empty()) error_ = message.empty() ? "write failed" : std::move(message);
        return false;
    }
    void release() {
        if (png_) png_destroy_write_struct(&png_, &info_);
        if (file_) std::fclose(file_);
        file_ = nullptr;
    }

    std::filesystem::path final_, temporary_;
    WriteSpec spec_;
    std::FILE* file_ = nullptr;
    png_structp png_ = nullptr;
    png_infop info_ = nullptr;
    Complaint complaint_;
    std::size_t rowBytes_ = 0;
    std::vector<unsigned char> codes_;
    int nextRow_ = 0;
    bool failed_ = false;
    std::string error_;
};

// The attributes the PNG writer understands, as the OpenImageIO plugin spells them for its PNG files.
bool settingsOf(const WriteSpec& spec, Settings& s, std::string& error) {
    if (spec.depth != PixelDepth::UInt8 && spec.depth != PixelDepth::UInt16) {
        error = "PNG images hold 8- or 16-bit values";
        return false;
    }
    if (spec.tileSize > 0) {
        error = "PNG stores scanlines, not tiles";
        return false;
    }
    static constexpr int kColorTypes[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
    if (spec.channels < 1 || spec.channels > 4) {
        error = "PNG images have 1 to 4 channels, not " + std::to_string(spec.channels);
        return false;
    }
    s.width = static_cast<png_uint_32>(spec.width);
    s.height = static_cast<png_uint_32>(spec.height);
    s.bitDepth = spec.depth == PixelDepth::UInt16 ? 16 : 8;
    s.colorType = kColorTypes[spec.channels - 1];
    if (!spec.colorspace.empty()) {
        s.srgb = spec.colorspace == "sRGB";
        // OpenImageIO reads it back as the image's oiio:ColorSpace, as from its own PNG files.
        s.text.emplace_back("oiio:ColorSpace", spec.colorspace);
    }
    for (const auto& [name, value] : spec.attributes) {
        if (name == "png:compressionLevel" || name == "png:filter") {
            int number = 0;
            try {
                std::size_t used = 0;
                number = std::stoi(value, &used);
                if (used != value.size()) throw std::invalid_argument(value);
            } catch (const std::exception&) {
                error = "the attribute " + name + " is '" + value + "', not a number";
                return false;
            }
            // A filter mask with no filter of PNG's in it leaves libpng's choice (every filter, row by row).
            if (name == "png:compressionLevel") s.compressionLevel = std::clamp(number, 0, 9);
            else if ((number & PNG_ALL_FILTERS) != 0) s.filters = number & PNG_ALL_FILTERS;
        } else if (!name.empty() && name.find(':') == std::string::npos && name.size() < 80) {
            s.text.emplace_back(name, value);  // "Software", "Description": text chunks, as OpenImageIO writes them
        } else {
            error = "the PNG writer does not know the attribute '" + name + "'";
            return false;
        }
    }
    return true;
}

std::unique_ptr<ImageWriter> openPng(const std::filesystem::path& finalPath, const std::filesystem::path& temporary,
                                     const WriteSpec& spec, std::string& error) {
    Settings settings;
    if (!settingsOf(spec, settings, error)) return nullptr;
    auto writer = std::make_unique<PngWriter>(finalPath, temporary, spec);
    if (!writer->open(settings, error)) return nullptr;  // the writer removes what it made
    return writer;
}

const PngBackend kBackend{&openPng};

}  // namespace

extern "C" __attribute__((visibility("default"))) const mxkit::image::PngBackend* mxkit_png_backend_v1() { return &kBackend; }
