// Every document of the MaterialX test suite flattens (with and without --flatten-graphs, against the
// corpus root as search path) without crashing, the result reads back, and wherever an output of the
// original evaluates, the flattened document's output evaluates to the same values.
#include <doctest/doctest.h>

#include <cmath>
#include <unistd.h>

#include "corpus.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/flatten/flatten.h"
#include "mxkit/io/reader.h"
#include "mxkit/io/writer.h"
#include "mxkit/resolve/loader.h"

using namespace mxkit;
namespace fs = std::filesystem;

namespace {

// The outputs to compare: every output of every top-level nodegraph, and top-level outputs.
std::vector<std::string> outputPaths(const Document& doc) {
    std::vector<std::string> paths;
    for (const Element* top : doc.root.childElements()) {
        if (top->category == "output") paths.emplace_back(top->name());
        if (top->category == "nodegraph" && !top->hasAttribute("nodedef"))
            for (const Element* out : top->childElements("output"))
                paths.push_back(std::string(top->name()) + "/" + std::string(out->name()));
    }
    return paths;
}

std::optional<std::vector<std::vector<float>>> evaluate(const Document& doc, const std::string& path,
                                                        const LibrarySet& libraries, const SearchPath& searchPath,
                                                        std::array<float, 2> uv) {
    eval::LibraryLookup lookup(doc, libraries);
    eval::CompileOptions options;
    options.searchPath = &searchPath;
    eval::CompileResult compiled = eval::compile(doc, path, "", lookup, options);
    if (!compiled.program) return std::nullopt;
    eval::EvalPoint point;
    point.uv = uv;
    return eval::evaluateAt(*compiled.program, point);
}

}  // namespace

TEST_CASE("every test-suite document flattens and reads back - evaluation agrees before and after") {
    fs::path searchRoot = corpusRoot() / "materialx";
    LibrarySet libraries = loadLibraries(LibraryRootOptions{});
    SearchPath searchPath;
    searchPath.addPath(searchRoot);
    for (const fs::path& root : libraries.roots()) searchPath.addLibraryRoot(root);
    fs::path scratch = fs::temp_directory_path() / ("mxkit_flatten_corpus_" + std::to_string(::getpid()));
    fs::create_directories(scratch);

    std::size_t documents = 0, flattened = 0, graphsFlattened = 0, compared = 0, notEvaluable = 0;
    std::vector<std::string> failures;
    for (const fs::path& file : corpusDocuments("materialx/resources/Materials/TestSuite")) {
        ++documents;
        for (bool graphs : {false, true}) {
            FlattenOptions options;
            options.flattenGraphs = graphs;
            FlattenResult r = flattenDocument(file, searchPath, libraries, options);
            if (!r.document) {
                std::string why;
                for (const Diagnostic& d : r.diagnostics)
                    if (d.severity == Severity::Error) why += "\n  " + formatDiagnostic(d);
                failures.push_back(file.string() + (graphs ? " (--flatten-graphs)" : "") + " did not flatten:" + why);
                continue;
            }
            ++flattened;
            graphsFlattened += r.graphsFlattened;
            fs::path out = scratch / (graphs ? "graphs.mtlx" : "plain.mtlx");
            Document result = *r.document;
            if (std::optional<Diagnostic> failed = writeFlattened(std::move(*r.document), out, PathStyle::Relative)) {
                failures.push_back(file.string() + ": " + failed->message);
                continue;
            }
            ReadResult back = readDocumentFromFile(out);
            if (!back.document) {
                failures.push_back(file.string() + (graphs ? " (--flatten-graphs)" : "") + ": the result does not read back");
                continue;
            }
            if (!graphs) continue;
            LoadResult original = loadDocument(file, searchPath);
            if (!original.document) continue;
            for (const std::string& path : outputPaths(*original.document)) {
                std::array<float, 2> uv{0.3f, 0.7f};
                std::optional<std::vector<std::vector<float>>> before = evaluate(*original.document, path, libraries, searchPath, uv);
                if (!before) {
                    ++notEvaluable;
                    continue;
                }
                std::optional<std::vector<std::vector<float>>> after = evaluate(*back.document, path, libraries, searchPath, uv);
                bool same = after && after->size() == before->size();
                for (std::size_t i = 0; same && i < before->size(); ++i) {
                    same = (*after)[i].size() == (*before)[i].size();
                    for (std::size_t k = 0; same && k < (*before)[i].size(); ++k) {
                        float a = (*before)[i][k], b = (*after)[i][k];
                        same = (std::isnan(a) && std::isnan(b)) || std::fabs(a - b) <= 1e-5f * std::max(1.0f, std::fabs(a));
                    }
                }
                if (same) ++compared;
                else failures.push_back(file.string() + ": " + path + " evaluates differently after flattening");
            }
        }
    }
    std::error_code ec;
    fs::remove_all(scratch, ec);
    for (const std::string& f : failures) FAIL_CHECK(f);
    MESSAGE(documents << " test-suite documents; " << flattened << " flattenings written and read back (with and without "
                      << "--flatten-graphs); " << graphsFlattened << " graph instances flattened; " << compared
                      << " outputs evaluate the same before and after; " << notEvaluable
                      << " outputs not evaluable before (closures, shaders, images)");
    CHECK(documents > 100);
}
