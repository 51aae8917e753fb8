// mxlint: validate and lint MaterialX documents and node libraries.
//
// This version checks that each document can be read: XML syntax, encoding, XInclude problems (missing,
// cyclic) and unreadable files. The lint rules (spec/, naming/, layout/ ...) arrive with the mxlint issue.

#include <algorithm>
#include <filesystem>
#include <fmt/core.h>

#include "common/cli.h"
#include "mxkit/library/default_libraries.h"
#include "mxkit/resolve/loader.h"

namespace fs = std::filesystem;
using namespace mxkit;

int main(int argc, char** argv) {
    CLI::App app{"Validate MaterialX documents: reads each file with its XIncludes and reports every problem\n"
                 "with file:line:col.\n\n"
                 "Not yet in this version: the lint rules (naming, layout, spec checks), --format json/sarif,\n"
                 "--config, --fix and baselines. Today mxlint reports read errors only: XML syntax, encoding,\n"
                 "XInclude problems and unreadable files.",
                 "mxlint"};
    std::vector<std::string> inputs, paths, libraries;
    bool quiet = false, verbose = false, noColor = false, noDefaultLibraries = false, printSearchPath = false;
    app.add_option("PATH", inputs, "Files and folders to check (folders are searched for *.mtlx)");
    app.add_option("--path", paths, "Add a search-path directory (repeatable; searched first)")->type_name("DIR")->allow_extra_args(false);
    app.add_option("--library", libraries, "Add a library root folder (repeatable)")->type_name("DIR")->allow_extra_args(false);
    app.add_flag("--no-default-libraries", noDefaultLibraries, "Do not use mxkit's embedded libraries");
    app.add_flag("--print-search-path", printSearchPath, "Print the effective search path, in order, and exit");
    app.add_flag("-q,--quiet", quiet, "Print nothing but errors");
    app.add_flag("-v,--verbose", verbose, "Also print notes (constructs accepted leniently) and each file read");
    app.add_flag("--no-color", noColor, "Never colour the output (NO_COLOR in the environment does the same)");
    cli::addVersionFlag(app, "mxlint");
    if (int rc = cli::parse(app, argc, argv); rc >= 0) return rc;

    SearchPath searchPath;
    for (const std::string& p : paths) searchPath.addPath(p);
    searchPath.addEnvironmentFromProcess();
    for (const std::string& l : libraries) searchPath.addLibraryRoot(l);
    if (!noDefaultLibraries)
        if (auto root = embeddedLibraryRoot()) searchPath.addLibraryRoot(*root);

    if (printSearchPath) {
        fmt::print("(the directory of the referencing document)\n");
        for (const SearchPathEntry& e : searchPath.entries()) fmt::print("{}\t{}\n", e.directory.string(), e.origin);
        return cli::kExitOk;
    }
    if (inputs.empty()) {
        fmt::print(stderr, "mxlint: error: no PATH given\nRun 'mxlint --help' for usage.\n");
        return cli::kExitUsage;
    }

    // Gather the files first: a path that does not exist is a usage error, reported before any output.
    std::vector<fs::path> files;
    for (const std::string& input : inputs) {
        std::error_code ec;
        if (fs::is_directory(input, ec)) {
            std::vector<fs::path> found;
            for (auto it = fs::recursive_directory_iterator(input, fs::directory_options::skip_permission_denied, ec);
                 !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
                if (it->path().extension() == ".mtlx" && !it->is_directory(ec)) found.push_back(it->path());
            if (ec) {
                fmt::print(stderr, "mxlint: error: cannot read folder '{}': {}\n", input, ec.message());
                return cli::kExitUsage;
            }
            std::sort(found.begin(), found.end());
            files.insert(files.end(), found.begin(), found.end());
        } else if (fs::exists(input, ec)) {
            files.emplace_back(input);
        } else {
            fmt::print(stderr, "mxlint: error: '{}' does not exist\n", input);
            return cli::kExitUsage;
        }
    }

    bool color = cli::useColor(stdout, noColor);
    std::size_t errors = 0, warnings = 0;
    for (const fs::path& file : files) {
        LoadResult loaded = loadDocument(file, searchPath);
        if (verbose) fmt::print(stderr, "mxlint: read {} ({} file(s) with XIncludes)\n", file.string(), loaded.files.size());
        Diagnostics shown = loaded.diagnostics;
        if (verbose && loaded.document)
            shown.insert(shown.end(), loaded.document->leniencies.begin(), loaded.document->leniencies.end());
        for (const Diagnostic& d : shown) {
            if (d.severity == Severity::Error) ++errors;
            if (d.severity == Severity::Warning) ++warnings;
            if (quiet && d.severity != Severity::Error) continue;
            if (!verbose && d.severity == Severity::Note) continue;
            cli::printDiagnostic(stdout, d, color);
        }
    }
    if (!quiet)
        fmt::print(stderr, "mxlint: {} file(s) checked, {} error(s), {} warning(s)\n", files.size(), errors, warnings);
    return errors > 0 ? cli::kExitFindings : cli::kExitOk;
}
