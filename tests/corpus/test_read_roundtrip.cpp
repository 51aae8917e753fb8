// Every document of the official MaterialX corpus reads without error, and writing it back and reading
// that again gives an equal model.
#include <doctest/doctest.h>

#include "corpus.h"
#include "mxkit/io/reader.h"
#include "mxkit/io/writer.h"
#include "mxkit/resolve/loader.h"

using namespace mxkit;

TEST_CASE("every corpus document reads, and round-trips through the writer") {
    std::vector<std::filesystem::path> files = corpusDocuments("materialx");
    REQUIRE(files.size() > 150);  // the corpus holds 199 .mtlx files
    std::size_t read = 0;
    for (const auto& file : files) {
        CAPTURE(file.string());
        ReadResult first = readDocumentFromFile(file);
        for (const Diagnostic& d : first.diagnostics) CHECK_MESSAGE(d.severity != Severity::Error, formatDiagnostic(d));
        REQUIRE(first.document);
        std::string text = writeDocumentToString(*first.document).text;
        ReadResult second = readDocumentFromString(text, file.string() + " (rewritten)");
        REQUIRE(second.document);
        CHECK(first.document->root.sameContent(second.document->root));
        // Writing is stable: the rewritten document writes to the same text.
        CHECK(writeDocumentToString(*second.document).text == text);
        ++read;
    }
    MESSAGE("read and round-tripped " << read << " corpus documents");
}

TEST_CASE("corpus documents with XIncludes expand against the corpus root") {
    SearchPath searchPath;
    searchPath.addPath(corpusRoot() / "materialx");
    for (const auto& file : corpusDocuments("materialx/resources/Materials/TestSuite")) {
        CAPTURE(file.string());
        LoadResult loaded = loadDocument(file, searchPath);
        REQUIRE(loaded.document);
        for (const Diagnostic& d : loaded.diagnostics) CHECK_MESSAGE(d.severity != Severity::Error, formatDiagnostic(d));
    }
}
