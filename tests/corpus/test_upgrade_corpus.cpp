// The corpus's legacy documents (TestSuite/stdlib/upgrade/syntax_1_*.mtlx and the others written before
// 1.39): each upgrades on loading, lints without an xml/ or spec/ error against the official libraries,
// reads back the same once written, and its data-typed nodes and outputs evaluate.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <set>

#include "corpus.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/io/reader.h"
#include "mxkit/io/writer.h"
#include "mxkit/library/library.h"
#include "mxkit/lint/linter.h"
#include "mxkit/resolve/loader.h"
#include "mxkit/io/upgrade.h"

using namespace mxkit;
namespace fs = std::filesystem;

namespace {

bool isDataType(std::string_view type) {
    static const std::set<std::string_view> data = {"float",   "integer", "boolean", "color3",   "color4",  "vector2",
                                                    "vector3", "vector4", "matrix33", "matrix44", "multioutput"};
    return data.count(type) > 0;
}

// What to evaluate: top-level data-typed nodes and outputs, and the outputs of nodegraphs that implement
// no nodedef (those need an instance to give their interface values).
std::vector<std::string> evaluablePaths(const Document& doc) {
    std::vector<std::string> paths;
    for (const Element* top : doc.root.childElements()) {
        if (top->is("nodegraph")) {
            if (top->hasAttribute("nodedef")) continue;
            for (const Element* out : top->childElements("output"))
                if (isDataType(out->type())) paths.push_back(std::string(top->name()) + "/" + std::string(out->name()));
        } else if (!top->is("nodedef") && !top->is("implementation") && isDataType(top->type())) {
            paths.emplace_back(top->name());
        }
    }
    return paths;
}

std::string versionOf(const fs::path& file) {
    ReadResult r = readDocumentFromFile(file);
    return r.document ? std::string(r.document->version()) : std::string();
}

}  // namespace

TEST_CASE("legacy corpus documents upgrade, lint clean, read back the same, and their data outputs evaluate") {
    fs::path materialx = corpusRoot() / "materialx";
    LibrarySet libraries = loadLibraries(LibraryRootOptions{});
    SearchPath searchPath;
    searchPath.addPath(materialx);
    for (const fs::path& root : libraries.roots()) searchPath.addLibraryRoot(root);

    lint::LintOptions lintOptions;
    lintOptions.useConfig = false;
    lintOptions.environmentSearchPath = false;
    lintOptions.useDefaultLibraries = false;
    lintOptions.libraries = {materialx / "libraries"};
    lint::Linter linter(lintOptions);

    std::map<std::string, int> perVersion;
    std::vector<std::string> failures;
    std::size_t evaluated = 0;
    std::map<std::string, std::vector<float>> values;  // "syntax_1_36.mtlx:compare_float" -> its value at (0.5, 0.5)
    for (const fs::path& file : corpusDocuments("materialx")) {
        std::string version = versionOf(file);
        if (!isLegacyVersion(version)) continue;
        ++perVersion[version];
        std::string name = file.filename().string();

        LoadResult loaded = loadDocument(file, searchPath);
        REQUIRE(loaded.document);
        if (loaded.document->version() != kCurrentVersion) failures.push_back(name + " was not upgraded");

        // Idempotent: the upgraded document written and read again is the same model, and stays 1.39.
        Document reread = *readDocumentFromString(writeDocumentToString(*loaded.document).text, file.string()).document;
        if (!reread.root.sameContent(loaded.document->root)) failures.push_back(name + " reads back differently");
        if (upgradeDocument(reread).status != UpgradeStatus::Current) failures.push_back(name + " upgrades twice");

        lint::FileLint lint = linter.lintFile(file);
        REQUIRE_FALSE(lint.fatal);
        bool warned = false;
        for (const lint::Finding& f : lint.findings) {
            const std::string& code = f.diagnostic.code;
            if (code == "spec/legacy-version") warned = true;
            bool family = code.rfind("xml/", 0) == 0 || code.rfind("spec/", 0) == 0;
            if (family && f.diagnostic.severity == Severity::Error) failures.push_back(formatDiagnostic(f.diagnostic));
        }
        if (!warned) failures.push_back(name + " got no spec/legacy-version");

        eval::LibraryLookup lookup(*loaded.document, libraries);
        eval::CompileOptions options;
        options.searchPath = &searchPath;
        for (const std::string& path : evaluablePaths(*loaded.document)) {
            eval::CompileResult compiled = eval::compile(*loaded.document, path, "", lookup, options);
            if (!compiled.program) {
                std::string why;
                for (const Diagnostic& d : compiled.diagnostics) why += "\n  " + formatDiagnostic(d);
                failures.push_back(name + ": " + path + " does not compile:" + why);
                continue;
            }
            std::vector<std::vector<float>> value = eval::evaluateAt(*compiled.program, eval::EvalPoint{});
            ++evaluated;
            if (!value.empty()) values[name + ":" + path] = value[0];
        }
    }
    for (const std::string& f : failures) FAIL_CHECK(f);
    std::string counts;
    for (const auto& [v, n] : perVersion) counts += " " + v + ": " + std::to_string(n);
    MESSAGE("legacy documents per version:" << counts << "; " << evaluated << " data outputs evaluated");
    CHECK(perVersion.size() >= 5);

    // Spot checks that the steps mean what MaterialX means: compare is ifgreatereq with in1 and in2
    // swapped (intest 0.5 against cutoff 0.6 gave in1 = 1), atan2's in1 and in2 became iny and inx via
    // two swaps, a constant swizzle is the swizzled constant.
    auto at = [&](const std::string& key) {
        auto it = values.find(key);
        REQUIRE_MESSAGE(it != values.end(), key);
        return it->second;
    };
    CHECK(at("syntax_1_36.mtlx:compare_float")[0] == doctest::Approx(1.0f));
    CHECK(at("syntax_1_36.mtlx:compare_color3")[0] == doctest::Approx(0.0f));
    CHECK(at("syntax_1_37.mtlx:atan2")[0] == doctest::Approx(std::atan2(1.0f, 0.5f)));
    std::vector<float> swizzled = at("syntax_1_38.mtlx:N_swizzle_1");
    REQUIRE(swizzled.size() == 3);
    CHECK(swizzled[0] == doctest::Approx(0.6f));
    CHECK(swizzled[2] == doctest::Approx(0.4f));
    std::vector<float> reswizzled = at("syntax_1_38.mtlx:N_swizzle_3");  // bgr of rgb1 of bgr: a separate and a combine
    REQUIRE(reswizzled.size() == 3);
    CHECK(reswizzled[0] == doctest::Approx(0.4f));
    CHECK(reswizzled[1] == doctest::Approx(0.5f));
    CHECK(reswizzled[2] == doctest::Approx(0.6f));
}
