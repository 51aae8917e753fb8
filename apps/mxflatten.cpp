// mxflatten: write self-contained MaterialX documents and verifiable packages (docs/mxflatten.md).

#include <filesystem>
#include <fmt/core.h>

#include "common/cli.h"
#include "mxkit/flatten/flatten.h"
#include "mxkit/archive/archive.h"
#include "mxkit/flatten/package.h"
#include "mxkit/lint/linter.h"

namespace fs = std::filesystem;
using namespace mxkit;

int main(int argc, char** argv) {
    mxkit::cli::prepareHeap();
    CLI::App app{"Write a self-contained MaterialX document (-o) or a package folder with every file it references\n"
                 "and a manifest of SHA-256 checksums (--package); FILE may be a library folder, packaged as a library.\n"
                 "An OUT ending in .zip or .mtlz is written as one archive.\n\n"
                 "XIncludes of non-core libraries are inlined (stdlib, pbrlib and bxdf stay implicit), unused\n"
                 "definitions are dropped, fileprefix is folded into filenames and known tokens are resolved.\n"
                 "Exit codes: 0 written, 1 could not flatten or package, 2 bad usage.",
                 "mxflatten"};
    std::string input, output, packageDir, pathStyle = "relative";
    std::vector<std::string> paths, libraries, targets;
    bool keepUnused = false, flattenGraphs = false, force = false, allowMissing = false, quiet = false, verbose = false,
         noColor = false, noDefaultLibraries = false, allowLintErrors = false;
    app.add_option("FILE", input, "The document to flatten, or a library folder to package")->required();
    auto* out = app.add_option("-o,--output", output, "Write the flattened document here (may be FILE itself)")->type_name("OUT.mtlx");
    auto* pkg = app.add_option("--package", packageDir, "Write a package: DIR/<name>.mtlx, DIR/textures/, DIR/manifest.json (an archive when DIR ends in .zip or .mtlz)")->type_name("DIR");
    out->excludes(pkg);
    app.add_flag("--flatten-graphs", flattenGraphs, "Replace instances of custom nodegraph nodes by their graphs' nodes");
    app.add_flag("--keep-unused", keepUnused, "Keep definitions the document does not use");
    app.add_option("--paths", pathStyle, "Filename values in OUT: relative (to OUT) or absolute")
        ->check(CLI::IsMember({"relative", "absolute"}))->excludes(pkg);
    app.add_flag("--force", force, "With --package: replace a non-empty DIR (kept intact until the new one is ready)");
    app.add_flag("--allow-missing", allowMissing, "With --package: a missing referenced file is a warning, its reference kept");
    app.add_option("--target", targets, "With --package of a library: package the implementations for this target (repeatable; all by default)")
        ->type_name("T")->allow_extra_args(false);
    app.add_flag("--allow-lint-errors", allowLintErrors, "With --package of a library: package it despite layout/ and coverage/ errors");
    app.add_option("--path", paths, "Add a search-path directory (repeatable; searched first)")->type_name("DIR")->allow_extra_args(false);
    app.add_option("--library", libraries, "Add a library root folder (repeatable)")->type_name("DIR")->allow_extra_args(false);
    app.add_flag("--no-default-libraries", noDefaultLibraries, "Do not use mxkit's embedded libraries");
    app.add_flag("-q,--quiet", quiet, "Print nothing but errors");
    app.add_flag("-v,--verbose", verbose, "Also print notes, each file read and what was done");
    app.add_flag("--no-color", noColor, "Never colour the output (NO_COLOR in the environment does the same)");
    cli::addVersionFlag(app, "mxflatten");
    if (int rc = cli::parse(app, argc, argv); rc >= 0) return rc;

    auto usage = [](const std::string& message) {
        fmt::print(stderr, "mxflatten: error: {}\nRun 'mxflatten --help' for usage.\n", message);
        return cli::kExitUsage;
    };
    if (output.empty() && packageDir.empty()) return usage("give -o OUT.mtlx or --package DIR");
    if (packageDir.empty() && (force || allowMissing)) return usage("--force and --allow-missing go with --package");
    std::error_code ec;
    const bool library = fs::is_directory(input, ec);
    if (library && packageDir.empty()) return usage("a library folder is packaged with --package OUT, not flattened");
    if (!library && (!targets.empty() || allowLintErrors)) return usage("--target and --allow-lint-errors go with --package of a library folder");
    if (library && allowMissing) return usage("--allow-missing goes with --package of a document");
    if (!library && !fs::is_regular_file(input, ec)) return usage("'" + input + "' is not a readable file");
    for (const std::string& folder : paths)
        if (!fs::is_directory(folder, ec)) return usage("'" + folder + "' is not a folder");
    for (const std::string& folder : libraries)
        if (!isLibraryRoot(folder))
            return usage("'" + folder + "' is not a folder or an archive");
    for (const std::string* target : {&output, &packageDir}) {
        if (target->empty()) continue;
        if (std::optional<std::string> problem = checkOutputFolder(*target)) return usage(*problem);
    }

    if (!cli::librariesFound("mxflatten", !noDefaultLibraries)) return cli::kExitUsage;
    LibraryRootOptions roots;
    roots.useDefaultLibraries = !noDefaultLibraries;
    if (library) roots.extraRoots.emplace_back(input);
    for (const std::string& l : libraries) roots.extraRoots.emplace_back(l);
    LibrarySet librarySet = loadLibraries(roots);
    SearchPath searchPath;
    for (const std::string& p : paths) searchPath.addPath(p);
    searchPath.addEnvironmentFromProcess();
    for (const fs::path& root : librarySet.roots()) searchPath.addLibraryRoot(root);

    bool color = cli::useColor(stderr, noColor);
    auto print = [&](const Diagnostics& diagnostics) {
        for (const Diagnostic& d : diagnostics) {
            if (d.severity == Severity::Note && !verbose) continue;
            if (d.severity == Severity::Warning && quiet) continue;
            cli::printDiagnostic(stderr, d, color);
        }
    };
    if (verbose) print(librarySet.diagnostics());

    if (library) {
        // The library's own layout/ and coverage/ errors refuse it: a package is meant to be sent as it is.
        lint::LintOptions lintOptions;
        lintOptions.paths.assign(paths.begin(), paths.end());
        lintOptions.libraries.assign(libraries.begin(), libraries.end());
        lintOptions.useDefaultLibraries = !noDefaultLibraries;
        lintOptions.select = std::vector<std::string>{"layout", "coverage"};
        lintOptions.targets = targets;
        lintOptions.useConfig = false;
        lint::Linter linter(lintOptions);
        std::vector<fs::path> files;
        for (const LibraryFile* f : librarySet.files())
            if (f->root == fs::path(input)) files.push_back(f->path);
        Diagnostics lintErrors;
        for (lint::FileLint& linted : linter.lintFiles(files, 1)) {
            if (linted.fatal) lintErrors.push_back(*linted.fatal);
            for (lint::Finding& f : linted.findings)
                if (f.diagnostic.severity == Severity::Error) lintErrors.push_back(f.diagnostic);
        }
        if (!lintErrors.empty()) {
            if (!allowLintErrors) {
                print(lintErrors);
                fmt::print(stderr, "mxflatten: error: '{}' has layout/ or coverage/ errors; fix them or give --allow-lint-errors\n", input);
                return cli::kExitFindings;
            }
            for (Diagnostic& d : lintErrors) d.severity = Severity::Warning;
            print(lintErrors);
        }
        LibraryPackageOptions packageOptions;
        packageOptions.force = force;
        packageOptions.targets = targets;
        PackageResult packaged = writeLibraryPackage(librarySet, input, packageDir, packageOptions);
        print(packaged.diagnostics);
        if (!packaged.ok) return packaged.refused ? cli::kExitUsage : cli::kExitFindings;
        if (verbose) fmt::print(stderr, "mxflatten: wrote library package {} ({} files)\n", packageDir, packaged.manifest.files.size());
        return cli::kExitOk;
    }

    FlattenOptions options;
    options.keepUnused = keepUnused;
    options.flattenGraphs = flattenGraphs;
    FlattenResult flattened = flattenDocument(input, searchPath, librarySet, options);
    print(flattened.diagnostics);
    if (verbose)
        for (const fs::path& f : flattened.files) fmt::print(stderr, "mxflatten: read {}\n", f.string());
    if (!flattened.document) {
        fmt::print(stderr, "mxflatten: error: could not flatten '{}'\n", input);
        return cli::kExitFindings;
    }

    if (!packageDir.empty()) {
        PackageOptions packageOptions;
        packageOptions.force = force;
        packageOptions.allowMissing = allowMissing;
        PackageResult packaged = writePackage(std::move(*flattened.document), input, packageDir, packageOptions);
        print(packaged.diagnostics);
        if (!packaged.ok) return packaged.refused ? cli::kExitUsage : cli::kExitFindings;
        if (verbose)
            fmt::print(stderr, "mxflatten: wrote package {} ({} files, {} graphs flattened, {} definitions dropped)\n",
                       packageDir, packaged.manifest.files.size(), flattened.graphsFlattened, flattened.definitionsDropped);
        return cli::kExitOk;
    }
    PathStyle style = pathStyle == "absolute" ? PathStyle::Absolute : PathStyle::Relative;
    if (std::optional<Diagnostic> failed = writeFlattened(std::move(*flattened.document), output, style)) {
        print({*failed});
        return cli::kExitFindings;
    }
    if (verbose)
        fmt::print(stderr, "mxflatten: wrote {} ({} graphs flattened, {} definitions dropped)\n", output,
                   flattened.graphsFlattened, flattened.definitionsDropped);
    return cli::kExitOk;
}
