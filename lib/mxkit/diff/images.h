#pragma once
// --images: before, after and difference thumbnails of each look change, and one contact sheet, for a pull
// request comment.

#include <filesystem>
#include <vector>

#include "mxkit/diff/change.h"
#include "mxkit/diff/interface.h"
#include "mxkit/diff/look.h"
#include "mxkit/diff/version.h"
#include "mxkit/model/diagnostic.h"

namespace mxkit::diff {

struct ImageOptions {
    int size = 128;   // thumbnail width and height, texels
    int maxRows = 64; // look changes on the contact sheet
};

struct ImagesResult {
    std::vector<std::filesystem::path> files;  // everything written, the contact sheet and index.md last
    Diagnostics diagnostics;                   // what could not be written, or drawn
};

// For each look-changed output: the nodedef, with the input values that gave its largest difference
// (`largestAt`, DiffResult::largestAt; its defaults where none are given), baked over uv [0,1]² in OLD and in NEW
// (<nodedef>_<output>_before.png, _after.png) and their absolute difference scaled so that its largest
// component is white (_difference.png); then contact_sheet.png (one row per change: before, after,
// difference; image::writeContactSheet) and index.md (a table naming each row, with its look_delta and the difference's scale).
// All files are written, or none (an existing DIR keeps its other files). Values are shown linear,
// clamped to [0, 1]: float and integer as grey, vector2 as red and green, 3 or 4 components as RGB.
ImagesResult writeLookImages(const std::vector<Change>& changes, const std::map<std::string, InputValues>& largestAt,
                             const InterfaceDiff& interface, const LibraryVersion& oldVersion, const LibraryVersion& newVersion,
                             const std::filesystem::path& folder, const ImageOptions& options = {});

}  // namespace mxkit::diff
