#include "mxkit/diff/images.h"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "mxkit/bake/image_writer.h"
#include "mxkit/io/pending_files.h"
#include "mxkit/bake/tile_renderer.h"
#include "mxkit/diff/look.h"
#include "mxkit/image/image_io.h"

namespace mxkit::diff {
namespace {

// An RGB picture, row-major, the top row first.
struct Picture {
    int width = 0, height = 0;
    std::vector<float> rgb;
    float* at(int x, int y) { return &rgb[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3]; }
};

Picture blank(int width, int height, float grey) {
    Picture p;
    p.width = width;
    p.height = height;
    p.rgb.assign(std::size_t(width) * std::size_t(height) * 3, grey);
    return p;
}

// One output of a program over uv [0,1]², through the baker's tile renderer (texel centres, as mxbake).
std::optional<Picture> render(const eval::Program& program, const std::string& output, int size) {
    std::size_t index = program.outputs.size();
    for (std::size_t i = 0; i < program.outputs.size(); ++i)
        if (program.outputs[i].name == output) index = i;
    if (index == program.outputs.size()) return std::nullopt;
    Picture picture = blank(size, size, 0.0f);
    bake::RenderRequest request;
    request.program = &program;
    request.output = index;
    request.grid = {size, size, bake::kDefaultTileSize};
    bake::renderTiles(request, [&](const bake::Tile& tile) {
        for (int y = 0; y < tile.height; ++y)
            for (int x = 0; x < tile.width; ++x) {
                const float* texel = &tile.texels[(std::size_t(y) * std::size_t(request.grid.tileSize) + std::size_t(x)) *
                                                  std::size_t(tile.components)];
                float* out = picture.at(tile.x + x, tile.y + y);
                if (tile.components == 1) out[0] = out[1] = out[2] = texel[0];
                else
                    for (int c = 0; c < std::min(3, tile.components); ++c) out[c] = texel[c];
            }
        return true;
    });
    return picture;
}

image::SheetCell cellOf(const Picture& picture, std::string label) {
    image::SheetCell cell;
    cell.label = std::move(label);
    cell.picture.width = picture.width;
    cell.picture.height = picture.height;
    cell.picture.channels = 3;
    cell.picture.pixels = picture.rgb;
    return cell;
}

// Writes an 8-bit PNG through the baker's image writer, tile by tile, to a pending (temporary) file.
bool writePng(PendingFiles& pending, const std::filesystem::path& destination, Picture picture, std::string& error) {
    for (float& v : picture.rgb) v = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
    bake::ImageSpecification spec;
    spec.width = picture.width;
    spec.height = picture.height;
    spec.channels = 3;
    bake::ImageWriter writer;
    if (!writer.open(pending.reserve(destination), spec, error)) return false;
    bake::TileGrid grid{picture.width, picture.height, spec.tileSize};
    for (int index = 0; index < grid.count(); ++index) {
        bake::Tile tile;
        tile.index = index;
        bake::placeTile(grid, tile, 3);
        for (int y = 0; y < tile.height; ++y)
            std::copy_n(picture.at(tile.x, tile.y + y), std::size_t(tile.width) * 3,
                        &tile.texels[std::size_t(y) * std::size_t(grid.tileSize) * 3]);
        if (!writer.write(tile, error)) return false;
    }
    return writer.close(error);
}

std::string fileSafe(std::string name) {
    for (char& c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
    return name;
}

}  // namespace

ImagesResult writeLookImages(const std::vector<Change>& changes, const std::map<std::string, InputValues>& largestAt,
                             const InterfaceDiff& interface, const LibraryVersion& oldVersion, const LibraryVersion& newVersion,
                             const std::filesystem::path& folder, const ImageOptions& options) {
    ImagesResult result;
    auto problem = [&](std::string message) {
        Diagnostic d;
        d.code = "diff/images";
        d.message = std::move(message);
        result.diagnostics.push_back(std::move(d));
    };
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (!std::filesystem::is_directory(folder, ec)) {
        problem("cannot make the folder '" + folder.string() + "'");
        return result;
    }
    const int size = options.size, gap = 4;
    struct Row {
        const Change* change;
        Picture before, after, difference;
        float scale;
    };
    std::vector<Row> rows;
    for (const Change& c : changes) {
        if (c.kind != "look-changed" || int(rows.size()) >= options.maxRows) continue;
        const NodeDef* n = newVersion.evaluation.nodeDef(c.nodedef);
        auto m = interface.matched.find(c.nodedef);
        const NodeDef* o = m == interface.matched.end() ? nullptr : oldVersion.evaluation.nodeDef(m->second);
        if (!n || !o) continue;
        std::string output = c.element.substr(c.element.rfind('/') + 1);
        std::string type = newVersion.evaluation.outputType(*n), why;
        auto values = largestAt.find(c.element);
        const InputValues inputs = values == largestAt.end() ? InputValues{} : values->second;
        std::optional<eval::Program> before = compileProbe(oldVersion, *o, type, inputs, why);
        std::optional<eval::Program> after = before ? compileProbe(newVersion, *n, type, inputs, why) : std::nullopt;
        std::optional<Picture> pb = after ? render(*before, output, size) : std::nullopt;
        std::optional<Picture> pa = pb ? render(*after, output, size) : std::nullopt;
        if (!pa) {
            problem(fmt::format("{}: no thumbnail: {}", c.element, why.empty() ? "no such output" : why));
            continue;
        }
        Picture difference = blank(size, size, 0.0f);
        float largest = 0.0f;
        for (std::size_t i = 0; i < difference.rgb.size(); ++i) {
            difference.rgb[i] = std::abs(pa->rgb[i] - pb->rgb[i]);
            if (std::isfinite(difference.rgb[i])) largest = std::max(largest, difference.rgb[i]);
        }
        float scale = largest > 0.0f ? 1.0f / largest : 1.0f;
        for (float& v : difference.rgb) v *= scale;
        rows.push_back({&c, std::move(*pb), std::move(*pa), std::move(difference), scale});
    }
    if (rows.empty()) return result;

    PendingFiles pending;
    std::string error;
    std::string index = "# mxdiff look changes\n\nEach nodedef over uv [0,1]² with the inputs that differ most, OLD | NEW | difference "
                        "(scaled so that its largest component is white); contact_sheet.png has one row per change.\n\n"
                        "| row | output | look_delta | before | after | difference (scale) |\n| --- | --- | --- | --- | --- | --- |\n";
    image::ContactSheet sheet;
    sheet.cellSize = size;
    sheet.gap = gap;
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const Row& row = rows[r];
        std::string stem = fileSafe(row.change->element);
        const std::pair<const char*, const Picture*> parts[] = {{"before", &row.before}, {"after", &row.after}, {"difference", &row.difference}};
        std::vector<image::SheetCell>& line = sheet.rows.emplace_back();
        for (std::size_t k = 0; k < 3; ++k) {
            std::filesystem::path file = folder / (stem + "_" + parts[k].first + ".png");
            if (!writePng(pending, file, *parts[k].second, error)) {
                problem(fmt::format("{}: {}", file.string(), error));
                result.files.clear();
                return result;  // nothing is kept: the pending files are discarded
            }
            result.files.push_back(file);
            line.push_back(cellOf(*parts[k].second, k == 0 ? row.change->element + " before" : parts[k].first));
        }
        index += fmt::format("| {} | `{}` | {:.6g} | ![]({}_before.png) | ![]({}_after.png) | ![]({}_difference.png) x{:.4g} |\n",
                             r + 1, row.change->element, row.change->lookDelta.value_or(0.0), stem, stem, stem, row.scale);
    }
    std::filesystem::path sheetFile = folder / "contact_sheet.png";
    if (image::SheetResult written = image::writeContactSheet(sheet, pending.reserve(sheetFile)); !written.error.empty()) {
        problem(fmt::format("{}: {}", sheetFile.string(), written.error));
        result.files.clear();
        return result;
    }
    result.files.push_back(sheetFile);
    std::filesystem::path indexFile = folder / "index.md";
    if (std::optional<Diagnostic> failed = pending.writeText(indexFile, index)) {
        result.diagnostics.push_back(*failed);
        result.files.clear();
        return result;
    }
    result.files.push_back(indexFile);
    if (std::optional<Diagnostic> failed = pending.commit()) {
        result.diagnostics.push_back(*failed);
        result.files.clear();
    }
    return result;
}

}  // namespace mxkit::diff
