// Fuzz target: the lint pipeline exactly as mxlint runs it on one file — loading with the embedded
// libraries, every rule of every family (coverage checked for target cpu), suppression comments, and
// the report writers for each output format. The input is written to a scratch folder of its own (not a
// library folder, no .mxlint.json), so the library set is built once and every run lints the input alone.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>

#include "mxkit/lint/linter.h"
#include "mxkit/lint/report.h"

namespace fs = std::filesystem;
using namespace mxkit;

namespace {
const fs::path& file() {
    static fs::path path = [] {
        std::string pattern = (fs::temp_directory_path() / "mxkit-fuzz-lint.XXXXXX").string();
        if (!mkdtemp(pattern.data())) std::abort();
        static fs::path made = pattern;
        std::atexit([] { std::error_code ec; fs::remove_all(made, ec); });
        return fs::path(pattern) / "input.mtlx";
    }();
    return path;
}

lint::Linter& linter() {
    static std::unique_ptr<lint::Linter> made = [] {
        lint::LintOptions options;
        options.environmentSearchPath = false;
        options.useConfig = false;
        options.targets = {"cpu"};
        return std::make_unique<lint::Linter>(options);
    }();
    return *made;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    (void)linter();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    {
        std::ofstream out(file(), std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    lint::FileLint result = linter().lintFile(file());
    if (result.fatal) std::abort();  // a lone file with no configuration can always be linted
    lint::LintReport report{{file().string()}, result.findings};
    for (lint::ReportFormat format : {lint::ReportFormat::Text, lint::ReportFormat::Json,
                                      lint::ReportFormat::Sarif, lint::ReportFormat::Github}) {
        std::string text = lint::formatReport(report, format, true);
        if (text.empty() && (format == lint::ReportFormat::Json || format == lint::ReportFormat::Sarif)) std::abort();
    }
    (void)lint::formatStatistics(result.findings);
    return 0;
}
