// mxeval: evaluate a node's value at a point on the CPU, and run node-library unit tests.

#include <chrono>
#include <filesystem>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "common/cli.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/eval/test_file.h"
#include "mxkit/lint/report_junit.h"
#include "mxkit/model/value.h"
#include "mxkit/eval.h"

using namespace mxkit;

namespace {

// "0.5,0.25" -> {0.5, 0.25}; false unless exactly `count` numbers.
bool parseFloats(const std::string& text, std::size_t count, std::vector<float>& out) {
    ValueResult v = parseValue(count == 2 ? "vector2" : count == 3 ? "vector3" : "float", text);
    if (!v) return false;
    out = v.value->floats;
    return out.size() == count;
}

nlohmann::json jsonValue(const std::string& type, const std::vector<float>& components) {
    if (type == "boolean") return components.at(0) != 0.0f;
    if (type == "integer") return static_cast<int>(components.at(0));
    if (components.size() == 1) return components[0];
    return components;
}

}  // namespace

int main(int argc, char** argv) {
    mxkit::cli::prepareHeap();
    CLI::App app{"Evaluate a node's value at a point on the CPU, or run node-library unit tests.\n\n"
                 "  mxeval FILE ELEMENT [options]     ELEMENT: n1, graph1/n1, graph1/out, or a top-level output\n"
                 "  mxeval --test TESTFILE...         JSON test files (schemas/mxeval-tests.schema.json)",
                 "mxeval"};
    std::vector<std::string> positional, paths, libraries, sets;
    std::string output, uv, position, normal, resolution, size, format = "text", geometry = "uv", transformText, transformFile;
    float frame = 1.0f, time = 0.0f;
    bool json = false, test = false, quiet = false, verbose = false, noColor = false, noDefaultLibraries = false;
    app.add_option("ARGS", positional, "FILE ELEMENT, or test files with --test");
    app.add_option("--output", output, "The output of a multi-output node to print")->type_name("NAME");
    app.add_option("--uv", uv, "Texture coordinate of the point (default 0.5,0.5)")->type_name("U,V");
    app.add_option("--position", position, "Position of the point (default: on --geometry at --uv)")->type_name("X,Y,Z");
    app.add_option("--geometry", geometry, "uv: the plane (u, v, 0) (default); quad: mxbake's default quad, position "
                                           "(2u-1, 2v-1, 0), derivatives stepping as its texels do")
        ->type_name("uv|quad");
    app.add_option("--normal", normal, "Normal at the point (default 0,0,1)")->type_name("X,Y,Z");
    app.add_option("--resolution", resolution, "Evaluate as a texel of an N x N bake: derivative and filtering nodes "
                                               "step 1/N, texture lookups filter over 1/N (default: derivatives step "
                                               "1/1024, lookups take the image at the point)")->type_name("N");
    app.add_option("--size", size, "Evaluate as a texel of a W x H bake")->type_name("WxH");
    cli::addTransformOptions(app, transformText, transformFile);
    app.add_option("--frame", frame, "Frame number (default 1)");
    app.add_option("--time", time, "Time in seconds (default 0)");
    app.add_option("--set", sets, "Override an input: NODE.INPUT=VALUE (repeatable)")->type_name("NODE.INPUT=VALUE")->allow_extra_args(false);
    app.add_flag("--json", json, "Print the value as JSON");
    app.add_flag("--test", test, "Run the JSON unit-test files given as arguments");
    app.add_option("--format", format, "With --test: text (PASS/FAIL lines) or junit (JUnit XML on stdout, the summary on stderr)")
        ->check(CLI::IsMember({"text", "junit"}));
    app.add_option("--path", paths, "Add a search-path directory (repeatable)")->type_name("DIR")->allow_extra_args(false);
    app.add_option("--library", libraries, "Add a library root folder, before the embedded ones (repeatable)")->type_name("DIR")->allow_extra_args(false);
    app.add_flag("--no-default-libraries", noDefaultLibraries, "Do not load mxkit's embedded libraries");
    app.add_flag("-q,--quiet", quiet, "With --test, print failures and the summary only");
    app.add_flag("-v,--verbose", verbose, "Print warnings, and what was compiled");
    app.add_flag("--no-color", noColor, "Never colour the output");
    cli::addVersionFlag(app, "mxeval");
    if (int rc = cli::parse(app, argc, argv); rc >= 0) return rc;
    bool color = cli::useColor(stderr, noColor);

    for (const std::string& l : libraries) {
        std::error_code ec;
        if (!isLibraryRoot(l)) {
            fmt::print(stderr, "mxeval: error: --library '{}' is not a folder or an archive\n", l);
            return cli::kExitUsage;
        }
    }
    if (!cli::librariesFound("mxeval", !noDefaultLibraries)) return cli::kExitUsage;
    LibrarySettings librarySettings;
    librarySettings.useDefaultLibraries = !noDefaultLibraries;
    librarySettings.folders.assign(libraries.begin(), libraries.end());
    librarySettings.searchPaths.assign(paths.begin(), paths.end());
    Libraries loadedLibraries(librarySettings);
    for (const Diagnostic& d : loadedLibraries.diagnostics())
        if (d.severity == Severity::Error || verbose) cli::printDiagnostic(stderr, d, color);
    const SearchPath& searchPath = loadedLibraries.searchPath();
    eval::LookupFactory lookup = [&](const Document& doc) {
        return std::make_unique<eval::LibraryLookup>(doc, loadedLibraries.set());
    };

    if (format != "text" && !test) {
        fmt::print(stderr, "mxeval: error: --format {} is only for --test\nRun 'mxeval --help' for usage.\n", format);
        return cli::kExitUsage;
    }
    if (test) {
        if (positional.empty()) {
            fmt::print(stderr, "mxeval: error: --test needs test files\nRun 'mxeval --help' for usage.\n");
            return cli::kExitUsage;
        }
        std::size_t passed = 0, failed = 0;
        bool unreadable = false, junit = format == "junit";
        std::vector<lint::JUnitSuite> suites;  // one per test file, for --format junit
        for (const std::string& file : positional) {
            eval::TestFile tests = eval::readTestFile(file);
            for (const Diagnostic& d : tests.diagnostics) cli::printDiagnostic(stderr, d, color);
            if (hasErrors(tests.diagnostics)) {
                unreadable = true;
                continue;
            }
            lint::JUnitSuite suite{file, {}, 0};
            for (const eval::TestCase& c : tests.cases) {
                auto start = std::chrono::steady_clock::now();
                eval::TestOutcome outcome = eval::runTestCase(c, searchPath, lookup);
                double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                suite.seconds += seconds;
                lint::JUnitCase junitCase{c.name, file, file, c.location.line, seconds, std::nullopt, {}};
                if (outcome.passed) {
                    ++passed;
                    if (!quiet && !junit) fmt::print("PASS {}: {}\n", c.location.str(), c.name);
                } else {
                    ++failed;
                    junitCase.failure = lint::JUnitCase::Failure{outcome.message, "mxeval/test-failed",
                                                                 fmt::format("{}: {}: {}", c.location.str(), c.name, outcome.message)};
                    if (!junit) fmt::print("FAIL {}: {}: {}\n", c.location.str(), c.name, outcome.message);
                }
                suite.cases.push_back(std::move(junitCase));
            }
            suites.push_back(std::move(suite));
        }
        // A test file that cannot be read leaves no partial report: exit 2 with nothing on stdout.
        if (junit && !unreadable) fmt::print("{}", lint::formatJUnit("mxeval", suites));
        fmt::print(junit ? stderr : stdout, "{} passed, {} failed\n", passed, failed);
        if (unreadable) return cli::kExitUsage;
        return failed ? cli::kExitFindings : cli::kExitOk;
    }

    if (positional.size() != 2) {
        fmt::print(stderr, "mxeval: error: give FILE and ELEMENT (or --test TESTFILE...)\nRun 'mxeval --help' for usage.\n");
        return cli::kExitUsage;
    }
    EvalSettings settings;
    settings.output = output;
    std::vector<float> v;
    if (!uv.empty()) {
        if (!parseFloats(uv, 2, v)) {
            fmt::print(stderr, "mxeval: error: --uv takes U,V, not '{}'\n", uv);
            return cli::kExitUsage;
        }
        settings.uv = {v[0], v[1]};
    }
    if (!position.empty()) {
        if (!parseFloats(position, 3, v)) {
            fmt::print(stderr, "mxeval: error: --position takes X,Y,Z, not '{}'\n", position);
            return cli::kExitUsage;
        }
        settings.position = std::array<float, 3>{v[0], v[1], v[2]};
    }
    if (!normal.empty()) {
        if (!parseFloats(normal, 3, v)) {
            fmt::print(stderr, "mxeval: error: --normal takes X,Y,Z, not '{}'\n", normal);
            return cli::kExitUsage;
        }
        settings.normal = {v[0], v[1], v[2]};
    }
    if (geometry != "uv" && geometry != "quad") {
        fmt::print(stderr, "mxeval: error: --geometry is uv or quad, not '{}'\nRun 'mxeval --help' for usage.\n", geometry);
        return cli::kExitUsage;
    }
    settings.geometry = geometry == "quad" ? EvalSettings::Geometry::BakeQuad : EvalSettings::Geometry::Plane;
    if (!resolution.empty() && !size.empty()) {
        fmt::print(stderr, "mxeval: error: give --resolution or --size, not both\n");
        return cli::kExitUsage;
    }
    if (!resolution.empty()) {
        int n = 0;
        if (!cli::parseInt(resolution, n) || n <= 0) {
            fmt::print(stderr, "mxeval: error: --resolution '{}' is not a positive whole number\n", resolution);
            return cli::kExitUsage;
        }
        settings.resolution = {n, n};
    }
    if (!size.empty() && !cli::parseImageSize(size, settings.resolution[0], settings.resolution[1])) {
        fmt::print(stderr, "mxeval: error: --size '{}' is not WxH with positive whole numbers\n", size);
        return cli::kExitUsage;
    }
    // A texel of a bake: texture lookups filter over it, as mxbake's do.
    settings.footprint = !resolution.empty() || !size.empty();
    eval::SpaceTransformResult toWorld;
    if (!cli::transformFromOptions("mxeval", transformText, transformFile, toWorld)) return cli::kExitUsage;
    if (toWorld.transform) settings.transform = toWorld.matrix;
    settings.frame = frame;
    settings.time = time;
    settings.overrides = sets;
    if (std::optional<Diagnostic> refused = checkEvalSettings(settings)) {
        fmt::print(stderr, "mxeval: error: {}\n", refused->message);
        return cli::kExitUsage;
    }
    std::error_code ec;
    if (!std::filesystem::exists(positional[0], ec)) {
        fmt::print(stderr, "mxeval: error: '{}' does not exist\n", positional[0]);
        return cli::kExitUsage;
    }

    Evaluation evaluated = evaluate(positional[0], positional[1], settings, loadedLibraries);
    for (const Diagnostic& d : evaluated.diagnostics)
        if (d.severity != Severity::Note || verbose) cli::printDiagnostic(stderr, d, color);
    if (!evaluated.ok) return cli::kExitFindings;
    if (verbose)
        fmt::print(stderr, "mxeval: {} kernel calls, {} registers{}\n", evaluated.instructions, evaluated.registers,
                   evaluated.constant ? " (constant)" : "");

    const std::vector<OutputValue>& outs = evaluated.outputs;
    if (json) {
        nlohmann::json result;
        if (outs.size() == 1) {
            result = {{"element", positional[1]}, {"output", outs[0].name}, {"type", outs[0].type},
                      {"value", jsonValue(outs[0].type, outs[0].components)}};
        } else {
            result = {{"element", positional[1]}, {"outputs", nlohmann::json::array()}};
            for (std::size_t i = 0; i < outs.size(); ++i)
                result["outputs"].push_back({{"output", outs[i].name}, {"type", outs[i].type},
                                             {"value", jsonValue(outs[i].type, outs[i].components)}});
        }
        fmt::print("{}\n", result.dump());
    } else if (outs.size() == 1) {
        fmt::print("{}\n", outs[0].text);
    } else {
        for (std::size_t i = 0; i < outs.size(); ++i) fmt::print("{}: {}\n", outs[i].name, outs[i].text);
    }
    return cli::kExitOk;
}
