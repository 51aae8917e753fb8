#include "mipmapped_input.h"

#include <OpenImageIO/half.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <vector>

namespace mxkit::oiio {

const OIIO::ImageSpec& straightAlpha() {
    static const OIIO::ImageSpec config = [] {
        OIIO::ImageSpec c;
        c.attribute("oiio:UnassociatedAlpha", 1);
        return c;
    }();
    return config;
}
namespace {

constexpr int kTile = 64;
// Level 3 and coarser (at most 1/64 of the full level's texels) are kept whole once made; levels 1 and 2
// are made a tile at a time.
constexpr int kSmallLevel = 3;

// The file's values as floats, as OpenImageIO converts them (unsigned integers to [0, 1]), with the common
// types done here: OpenImageIO's general conversion costs more than decoding the file.
void toFloat(OIIO::TypeDesc format, const unsigned char* in, float* out, int count) {
    const auto n = static_cast<std::size_t>(count);
    if (format == OIIO::TypeDesc::UINT8) {
        for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<float>(in[i]) * (1.0f / 255.0f);
    } else if (format == OIIO::TypeDesc::UINT16) {
        const auto* v = reinterpret_cast<const std::uint16_t*>(in);
        for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<float>(v[i]) * (1.0f / 65535.0f);
    } else if (format == OIIO::TypeDesc::HALF) {
        const auto* v = reinterpret_cast<const half*>(in);
        for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<float>(v[i]);
    } else if (format == OIIO::TypeDesc::FLOAT) {
        std::memcpy(out, in, n * sizeof(float));
    } else {
        OIIO::convert_pixel_values(format, in, OIIO::TypeFloat, out, count);
    }
}

int levelCount(int width, int height) {
    int n = 1;
    while (width > 1 || height > 1) {
        width = std::max(1, width / 2);
        height = std::max(1, height / 2);
        ++n;
    }
    return n;
}

// Texel i of a level made from one `from` texels wide averages texels [first(i), end(i)) of it: 2i and
// 2i + 1, and for the last of an odd width also the one left over.
int spanBegin(int i) { return 2 * i; }
int spanEnd(int i, int to, int from) { return i == to - 1 ? from : std::min(from, 2 * i + 2); }

// Adds to out[i - outFirst] (i in [outFirst, outEnd), a level `to` texels wide) the average of the texels
// of one row of the level above (`from` wide) that texel i spans; `row` starts at texel rowFirst.
void averageColumns(const float* row, int rowFirst, float* out, int outFirst, int outEnd, int to, int from, int nch) {
    for (int i = outFirst; i < outEnd; ++i) {
        const int b = spanBegin(i), e = spanEnd(i, to, from);
        const float weight = 1.0f / static_cast<float>(e - b);
        for (int c = 0; c < nch; ++c) {
            float s = 0.0f;
            for (int k = b; k < e; ++k) s += row[static_cast<std::size_t>((k - rowFirst) * nch + c)];
            out[static_cast<std::size_t>((i - outFirst) * nch + c)] += s * weight;
        }
    }
}

class MipMappedInput final : public OIIO::ImageInput {
public:
    const char* format_name() const override { return "mxkit-mipmapped"; }
    int current_subimage() const override { return subimage_; }
    int current_miplevel() const override { return miplevel_; }

    bool open(const std::string& name, OIIO::ImageSpec& newspec) override {
        source_ = OIIO::ImageInput::open(name, &straightAlpha());
        if (!source_) {
            errorfmt("{}", OIIO::geterror());
            return false;
        }
        int count = 0;
        while (source_->seek_subimage(count, 0)) ++count;
        subimages_.resize(static_cast<std::size_t>(count));
        for (int s = 0; s < count; ++s) {
            Subimage& sub = subimages_[static_cast<std::size_t>(s)];
            sub.base = source_->spec(s, 0);
            sub.format = sub.base.channelformats.empty() ? sub.base.format : OIIO::TypeDesc(OIIO::TypeDesc::FLOAT);
            sub.pixelBytes = sub.format.size() * static_cast<std::size_t>(sub.base.nchannels);
            const int n = levelCount(sub.base.width, sub.base.height);
            int w = sub.base.width, h = sub.base.height;
            for (int m = 0; m < n; ++m) {
                sub.levels.push_back(Level{w, h, {}, false});
                w = std::max(1, w / 2);
                h = std::max(1, h / 2);
            }
        }
        if (!seek_subimage(0, 0)) return false;
        newspec = m_spec;
        return true;
    }

