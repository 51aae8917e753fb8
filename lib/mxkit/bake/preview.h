#pragma once
// mxbake --preview: one contact sheet of the images a bake wrote (docs/mxbake.md, "Preview"), drawn by the
// contact-sheet function mxdiff --images uses too (image/image_io.h, writeContactSheet).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mxkit/eval/colorspace.h"

namespace mxkit::bake {

inline constexpr int kPreviewCellSize = 256;

struct PreviewImage {
    std::string label;
    std::filesystem::path file;  // the image as written (its temporary, before the bake renames it into place)
    // For half and float colour images, which hold linear working-space values: the working space to sRGB.
    // Integer images are shown as stored (sRGB colour, encoded normals, data).
    std::optional<eval::ColorTransform> toDisplay;
};

// One line of the sheet (wrapping after 10 pictures): an output's UDIM tiles, or the coverage masks.
using PreviewRow = std::vector<PreviewImage>;

// Whether `preview` can name the sheet: a .png, not a folder, in an existing folder or in `bakeFolder` (the
// folder the bake writes its images to, which it creates). The message when not.
std::optional<std::string> checkPreviewPath(const std::filesystem::path& preview, const std::filesystem::path& bakeFolder);

// Reads back every image as a thumbnail, takes it to display values (toDisplay, clamped to [0, 1]) and writes
// the sheet to `file` as an 8-bit PNG. `labelled` says whether a font was found for the labels.
std::optional<std::string> writePreview(const std::vector<PreviewRow>& rows, const std::filesystem::path& file, bool& labelled);

}  // namespace mxkit::bake
