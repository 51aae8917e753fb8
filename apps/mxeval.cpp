// mxeval: evaluate a node's value at a point on the CPU, and run node-library unit tests.

#include <filesystem>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "common/cli.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/eval/overrides.h"
#include "mxkit/eval/test_file.h"
#include "mxkit/library/library.h"
#include "mxkit/model/value.h"
#include "mxkit/resolve/loader.h"
#include "mxkit/version.h"

using namespace mxkit;

namespace {

// "0.5,0.25" -> {0.5, 0.25}; false unless exactly `count` numbers.
bool parseFloats(const std::string& text, std::size_t count, std::vector<float>& out) {
    ValueResult v = parseValue(count == 2 ? "vector2" : count == 3 ? "vector3" : "float", text);
    if (!v) return false;
    out = v.value->floats;
    return out.size() == count;
}

// The value in the document's syntax, typed as the output is.
std::string formatOutput(const std::string& type, const std::vector<float>& components) {
    Value v;
    v.typeName = type;
    std::optional<TypeKind> kind = builtinType(type);
    v.kind = kind ? *kind : TypeKind::Float;
    if (v.kind == TypeKind::Integer || v.kind == TypeKind::Boolean) {
        for (float f : components) v.integers.push_back(static_cast<int>(f));
    } else {
        v.floats = components;
    }
    return formatValue(v);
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
    std::string output, uv, position, normal, resolution, size;
    float frame = 1.0f, time = 0.0f;
    bool json = false, test = false, quiet = false, verbose = false, noColor = false, noDefaultLibraries = false;
    app.add_option("ARGS", positional, "FILE ELEMENT, or test files with --test");
    app.add_option("--output", output, "The output of a multi-output node to print")->type_name("NAME");
    app.add_option("--uv", uv, "Texture coordinate of the point (default 0.5,0.5)")->type_name("U,V");
    app.add_option("--position", position, "Position of the point (default (u, v, 0): a unit plane)")->type_name("X,Y,Z");
    app.add_option("--normal", normal, "Normal at the point (default 0,0,1)")->type_name("X,Y,Z");
    app.add_option("--resolution", resolution, "Evaluate as a texel of an N x N bake: derivative and filtering nodes "
                                               "step 1/N (default 1024, as mxbake)")->type_name("N");
    app.add_option("--size", size, "Evaluate as a texel of a W x H bake")->type_name("WxH");
    app.add_option("--frame", frame, "Frame number (default 1)");
    app.add_option("--time", time, "Time in seconds (default 0)");
    app.add_option("--set", sets, "Override an input: NODE.INPUT=VALUE (repeatable)")->type_name("NODE.INPUT=VALUE")->allow_extra_args(false);
    app.add_flag("--json", json, "Print the value as JSON");
    app.add_flag("--test", test, "Run the JSON unit-test files given as arguments");
    app.add_option("--path", paths, "Add a search-path directory (repeatable)")->type_name("DIR")->allow_extra_args(false);
    app.add_option("--library", libraries, "Add a library root folder, before the embedded ones (repeatable)")->type_name("DIR")->allow_extra_args(false);
    app.add_flag("--no-default-libraries", noDefaultLibraries, "Do not load mxkit's embedded libraries");
    app.add_flag("-q,--quiet", quiet, "With --test, print failures and the summary only");
    app.add_flag("-v,--verbose", verbose, "Print warnings, and what was compiled");
    app.add_flag("--no-color", noColor, "Never colour the output");
    cli::addVersionFlag(app, "mxeval");
    if (int rc = cli::parse(app, argc, argv); rc >= 0) return rc;
    bool color = cli::useColor(stderr, noColor);

    SearchPath searchPath;
    for (const std::string& p : paths) searchPath.addPath(p);
    searchPath.addEnvironmentFromProcess();
    LibraryRootOptions rootOptions;
    rootOptions.useDefaultLibraries = !noDefaultLibraries;
    for (const std::string& l : libraries) rootOptions.extraRoots.emplace_back(l);
    for (const auto& root : libraryRoots(rootOptions)) searchPath.addLibraryRoot(root);
    for (const std::string& l : libraries) {
        std::error_code ec;
        if (!isLibraryRoot(l)) {
            fmt::print(stderr, "mxeval: error: --library '{}' is not a folder or an archive\n", l);
            return cli::kExitUsage;
        }
    }
    LibraryOptions libraryOptions;
    libraryOptions.searchPath = searchPath;
    LibrarySet librarySet = loadLibraries(rootOptions, libraryOptions);
    for (const Diagnostic& d : librarySet.diagnostics())
        if (d.severity == Severity::Error || verbose) cli::printDiagnostic(stderr, d, color);
    eval::LookupFactory lookup = [&](const Document& doc) {
        return std::make_unique<eval::LibraryLookup>(doc, librarySet);
    };

    if (test) {
        if (positional.empty()) {
            fmt::print(stderr, "mxeval: error: --test needs test files\nRun 'mxeval --help' for usage.\n");
            return cli::kExitUsage;
        }
        std::size_t passed = 0, failed = 0;
        bool unreadable = false;
        for (const std::string& file : positional) {
            eval::TestFile tests = eval::readTestFile(file);
            for (const Diagnostic& d : tests.diagnostics) cli::printDiagnostic(stderr, d, color);
            if (hasErrors(tests.diagnostics)) {
                unreadable = true;
                continue;
            }
            for (const eval::TestCase& c : tests.cases) {
                eval::TestOutcome outcome = eval::runTestCase(c, searchPath, lookup);
                if (outcome.passed) {
                    ++passed;
                    if (!quiet) fmt::print("PASS {}: {}\n", c.location.str(), c.name);
                } else {
                    ++failed;
                    fmt::print("FAIL {}: {}: {}\n", c.location.str(), c.name, outcome.message);
                }
            }
        }
        fmt::print("{} passed, {} failed\n", passed, failed);
        if (unreadable) return cli::kExitUsage;
        return failed ? cli::kExitFindings : cli::kExitOk;
    }

    if (positional.size() != 2) {
        fmt::print(stderr, "mxeval: error: give FILE and ELEMENT (or --test TESTFILE...)\nRun 'mxeval --help' for usage.\n");
        return cli::kExitUsage;
    }
    eval::EvalPoint point;
    std::vector<float> v;
    if (!uv.empty()) {
        if (!parseFloats(uv, 2, v)) {
            fmt::print(stderr, "mxeval: error: --uv takes U,V, not '{}'\n", uv);
            return cli::kExitUsage;
        }
        point.uv = {v[0], v[1]};
    }
    if (!position.empty()) {
        if (!parseFloats(position, 3, v)) {
            fmt::print(stderr, "mxeval: error: --position takes X,Y,Z, not '{}'\n", position);
            return cli::kExitUsage;
        }
        point.position = std::array<float, 3>{v[0], v[1], v[2]};
    }
    if (!normal.empty()) {
        if (!parseFloats(normal, 3, v)) {
            fmt::print(stderr, "mxeval: error: --normal takes X,Y,Z, not '{}'\n", normal);
            return cli::kExitUsage;
        }
        point.normal = {v[0], v[1], v[2]};
    }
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
        point.resolution = {n, n};
    }
    if (!size.empty() && !cli::parseImageSize(size, point.resolution[0], point.resolution[1])) {
        fmt::print(stderr, "mxeval: error: --size '{}' is not WxH with positive whole numbers\n", size);
        return cli::kExitUsage;
    }
    point.frame = frame;
    point.time = time;
    std::vector<eval::InputOverride> overrides;
    for (const std::string& s : sets) {
        auto o = eval::parseInputOverride(s);
        if (!o) {
            fmt::print(stderr, "mxeval: error: --set takes NODE.INPUT=VALUE, not '{}'\n", s);
            return cli::kExitUsage;
        }
        overrides.push_back(*o);
    }
    std::error_code ec;
    if (!std::filesystem::exists(positional[0], ec)) {
        fmt::print(stderr, "mxeval: error: '{}' does not exist\n", positional[0]);
        return cli::kExitUsage;
    }

