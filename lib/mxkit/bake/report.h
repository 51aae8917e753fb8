#pragma once
// The JSON report of a bake (--report; schemas/bake-report.schema.json): per output its material and
// input, and either the image written (path, size, UDIM, colorspace, seconds, coverage) or the constant it
// folded to; the same grouped by output (its tiles with their coverage, its time); the coverage masks and
// the preview; then the diagnostics, the missing textures and the overall status.

#include <string>

#include "mxkit/bake/baker.h"

namespace mxkit::bake {

struct ReportContext {
    std::string document;  // the baked file as given
    std::string tool;      // "mxbake 0.1.0"
    double seconds = 0.0;  // the whole bake
    int threads = 0;
};

std::string formatBakeReport(const BakeResult& result, const ReportContext& context);

}  // namespace mxkit::bake
