// Every filename input of the MaterialX test suite resolves (fileprefix, [tokens], <UDIM> = 1001) to a
// file that exists exactly when the corpus holds it, looked up against the corpus root as MaterialX's own
// test runner does, by the function every tool locates files with (semantics/file_reference.h).
#include <doctest/doctest.h>

#include <functional>
#include <map>

#include "corpus.h"
#include "mxkit/semantics/file_reference.h"
#include "mxkit/resolve/loader.h"

using namespace mxkit;

namespace {

struct ResolvedInput {
    std::string where;  // "file:line:col"
    std::string graph;  // name of the nearest enclosing nodegraph, if any
    std::string text;   // after fileprefix, tokens and <UDIM>
    std::vector<std::string> unresolved;
    std::optional<std::filesystem::path> located;
};

// Tokens of the nodedef a nodegraph implements: what an instance of that nodedef would supply by default.
std::map<std::string, std::string> nodedefTokens(const Element& root, const ElementPath& path) {
    std::map<std::string, std::string> tokens;
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
        if ((*it)->category != "nodegraph" || !(*it)->hasAttribute("nodedef")) continue;
        if (const Element* nd = root.findChild((*it)->attribute("nodedef")))
            for (const Element* t : nd->childElements("token"))
                if (t->hasAttribute("value")) tokens.emplace(std::string(t->name()), std::string(t->attribute("value")));
        break;
    }
    return tokens;
}

std::vector<ResolvedInput> resolveAll(const Document& doc, const SearchPath& searchPath) {
    std::vector<ResolvedInput> found;
    ElementPath path;
    std::function<void(const Element&)> walk = [&](const Element& e) {
        path.push_back(&e);
        if (e.category == "input" && e.type() == "filename" && !e.attribute("value").empty()) {
            SubstitutionResult value = resolveFilenameValue(path, nodedefTokens(doc.root, path));
            SubstitutionContext geometry;
            geometry.udim = 1001;
            SubstitutionResult full = substituteFilename(value.text, geometry);
            ResolvedInput r{e.location.str(), {}, full.text, full.unresolved, {}};
            for (const Element* p : path)
                if (p->category == "nodegraph") r.graph = std::string(p->name());
            // Located as every tool locates it: a tile set by its tile 1001.
            FileReference ref = resolveFileReference(path, searchPath, nodedefTokens(doc.root, path));
            if (ref.kind == FileReference::Kind::File && ref.found()) r.located = ref.located;
            for (const FileTile& tile : ref.tiles)
                if (tile.udim == 1001) r.located = tile.file;
            found.push_back(std::move(r));
        }
        for (const Element& c : e.children)
            if (c.isElement()) walk(c);
        path.pop_back();
    };
    walk(doc.root);
    return found;
}

}  // namespace

TEST_CASE("filename inputs of the test suite resolve to the corpus images") {
    const std::filesystem::path base = corpusRoot() / "materialx";
    SearchPath searchPath;
    searchPath.addPath(base);
    std::size_t inputs = 0, located = 0, absent = 0, documents = 0;
    for (const auto& file : corpusDocuments("materialx/resources/Materials/TestSuite")) {
        LoadResult loaded = loadDocument(file, searchPath);
        REQUIRE(loaded.document);
        std::vector<ResolvedInput> all = resolveAll(*loaded.document, searchPath);
        documents += all.empty() ? 0 : 1;
        for (const ResolvedInput& r : all) {
            CAPTURE(r.where);
            CAPTURE(r.text);
            ++inputs;
            std::error_code ec;
            bool exists = std::filesystem::is_regular_file(base / r.text, ec);
            if (exists) {
                CHECK(r.unresolved.empty());
                REQUIRE(r.located);
                CHECK(std::filesystem::equivalent(*r.located, base / r.text, ec));
                ++located;
            } else {
                // Names the corpus does not ship (invalid.png, brass_color.jpg) must not be "found" elsewhere.
                CHECK_FALSE(r.located);
                ++absent;
            }
        }
    }
    MESSAGE(inputs << " filename inputs in " << documents << " documents: " << located << " located, " << absent
                   << " naming files the corpus lacks");
    CHECK(inputs > 100);
    CHECK(located > 90);
}

TEST_CASE("fileprefix and token documents of the test suite resolve to existing files") {
    const std::filesystem::path base = corpusRoot() / "materialx";
    SearchPath searchPath;
    searchPath.addPath(base);
    auto resolveFile = [&](const char* relative) {
        LoadResult loaded = loadDocument(base / "resources/Materials/TestSuite" / relative, searchPath);
        REQUIRE(loaded.document);
        std::map<std::string, ResolvedInput> byGraph;
        for (ResolvedInput& r : resolveAll(*loaded.document, searchPath)) byGraph.emplace(r.graph, std::move(r));
        return byGraph;
    };

    auto units = resolveFile("stdlib/units/texture_units.mtlx");
    REQUIRE(units.count("Unit_test_inputGraph"));
    CHECK(units["Unit_test_inputGraph"].text == "resources/Images/grid.png");
    CHECK(units["Unit_test_inputGraph"].located);

    auto tokens = resolveFile("stdlib/texture/token_graph.mtlx");
    CHECK(tokens["Parent_Token_Graph"].text == "resources/Images/cloth.png");
    CHECK(tokens["Parent_Token_Graph"].located);
    CHECK(tokens["NG_token"].text == "resources/Images/grid.png");
    CHECK(tokens["NG_token"].located);
    // Sibling tokens, and the nearer token over the (ignored) top-level one; the corpus lacks both images.
    CHECK(tokens["Sibling_Token"].text == "resources/Images/wood_color.jpg");
    CHECK(tokens["Tokenized_Image_top_level"].text == "resources/Images/brass_color.png");

    // The udim document: the first tile stands for the rest.
    bool sawUdim = false;
    for (const auto& file : corpusDocuments("materialx/resources/Materials/TestSuite")) {
        LoadResult loaded = loadDocument(file, searchPath);
        REQUIRE(loaded.document);
        for (const ResolvedInput& r : resolveAll(*loaded.document, searchPath)) {
            if (r.text != "resources/Images/grid_udim/grid.1001.png") continue;
            sawUdim = true;
            CHECK(r.located);
        }
    }
    CHECK(sawUdim);
}