    LoadResult loaded = loadDocument(positional[0], searchPath);
    for (const Diagnostic& d : loaded.diagnostics)
        if (d.severity != Severity::Note || verbose) cli::printDiagnostic(stderr, d, color);
    if (!loaded.document || hasErrors(loaded.diagnostics)) return cli::kExitFindings;
    Document& doc = *loaded.document;
    std::unique_ptr<eval::DefinitionLookup> definitions = lookup(doc);
    for (const eval::InputOverride& o : overrides) {
        if (auto problem = eval::applyInputOverride(doc, o, *definitions)) {
            cli::printDiagnostic(stderr, *problem, color);
            return cli::kExitFindings;
        }
    }
    eval::CompileOptions options;
    options.searchPath = &searchPath;
    eval::CompileResult compiled = eval::compile(doc, positional[1], output, *definitions, options);
    for (const Diagnostic& d : compiled.diagnostics)
        if (d.severity == Severity::Error || verbose || d.severity == Severity::Warning) cli::printDiagnostic(stderr, d, color);
    if (!compiled.program) return cli::kExitFindings;
    if (verbose)
        fmt::print(stderr, "mxeval: {} kernel calls, {} registers{}\n", compiled.program->instructions.size(),
                   compiled.program->registers.size(), compiled.program->readsGeometry ? "" : " (constant)");

    std::vector<std::vector<float>> values = eval::evaluateAt(*compiled.program, point);
    const auto& outs = compiled.program->outputs;
    if (json) {
        nlohmann::json result;
        if (outs.size() == 1) {
            result = {{"element", positional[1]}, {"output", outs[0].name}, {"type", outs[0].type},
                      {"value", jsonValue(outs[0].type, values[0])}};
        } else {
            result = {{"element", positional[1]}, {"outputs", nlohmann::json::array()}};
            for (std::size_t i = 0; i < outs.size(); ++i)
                result["outputs"].push_back({{"output", outs[i].name}, {"type", outs[i].type},
                                             {"value", jsonValue(outs[i].type, values[i])}});
        }
        fmt::print("{}\n", result.dump());
    } else if (outs.size() == 1) {
        fmt::print("{}\n", formatOutput(outs[0].type, values[0]));
    } else {
        for (std::size_t i = 0; i < outs.size(); ++i) fmt::print("{}: {}\n", outs[i].name, formatOutput(outs[i].type, values[i]));
    }
    return cli::kExitOk;
}