    bool close() override {
        source_.reset();
        subimages_.clear();
        band_ = Band{};
        return true;
    }

    bool seek_subimage(int subimage, int miplevel) override {
        if (subimage < 0 || subimage >= static_cast<int>(subimages_.size())) return false;
        const Subimage& sub = subimages_[static_cast<std::size_t>(subimage)];
        if (miplevel < 0 || miplevel >= static_cast<int>(sub.levels.size())) return false;
        const Level& level = sub.levels[static_cast<std::size_t>(miplevel)];
        m_spec = sub.base;
        m_spec.width = m_spec.full_width = level.width;
        m_spec.height = m_spec.full_height = level.height;
        m_spec.tile_width = m_spec.tile_height = kTile;
        m_spec.tile_depth = 1;
        m_spec.format = sub.format;
        m_spec.channelformats.clear();
        subimage_ = subimage;
        miplevel_ = miplevel;
        return true;
    }

    bool read_native_scanline(int, int, int, int, void*) override {
        errorfmt("mxkit-mipmapped: the image is tiled");
        return false;
    }

    bool read_native_tile(int subimage, int miplevel, int x, int y, int /*z*/, void* data) override {
        std::lock_guard<std::mutex> hold(mutex_);
        if (subimage < 0 || subimage >= static_cast<int>(subimages_.size())) return false;
        Subimage& sub = subimages_[static_cast<std::size_t>(subimage)];
        if (miplevel < 0 || miplevel >= static_cast<int>(sub.levels.size())) return false;
        const Level& level = sub.levels[static_cast<std::size_t>(miplevel)];
        const int rows = std::min(kTile, level.height - y), cols = std::min(kTile, level.width - x);
        if (rows <= 0 || cols <= 0) return false;
        const std::size_t pb = sub.pixelBytes;
        auto* out = static_cast<unsigned char*>(data);
        std::memset(out, 0, pb * kTile * kTile);
        if (miplevel == 0) {
            if (!readRows(subimage, y, rows)) return false;
            for (int r = 0; r < rows; ++r)
                std::memcpy(out + pb * static_cast<std::size_t>(r * kTile),
                            band_.row(y + r, sub.base.width, pb) + pb * static_cast<std::size_t>(x), pb * static_cast<std::size_t>(cols));
            return true;
        }
        if (miplevel < kSmallLevel) return makeTile(subimage, miplevel, x, y, cols, rows, out);
        if (!level.made && !makeSmallLevels(subimage)) return false;
        for (int r = 0; r < rows; ++r)
            std::memcpy(out + pb * static_cast<std::size_t>(r * kTile),
                        level.pixels.data() + pb * (static_cast<std::size_t>(y + r) * static_cast<std::size_t>(level.width) + static_cast<std::size_t>(x)),
                        pb * static_cast<std::size_t>(cols));
        return true;
    }

private:
    struct Level {
        int width = 0, height = 0;
        std::vector<unsigned char> pixels;  // in the subimage's format; only for a level that is made
        bool made = false;
    };
    struct Subimage {
        OIIO::ImageSpec base;  // the file's own
        OIIO::TypeDesc format;
        std::size_t pixelBytes = 0;
        std::vector<Level> levels;
    };
    // Full-width rows [first, end) of one subimage's full-resolution level, as the file gives them.
    struct Band {
        int subimage = -1, first = 0, end = 0;
        std::vector<unsigned char> pixels;
        const unsigned char* row(int y, int width, std::size_t pb) const {
            return pixels.data() + pb * static_cast<std::size_t>(y - first) * static_cast<std::size_t>(width);
        }
    };

