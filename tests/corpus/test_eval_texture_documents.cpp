// The official test suite's texture documents compile and evaluate against the embedded libraries; every
// graph output built on resources/Images/grid.png reads the image (no image warning) and varies across uv,
// so it is the image, not the default, that comes out.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "corpus.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/texture.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/io/reader.h"
#include "mxkit/library/library.h"

using namespace mxkit;

namespace {

bool mentionsGrid(const Element& element) {
    for (const Element* input : element.childElements("input"))
        if (input->attribute("value").find("grid.png") != std::string_view::npos) return true;
    for (const Element* child : element.childElements())
        if (mentionsGrid(*child)) return true;
    return false;
}

}  // namespace

TEST_CASE("the test suite's grid.png texture documents evaluate to the image") {
    const auto folder = std::filesystem::path("materialx/resources/Materials/TestSuite/stdlib/texture");
    LibrarySet libraries = loadLibraries(LibraryRootOptions{});
    SearchPath searchPath;
    searchPath.addPath(corpusRoot() / "materialx");
    for (const auto& root : libraries.roots()) searchPath.addLibraryRoot(root);

    const std::vector<eval::EvalPoint> points = [] {
        std::vector<eval::EvalPoint> p;
        for (int i = 0; i < 7; ++i) {
            eval::EvalPoint e;
            e.uv = {0.05f + 0.137f * static_cast<float>(i), 0.11f + 0.093f * static_cast<float>(i)};
            e.position = std::array<float, 3>{e.uv[0] * 2.0f - 1.0f, e.uv[1] * 2.0f - 1.0f, 0.3f};
            p.push_back(e);
        }
        return p;
    }();

    std::size_t graphs = 0;
    for (const auto& path : corpusDocuments(folder)) {
        ReadResult read = readDocumentFromFile(path);
        REQUIRE_MESSAGE(read.document, path);
        const Document& doc = *read.document;
        eval::LibraryLookup lookup(doc, libraries);
        // (element path, what holds the image nodes): nodegraph outputs, and top-level outputs of top-level nodes.
        std::vector<std::pair<std::string, const Element*>> targets;
        for (const Element* graph : doc.root.childElements("nodegraph"))
            for (const Element* out : graph->childElements("output"))
                if (eval::registerComponents(out->type()) > 0)
                    targets.emplace_back(std::string(graph->name()) + "/" + std::string(out->name()), graph);
        for (const Element* out : doc.root.childElements("output")) {
            if (eval::registerComponents(out->type()) <= 0) continue;
            for (const Element* node : doc.root.childElements())
                if (node->name() == out->attribute("nodename")) targets.emplace_back(std::string(out->name()), node);
        }
        for (const auto& [elementPath, holder] : targets) {
            if (!mentionsGrid(*holder)) continue;
            const std::string where = path.filename().string() + " " + elementPath;
            eval::CompileOptions options;
            options.searchPath = &searchPath;
            eval::CompileResult compiled = eval::compile(doc, elementPath, "", lookup, options);
            REQUIRE_MESSAGE(compiled.program, where);
            for (const Diagnostic& d : compiled.diagnostics)
                CHECK_MESSAGE((d.code != "eval/image" && !eval::isMissingTexture(d)), where << ": " << d.message);
            std::vector<std::vector<float>> first;
            bool varies = false, finite = true;
            for (const eval::EvalPoint& p : points) {
                std::vector<std::vector<float>> values = eval::evaluateAt(*compiled.program, p);
                for (const auto& v : values)
                    for (float x : v) finite = finite && std::isfinite(x);
                if (first.empty()) first = values;
                else if (values != first) varies = true;
            }
            CHECK_MESSAGE(finite, where);
            CHECK_MESSAGE(varies, where << " gives one value everywhere: the default, not the image");
            ++graphs;
        }
    }
    MESSAGE(graphs << " grid.png graph outputs evaluated");
    CHECK(graphs >= 30);
}
