#include "mxkit/bake/preview.h"

#include <algorithm>
#include <cctype>

#include "mxkit/image/image_io.h"

namespace mxkit::bake {

namespace {
// A folder's absolute spelling without "." or ".." steps or a trailing '/', so that two spellings compare equal.
std::filesystem::path folderKey(const std::filesystem::path& folder) {
    std::error_code ec;
    std::filesystem::path key = std::filesystem::absolute(folder, ec).lexically_normal();
    return key.has_filename() ? key : key.parent_path();
}
}  // namespace

std::optional<std::string> checkPreviewPath(const std::filesystem::path& preview, const std::filesystem::path& bakeFolder) {
    std::string extension = preview.extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (extension != ".png") return "--preview '" + preview.string() + "' must name a .png file (the contact sheet is a PNG)";
    std::error_code ec;
    if (std::filesystem::is_directory(preview, ec)) return "--preview '" + preview.string() + "' is a folder, not a .png file";
    const std::filesystem::path folder = preview.parent_path().empty() ? std::filesystem::path(".") : preview.parent_path();
    if (!std::filesystem::is_directory(folder, ec) && folderKey(folder) != folderKey(bakeFolder))
        return "--preview '" + preview.string() + "': the folder '" + folder.string() + "' does not exist";
    return std::nullopt;
}

namespace {

// The thumbnail's first three channels through `transform`: interleaved texels to the component-major
// layout applyColorTransform takes, and back.
void toDisplay(image::Image& picture, const eval::ColorTransform& transform) {
    if (picture.channels < 3 || transform.isIdentity) return;
    const int count = picture.width * picture.height;
    std::vector<float> planes(std::size_t(count) * 3);
    for (int i = 0; i < count; ++i)
        for (int c = 0; c < 3; ++c) planes[std::size_t(c) * std::size_t(count) + std::size_t(i)] = picture.pixels[std::size_t(i) * std::size_t(picture.channels) + std::size_t(c)];
    eval::applyColorTransform(transform, planes.data(), planes.data(), 3, count, count);
    for (int i = 0; i < count; ++i)
        for (int c = 0; c < 3; ++c) picture.pixels[std::size_t(i) * std::size_t(picture.channels) + std::size_t(c)] = planes[std::size_t(c) * std::size_t(count) + std::size_t(i)];
}

}  // namespace

std::optional<std::string> writePreview(const std::vector<PreviewRow>& rows, const std::filesystem::path& file, bool& labelled) {
    image::ContactSheet sheet;
    sheet.cellSize = kPreviewCellSize;
    for (const PreviewRow& row : rows) {
        std::vector<image::SheetCell>& line = sheet.rows.emplace_back();
        for (const PreviewImage& shown : row) {
            image::ReadResult read = image::readThumbnail(shown.file, kPreviewCellSize);
            if (!read.image) return "cannot read back '" + shown.label + "' for the preview: " + read.error;
            if (shown.toDisplay) toDisplay(*read.image, *shown.toDisplay);
            line.push_back(image::SheetCell{shown.label, std::move(*read.image)});
        }
    }
    image::SheetResult written = image::writeContactSheet(sheet, file);
    labelled = written.labelled;
    if (!written.error.empty()) return written.error;
    return std::nullopt;
}

}  // namespace mxkit::bake
