// Every node of every corpus document resolves to the same nodedef in lint, eval and flatten
// (tests/resolution_agreement.h).
#include <doctest/doctest.h>

#include "../resolution_agreement.h"
#include "corpus.h"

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
