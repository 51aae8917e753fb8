// mxlint over the official libraries and test suite: no crash, and no spec/ error where MaterialX's own
// validator accepts the document, except the findings listed here (each one is MaterialX's validator
// rejecting the document too, or one of mxlint's extra checks; docs/lint.md and the lint report say why).

#include <doctest/doctest.h>

#include <set>
#include <string>

#include "corpus.h"
#include "mxkit/lint/linter.h"

namespace fs = std::filesystem;
using namespace mxkit;
using namespace mxkit::lint;

namespace {

// file (below materialx/), line, rule
using Key = std::tuple<std::string, unsigned, std::string>;

const std::set<Key>& expectedErrors() {
    static const std::set<Key> errors{
        // Extra check: the node is defined in a sibling file (light_compound_test.mtlx) the document does
        // not include; MaterialX accepts a node it has no nodedef for.
        {"resources/Materials/TestSuite/lights/light_rig_test_1.mtlx", 50, "spec/unknown-node"},
        // Extra check: the document's nodedef says nodename="pattern_shader" where node= is meant, so no
        // nodedef defines the pattern_shader node it instantiates.
        {"resources/Materials/TestSuite/stdlib/definition/definition_reduced_interface.mtlx", 46, "spec/unknown-node"},
        // Stricter than MaterialX: '0.5.0' is no number; MaterialX's stream parsing reads 0.5 and drops the rest.
        {"resources/Materials/TestSuite/stdlib/math/vector_math.mtlx", 103, "spec/invalid-value"},
    };
    return errors;
}

std::set<Key> lintCorpus(LintOptions options, std::size_t& files) {
    fs::path materialx = corpusRoot() / "materialx";
    options.useConfig = false;
    options.environmentSearchPath = false;
    Linter linter(options);
    std::set<Key> errors;
    files = 0;
    for (const fs::path& file : corpusDocuments("materialx")) {
        FileLint result = linter.lintFile(file);
        REQUIRE_FALSE(result.fatal);
        ++files;
        for (const Finding& f : result.findings)
            if (f.diagnostic.severity == Severity::Error)
                errors.emplace(fs::path(f.diagnostic.location.path()).lexically_relative(materialx).generic_string(),
                               f.diagnostic.location.line, f.diagnostic.code);
    }
    return errors;
}

std::string describe(const std::set<Key>& keys) {
    std::string out;
    for (const auto& [file, line, rule] : keys) out += "  " + file + ":" + std::to_string(line) + " " + rule + "\n";
    return out;
}

}  // namespace

TEST_CASE("lint corpus: with the official libraries, errors only where expected") {
    LintOptions options;
    options.useDefaultLibraries = false;
    options.libraries = {corpusRoot() / "materialx" / "libraries"};
    std::size_t files = 0;
    std::set<Key> errors = lintCorpus(options, files);
    CHECK(files > 150);
    CHECK_MESSAGE(errors == expectedErrors(), "errors:\n" << describe(errors));
}

TEST_CASE("lint corpus: with mxkit's embedded libraries, the same errors as with the official ones") {
    // The embedded libraries declare every official nodedef (lights, nprlib, cmlib, Lama and the translation
    // nodes included), so no document gets an error the official libraries would not give it. The official
    // library folders are linted in their own context (each replaces the embedded library of its name).
    LintOptions options;
    std::size_t files = 0;
    std::set<Key> errors = lintCorpus(options, files);
    CHECK(files > 150);
    CHECK_MESSAGE(errors == expectedErrors(), "errors:\n" << describe(errors));
}

TEST_CASE("lint corpus: a defaultgeomprop on a node is a warning, not an error") {
    // TestSuite/stdlib/animated/clock.mtlx puts defaultgeomprop="UV0" on a <texcoord> node, where it has no
    // effect (the node's own input default applies).
    fs::path clock = corpusRoot() / "materialx/resources/Materials/TestSuite/stdlib/animated/clock.mtlx";
    LintOptions options;
    options.useConfig = false;
    options.environmentSearchPath = false;
    FileLint result = Linter(options).lintFile(clock);
    REQUIRE_FALSE(result.fatal);
    bool warned = false;
    for (const Finding& f : result.findings) {
        CHECK(f.diagnostic.severity != Severity::Error);
        warned = warned || (f.diagnostic.code == "spec/defaultgeomprop-ignored" && f.diagnostic.location.line == 12 &&
                            f.diagnostic.severity == Severity::Warning);
    }
    CHECK(warned);
}
