// Test-suite documents whose graphs connect through other nodegraphs or pass filenames on, evaluated against
// the embedded libraries, with values worked out from their parts.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "corpus.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/io/reader.h"
#include "mxkit/library/library.h"

using namespace mxkit;

namespace {

const std::filesystem::path kStdlib = "materialx/resources/Materials/TestSuite/stdlib";

struct Evaluator {
    LibrarySet libraries = loadLibraries(LibraryRootOptions{});
    SearchPath searchPath;
    Document doc;
    Evaluator(const std::filesystem::path& file) {
        searchPath.addPath(corpusRoot() / "materialx");
        for (const auto& root : libraries.roots()) searchPath.addLibraryRoot(root);
        ReadResult read = readDocumentFromFile(corpusRoot() / kStdlib / file);
        REQUIRE_MESSAGE(read.document, file);
        doc = std::move(*read.document);
    }
    // The value of `element` at `uv`; fails the test (saying why) when it does not compile or warns.
    std::vector<float> at(const std::string& element, std::array<float, 2> uv) {
        eval::LibraryLookup lookup(doc, libraries);
        eval::CompileOptions options;
        options.searchPath = &searchPath;
        eval::CompileResult compiled = eval::compile(doc, element, "", lookup, options);
        std::string why;
        for (const Diagnostic& d : compiled.diagnostics) why += formatDiagnostic(d) + "\n";
        INFO(element << ": " << why);
        REQUIRE(compiled.program);
        CHECK(why.empty());
        eval::EvalPoint point;
        point.uv = uv;
        return eval::evaluateAt(*compiled.program, point).at(0);
    }
};

void checkNear(const std::vector<float>& got, const std::vector<float>& want) {
    REQUIRE(got.size() == want.size());
    for (std::size_t i = 0; i < got.size(); ++i) CHECK(got[i] == doctest::Approx(want[i]).epsilon(1e-5));
}

}  // namespace

TEST_CASE("cascade_nodegraphs.mtlx: outputs read through three nodegraphs give the product of their images") {
    Evaluator e("nodegraphs/cascade_nodegraphs.mtlx");
    for (std::array<float, 2> uv : {std::array<float, 2>{0.3f, 0.6f}, std::array<float, 2>{0.71f, 0.12f}}) {
        // upstream3 reads the two images; upstream2 multiplies the first by grid.png and the second by
        // (1, 0.1, 0.1); upstream1 multiplies those by (1, 1, 0) and (0, 1, 1).
        const std::vector<float> cloth = e.at("upstream3/out", uv), grid = e.at("upstream3/out1", uv);
        CHECK(cloth != grid);
        const std::vector<float> out1{cloth[0] * grid[0], cloth[1] * grid[1], 0.0f};
        const std::vector<float> out2{0.0f, grid[1] * 0.1f, grid[2] * 0.1f};
        checkNear(e.at("top_upstream1_out1", uv), out1);
        checkNear(e.at("top_upstream1_out2", uv), out2);
        checkNear(e.at("upstream1/upstream1_out1", uv), out1);
        checkNear(e.at("upstream1/upstream1_out2", uv), out2);
        checkNear(e.at("upstream2/upstream2_out1", uv), {cloth[0] * grid[0], cloth[1] * grid[1], cloth[2] * grid[2]});
    }
}

TEST_CASE("organization.mtlx: a <dot type=\"filename\"> feeding an image gives the image it names") {
    Evaluator e("organization/organization.mtlx");
    // dot_filename's dot passes resources/Images/grid.png on to image_color3; cascade_nodegraphs.mtlx's
    // upstream3/out1 reads the same file directly (neither document declares a colour space).
    Evaluator direct("nodegraphs/cascade_nodegraphs.mtlx");
    for (std::array<float, 2> uv : {std::array<float, 2>{0.3f, 0.6f}, std::array<float, 2>{0.71f, 0.12f}})
        checkNear(e.at("dot_filename/out", uv), direct.at("upstream3/out1", uv));
}