    // Makes band_ hold rows [y, y + count) of the subimage: a scanline file's next 64 rows from y, a tiled
    // file's rows of the tiles those rows are in.
    bool readRows(int subimage, int y, int count) {
        if (band_.subimage == subimage && band_.first <= y && y + count <= band_.end) return true;
        const Subimage& sub = subimages_[static_cast<std::size_t>(subimage)];
        const OIIO::ImageSpec& spec = sub.base;
        int first = y, end = std::min(spec.height, y + std::max(count, kTile));
        if (spec.tile_width > 0) {
            const int th = std::max(1, spec.tile_height);
            first = y / th * th;
            end = std::min(spec.height, (y + count + th - 1) / th * th);
        }
        band_.subimage = -1;
        band_.pixels.resize(sub.pixelBytes * static_cast<std::size_t>(end - first) * static_cast<std::size_t>(spec.width));
        const bool ok = spec.tile_width > 0
                            ? source_->read_tiles(subimage, 0, 0, spec.width, first, end, 0, 1, 0, spec.nchannels,
                                                  sub.format, band_.pixels.data())
                            : source_->read_scanlines(subimage, 0, first, end, 0, 0, spec.nchannels, sub.format,
                                                      band_.pixels.data());
        if (!ok) {
            errorfmt("{}", source_->geterror());
            return false;
        }
        band_.subimage = subimage;
        band_.first = first;
        band_.end = end;
        return true;
    }

    // A tile of level 1 or 2, from the block of full-resolution texels it averages (at most 256 x 256, and
    // the odd rows and columns folded in at the edges): those levels are a quarter and a sixteenth of the
    // file, too much to keep whole for a large one. Tiles of one row share the band of rows they read.
    bool makeTile(int subimage, int miplevel, int x, int y, int cols, int rows, unsigned char* out) {
        const Subimage& sub = subimages_[static_cast<std::size_t>(subimage)];
        const int nch = sub.base.nchannels;
        // The texel ranges of each level the tile is made from, up to the full-resolution one.
        std::vector<std::array<int, 4>> range(static_cast<std::size_t>(miplevel) + 1);  // x0, x1, y0, y1
        range[static_cast<std::size_t>(miplevel)] = {x, x + cols, y, y + rows};
        for (int m = miplevel; m > 0; --m) {
            const Level& level = sub.levels[static_cast<std::size_t>(m)];
            const Level& above = sub.levels[static_cast<std::size_t>(m - 1)];
            const auto& r = range[static_cast<std::size_t>(m)];
            range[static_cast<std::size_t>(m - 1)] = {spanBegin(r[0]), spanEnd(r[1] - 1, level.width, above.width),
                                                      spanBegin(r[2]), spanEnd(r[3] - 1, level.height, above.height)};
        }
        const auto& full = range[0];
        if (!readRows(subimage, full[2], full[3] - full[2])) return false;
        std::vector<float> block(static_cast<std::size_t>(full[1] - full[0]) * static_cast<std::size_t>(full[3] - full[2]) *
                                 static_cast<std::size_t>(nch));
        const std::size_t pb = sub.pixelBytes;
        for (int r = full[2]; r < full[3]; ++r)
            toFloat(sub.format, band_.row(r, sub.base.width, pb) + pb * static_cast<std::size_t>(full[0]),
                    block.data() + static_cast<std::size_t>(r - full[2]) * static_cast<std::size_t>(full[1] - full[0]) *
                                       static_cast<std::size_t>(nch),
                    (full[1] - full[0]) * nch);
        for (int m = 1; m <= miplevel; ++m) {
            const Level& level = sub.levels[static_cast<std::size_t>(m)];
            const Level& above = sub.levels[static_cast<std::size_t>(m - 1)];
            const auto& in = range[static_cast<std::size_t>(m - 1)];
            const auto& to = range[static_cast<std::size_t>(m)];
            const int inWidth = in[1] - in[0], width = to[1] - to[0];
            std::vector<float> next(static_cast<std::size_t>(width) * static_cast<std::size_t>(to[3] - to[2]) *
                                    static_cast<std::size_t>(nch), 0.0f);
            for (int j = to[2]; j < to[3]; ++j) {
                float* dst = next.data() + static_cast<std::size_t>(j - to[2]) * static_cast<std::size_t>(width * nch);
                const int rb = spanBegin(j), re = spanEnd(j, level.height, above.height);
                for (int row = rb; row < re; ++row) {
                    const float* src = block.data() + static_cast<std::size_t>(row - in[2]) * static_cast<std::size_t>(inWidth * nch);
                    averageColumns(src, in[0], dst, to[0], to[1], level.width, above.width, nch);
                }
                for (int k = 0; k < width * nch; ++k) dst[k] /= static_cast<float>(re - rb);
            }
            block = std::move(next);
        }
        for (int r = 0; r < rows; ++r)
            OIIO::convert_pixel_values(OIIO::TypeFloat, block.data() + static_cast<std::size_t>(r * cols * nch), sub.format,
                                       out + pb * static_cast<std::size_t>(r * kTile), cols * nch);
        return true;
    }

