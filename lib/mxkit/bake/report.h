#pragma once
// The JSON report of a bake (--report; schemas/bake-report.schema.json): per output its material and
// input, and either the image written (path, size, UDIM, colorspace, seconds) or the constant it folded to;
// then the diagnostics and the overall status.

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
