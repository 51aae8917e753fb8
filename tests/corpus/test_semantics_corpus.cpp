// Every node of every corpus document resolves to the same nodedef in lint, eval and flatten
// (tests/resolution_agreement.h).
#include <doctest/doctest.h>

#include "../resolution_agreement.h"
#include "corpus.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"

using namespace mxkit;

TEST_CASE("lint, eval and flatten resolve every node of the corpus to the same nodedef") {
    LibrarySet libraries = loadLibraries(LibraryRootOptions{});
    SearchPath searchPath;
    searchPath.addPath(corpusRoot() / "materialx");
    for (const std::filesystem::path& root : libraries.roots()) searchPath.addLibraryRoot(root);
    test::AgreementCount count;
    for (const std::filesystem::path& file : corpusDocuments("materialx"))
        test::checkResolutionAgreement(file, searchPath, libraries, count);
    MESSAGE(count.documents << " documents, " << count.nodes << " nodes, " << count.resolved << " resolved");
    CHECK(count.documents > 150);
    CHECK(count.resolved > 3000);
    for (const std::string& d : count.disagreements) FAIL_CHECK(d);
}

// The compound graph's texcoord input has only defaultgeomprop="UV0" ("'checkerboard1/out' has no output").
TEST_CASE("defaultgeomprop.mtlx: the checkerboard reads the texture coordinates through its interface input") {
    std::filesystem::path file = corpusRoot() / "materialx/resources/Materials/TestSuite/stdlib/defaultgeomprop/defaultgeomprop.mtlx";
    LibrarySet libraries = loadLibraries(LibraryRootOptions{});
    SearchPath searchPath;
    for (const std::filesystem::path& root : libraries.roots()) searchPath.addLibraryRoot(root);
    LoadResult loaded = loadDocument(file, searchPath);
    REQUIRE(loaded.document);
    eval::LibraryLookup lookup(*loaded.document, libraries);
    eval::CompileResult compiled = eval::compile(*loaded.document, "checkerboard1/out", "", lookup);
    REQUIRE(compiled.program);
    // 8x8 squares: (0.15, 0.05) lies in square (1, 0), color1 (white); (0.05, 0.05) in (0, 0), color2 (black).
    for (auto [u, expected] : {std::pair{0.15f, 1.0f}, std::pair{0.05f, 0.0f}}) {
        eval::EvalPoint point;
        point.uv = {u, 0.05f};
        CHECK(eval::evaluateAt(*compiled.program, point) == std::vector<std::vector<float>>{{expected, expected, expected}});
    }
}