    // Levels kSmallLevel and coarser, in one pass down the full-resolution rows averaging level by level.
    bool makeSmallLevels(int subimage) {
        Subimage& sub = subimages_[static_cast<std::size_t>(subimage)];
        const int nch = sub.base.nchannels;
        const int count = static_cast<int>(sub.levels.size());
        for (int m = kSmallLevel; m < count; ++m) {
            Level& l = sub.levels[static_cast<std::size_t>(m)];
            l.pixels.assign(sub.pixelBytes * static_cast<std::size_t>(l.width) * static_cast<std::size_t>(l.height), 0);
        }
        // Per level 1 .. count - 1: the sum of the rows of its current row so far, and which row that is.
        struct Reduction {
            std::vector<float> sum;
            int row = 0, rowsIn = 0;
        };
        std::vector<Reduction> reductions(static_cast<std::size_t>(count));
        for (int m = 1; m < count; ++m)
            reductions[static_cast<std::size_t>(m)].sum.assign(
                static_cast<std::size_t>(sub.levels[static_cast<std::size_t>(m)].width) * static_cast<std::size_t>(nch), 0.0f);
        std::vector<float> in(static_cast<std::size_t>(sub.base.width) * static_cast<std::size_t>(nch));

        // Feeds one finished row of level m - 1 (floats) into level m, and on down when a row of m is done.
        auto feed = [&](auto& self, int m, const float* row) -> void {
            const Level& above = sub.levels[static_cast<std::size_t>(m - 1)];
            const Level& level = sub.levels[static_cast<std::size_t>(m)];
            Reduction& r = reductions[static_cast<std::size_t>(m)];
            averageColumns(row, 0, r.sum.data(), 0, level.width, level.width, above.width, nch);
            ++r.rowsIn;
            if (r.rowsIn < spanEnd(r.row, level.height, above.height) - spanBegin(r.row)) return;
            for (float& v : r.sum) v /= static_cast<float>(r.rowsIn);
            if (m >= kSmallLevel) {
                Level& kept = sub.levels[static_cast<std::size_t>(m)];
                OIIO::convert_pixel_values(OIIO::TypeFloat, r.sum.data(), sub.format,
                                           kept.pixels.data() + sub.pixelBytes * static_cast<std::size_t>(r.row) *
                                                                    static_cast<std::size_t>(level.width),
                                           level.width * nch);
            }
            if (m + 1 < count) self(self, m + 1, r.sum.data());
            std::fill(r.sum.begin(), r.sum.end(), 0.0f);
            r.rowsIn = 0;
            ++r.row;
        };

        const std::size_t pb = sub.pixelBytes;
        for (int y = 0; y < sub.base.height; y += kTile) {
            const int rows = std::min(kTile, sub.base.height - y);
            if (!readRows(subimage, y, rows)) return false;
            for (int k = 0; k < rows; ++k) {
                toFloat(sub.format, band_.row(y + k, sub.base.width, pb), in.data(), sub.base.width * nch);
                feed(feed, 1, in.data());
            }
        }
        for (int m = kSmallLevel; m < count; ++m) sub.levels[static_cast<std::size_t>(m)].made = true;
        return true;
    }

    std::unique_ptr<OIIO::ImageInput> source_;
    std::vector<Subimage> subimages_;
    Band band_;
    std::mutex mutex_;
    int subimage_ = 0, miplevel_ = 0;
};

}  // namespace

bool wantsMipLevels(OIIO::ImageInput& in, int subimage) {
    const OIIO::ImageSpec spec = in.spec(subimage, 0);
    if (spec.deep || spec.depth > 1 || spec.x != 0 || spec.y != 0 || spec.full_x != 0 || spec.full_y != 0 ||
        spec.full_width != spec.width || spec.full_height != spec.height)
        return false;
    if (spec.width <= 1 && spec.height <= 1) return false;
    const bool mipmapped = in.seek_subimage(subimage, 1);
    in.seek_subimage(subimage, 0);
    return !mipmapped;
}

OIIO::ImageInput* createMipMappedInput() { return new MipMappedInput; }

}  // namespace mxkit::oiio
