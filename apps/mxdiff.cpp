// mxdiff: what a change to a node library breaks, and how much it changes the look (docs/mxdiff.md).

#include <algorithm>
#include <filesystem>
#include <fmt/core.h>

#include "common/cli.h"
#include "mxkit/diff/diff.h"
#include "mxkit/diff/documents.h"
#include "mxkit/diff/git.h"
#include "mxkit/diff/images.h"
#include "mxkit/diff/report.h"
#include "mxkit/io/writer.h"
#include "mxkit/library/default_libraries.h"

namespace fs = std::filesystem;
using namespace mxkit;

int main(int argc, char** argv) {
    mxkit::cli::prepareHeap();
    CLI::App app{"Compare two versions of a MaterialX node library: which changes break documents using it, and\n"
                 "how much the nodes whose implementation or defaults changed differ when evaluated.\n\n"
                 "  mxdiff OLD NEW              two .mtlx files or two library folders\n"
                 "  mxdiff --git REV [PATH]     PATH (default: the current folder) in the working tree against REV\n\n"
                 "Exit codes: 0 no breaking change, 1 breaking changes (or a look change above --max-look-delta),\n"
                 "2 bad usage or a version that cannot be read.",
                 "mxdiff"};
    std::vector<std::string> positional, documents, paths;
    std::string gitRevision, outputFile, format = "text", imagesDir;
    double maxLookDelta = 0.0;
    unsigned seed = 1;
    bool noLook = false, quiet = false, verbose = false, noColor = false, noDefaultLibraries = false;
    app.add_option("OLD NEW", positional, "The two versions (with --git: the working-tree path only)");
    app.add_option("--git", gitRevision, "Compare the working tree's PATH with its state at REV (read with git show)")->type_name("REV");
    app.add_option("-o,--output", outputFile, "Write the report to FILE (atomically) instead of stdout")->type_name("FILE");
    app.add_option("--format", format, "Report format")->check(CLI::IsMember({"text", "json", "sarif", "github"}));
    app.add_option("--documents", documents, "List the nodes and materials of these documents (files or folders) that a breaking or look change affects")
        ->type_name("PATH")->allow_extra_args(false);
    CLI::Option* maxLook = app.add_option("--max-look-delta", maxLookDelta, "Exit 1 when a look change's largest difference is above this")->type_name("X");
    app.add_flag("--no-look", noLook, "Compare interfaces only; evaluate nothing");
    app.add_option("--seed", seed, "Seed of the random sample points and input values (default 1)")->type_name("N");
    app.add_option("--images", imagesDir, "Bake before/after/difference thumbnails and a contact sheet into DIR")->type_name("DIR");
    app.add_option("--path", paths, "Add a search-path directory for --documents (repeatable)")->type_name("DIR")->allow_extra_args(false);
    app.add_flag("--no-default-libraries", noDefaultLibraries, "Evaluate without mxkit's embedded libraries (their cpu implementations)");
    app.add_flag("-q,--quiet", quiet, "Print only breaking changes (text) and no summary");
    app.add_flag("-v,--verbose", verbose, "Also print what could not be evaluated, and why");
    app.add_flag("--no-color", noColor, "Never colour the output (NO_COLOR in the environment does the same)");
    cli::addVersionFlag(app, "mxdiff");
    if (int rc = cli::parse(app, argc, argv); rc >= 0) return rc;

    auto usage = [](const std::string& message) {
        fmt::print(stderr, "mxdiff: error: {}\nRun 'mxdiff --help' for usage.\n", message);
        return cli::kExitUsage;
    };
    bool git = !gitRevision.empty();
    if (git && positional.size() > 1) return usage("with --git give one working-tree PATH, not two versions");
    if (!git && positional.size() != 2) return usage("give OLD and NEW (or --git REV [PATH])");
    bool limitLook = maxLook->count() > 0;
    if (limitLook && !(maxLookDelta >= 0.0)) return usage("--max-look-delta takes a number of at least 0");
    if (!imagesDir.empty() && noLook) return usage("--images needs the look comparison; leave out --no-look");
    std::error_code ec;
    for (const std::string& d : documents)
        if (!fs::exists(d, ec)) return usage("--documents '" + d + "' does not exist");
    for (const std::string& p : paths)
        if (!fs::is_directory(p, ec)) return usage("--path '" + p + "' is not a folder");
    bool color = cli::useColor(stderr, noColor);

    diff::VersionOptions versionOptions;
    versionOptions.useDefaultLibraries = !noDefaultLibraries;
    if (!noDefaultLibraries && !embeddedLibraryRoot() && !noLook)
        fmt::print(stderr, "mxdiff: warning: mxkit's embedded libraries are not found; nodes without their own cpu "
                           "implementation are not evaluated\n");

    std::optional<diff::TemporaryFolder> extracted;
    std::string oldPath, newPath, oldLabel, newLabel, oldShownAs;
    if (git) {
        newPath = positional.empty() ? std::string(".") : positional[0];
        if (!fs::exists(newPath, ec)) return usage("'" + newPath + "' does not exist");
        extracted.emplace();
        if (extracted->path().empty()) return usage("could not make a temporary folder");
        diff::Extracted at = diff::extractAtRevision(gitRevision, newPath, extracted->path());
        if (!at.error.empty()) return usage(at.error);
        oldPath = at.path.string();
        oldLabel = oldShownAs = at.shownAs;
        newLabel = newPath;
    } else {
        oldPath = oldLabel = positional[0];
        newPath = newLabel = positional[1];
    }

    Diagnostics problems;
    std::optional<diff::LibraryVersion> oldVersion = diff::loadVersion(oldPath, oldLabel, versionOptions, problems);
    std::optional<diff::LibraryVersion> newVersion = diff::loadVersion(newPath, newLabel, versionOptions, problems);
    if (oldVersion && !oldShownAs.empty()) oldVersion->shownAs = oldShownAs;
    for (Diagnostic& d : problems) {
        if (oldVersion) d.location = oldVersion->shown(d.location);
        if (d.severity == Severity::Error || verbose) cli::printDiagnostic(stderr, d, color);
    }
    if (!oldVersion || !newVersion) return cli::kExitUsage;

    diff::DiffOptions options;
    options.looks = !noLook;
    options.look.seed = seed;
    diff::DiffResult result = diff::compareLibraries(*oldVersion, *newVersion, options);
    if (verbose)
        for (const Diagnostic& d : result.notes) cli::printDiagnostic(stderr, d, color);

    if (!documents.empty()) {
        SearchPath searchPath;
        for (const std::string& p : paths) searchPath.addPath(p);
        searchPath.addEnvironmentFromProcess();
        std::vector<fs::path> documentPaths(documents.begin(), documents.end());
        for (const Diagnostic& d : diff::markAffected(result.changes, result.interface, *oldVersion, documentPaths, searchPath))
            cli::printDiagnostic(stderr, d, color);
    }

    if (!imagesDir.empty()) {
        diff::ImagesResult images = diff::writeLookImages(result.changes, result.largestAt, result.interface, *oldVersion, *newVersion, imagesDir);
        for (const Diagnostic& d : images.diagnostics) cli::printDiagnostic(stderr, d, color);
        if (hasErrors(images.diagnostics) && images.files.empty() &&
            std::any_of(result.changes.begin(), result.changes.end(), [](const diff::Change& c) { return c.kind == "look-changed"; }))
            return cli::kExitUsage;
        if (verbose) fmt::print(stderr, "mxdiff: wrote {} file(s) to {}\n", images.files.size(), imagesDir);
    }

    diff::DiffReport report{oldLabel, newLabel, result.changes};
    std::string text;
    if (format == "text") {
        diff::DiffReport shown = report;
        if (quiet)
            shown.changes.erase(std::remove_if(shown.changes.begin(), shown.changes.end(),
                                               [](const diff::Change& c) { return c.impact != diff::Impact::Breaking; }),
                                shown.changes.end());
        text = diff::formatReport(shown, diff::ReportFormat::Text, outputFile.empty() && cli::useColor(stdout, noColor));
    } else {
        diff::ReportFormat f = format == "json" ? diff::ReportFormat::Json : format == "sarif" ? diff::ReportFormat::Sarif
                                                                                                 : diff::ReportFormat::Github;
        text = diff::formatReport(report, f);
    }
    if (outputFile.empty()) {
        fmt::print("{}", text);
        std::fflush(stdout);
    } else if (auto error = writeFileAtomically(outputFile, text)) {
        fmt::print(stderr, "mxdiff: error: {}\n", error->message);
        return cli::kExitUsage;
    }

    diff::Summary summary = diff::summarize(result.changes);
    bool lookTooLarge = limitLook && std::any_of(result.changes.begin(), result.changes.end(), [&](const diff::Change& c) {
                            return c.lookDelta && *c.lookDelta > maxLookDelta;
                        });
    if (!quiet)
        fmt::print(stderr, "mxdiff: {} breaking, {} look, {} compatible change(s); {} nodedef(s) evaluated{}\n", summary.breaking,
                   summary.look, summary.compatible, result.evaluated,
                   lookTooLarge ? fmt::format(", a look change above {}", maxLookDelta) : std::string());
    return summary.breaking > 0 || lookTooLarge ? cli::kExitFindings : cli::kExitOk;
}
