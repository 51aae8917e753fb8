#include "mxkit/lint.h"

#include "mxkit/api_error.h"
#include "mxkit/library/default_libraries.h"
#include "mxkit/lint/linter.h"
#include "mxkit/lint/project.h"

namespace mxkit {
namespace {

lint::LintOptions lintOptionsOf(const LintSettings& settings) {
    lint::LintOptions options;
    options.paths = settings.libraries.searchPaths;
    options.libraries = settings.libraries.folders;
    options.useDefaultLibraries = settings.libraries.useDefaultLibraries;
    options.environmentSearchPath = settings.libraries.environmentSearchPath;
    options.select = settings.select;
    options.ignore = settings.ignore;
    options.targets = settings.targets;
    options.useConfig = settings.useConfig;
    options.configFile = settings.configFile;
    options.warningsAsErrors = settings.warningsAsErrors;
    return options;
}

// The libraries missing stop a lint run, as they stop mxlint: every node would be reported unknown.
std::optional<Diagnostic> librariesMissing(const LibrarySettings& settings) {
    if (!settings.useDefaultLibraries) return std::nullopt;
    LibraryRootSearch search = findEmbeddedLibraryRoot();
    if (search.root) return std::nullopt;
    return apiError("library/no-embedded-root", librariesNotFoundMessage(search));
}

void collect(LintReport& report, lint::FileLint&& lint) {
    if (lint.fatal && !report.fatal) report.fatal = std::move(lint.fatal);
    for (lint::Finding& f : lint.findings) report.findings.push_back({std::move(f.diagnostic), std::move(f.element)});
}

}  // namespace

// ---- Lint

std::size_t LintReport::errors() const {
    std::size_t n = 0;
    for (const LintFinding& f : findings) n += f.diagnostic.severity == Severity::Error;
    return n;
}

std::size_t LintReport::warnings() const {
    std::size_t n = 0;
    for (const LintFinding& f : findings) n += f.diagnostic.severity == Severity::Warning;
    return n;
}

LintReport lintFiles(const std::vector<std::filesystem::path>& paths, const LintSettings& settings) {
    LintReport report;
    if ((report.fatal = librariesMissing(settings.libraries))) return report;
    lint::Linter linter(lintOptionsOf(settings));
    // The files mxlint would lint for the same paths: one answer (lint/project.h), exclusions included.
    lint::CollectOptions gather;
    gather.root = lint::findProjectRoot(settings.configFile, settings.useConfig).folder;
    if (settings.useConfig) gather.configFor = [&linter](const std::filesystem::path& p) { return linter.configFor(p); };
    std::vector<std::string> inputs;
    for (const std::filesystem::path& p : paths) inputs.push_back(p.string());
    lint::Collected collected = lint::collectFiles(inputs, gather);
    if (collected.error) {
        report.fatal = std::move(collected.error);
        return report;
    }
    for (lint::FileLint& lint : linter.lintFiles(collected.files, settings.threads)) collect(report, std::move(lint));
    for (const std::filesystem::path& package : collected.packages) collect(report, linter.lintPackage(package));
    if (report.fatal) report.findings.clear();
    return report;
}

LintReport lintString(std::string_view text, const std::filesystem::path& file, const LintSettings& settings) {
    LintReport report;
    if ((report.fatal = librariesMissing(settings.libraries))) return report;
    lint::Linter linter(lintOptionsOf(settings));
    collect(report, linter.lintText(file, text));
    if (report.fatal) report.findings.clear();
    return report;
}

}  // namespace mxkit
