// MaterialX test-suite materials whose shader node is the document's own (a custom nodedef, in the file or
// XIncluded): mxbake bakes them, the baked document lints clean on its own, carries the definitions the
// shader needs, and its inputs re-evaluate at texel centres to what the source graphs give there.
#include <doctest/doctest.h>

#include <cmath>
#include <unistd.h>

#include "corpus.h"
#include "mxkit/bake/baker.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/lint/linter.h"
#include "mxkit/model/value.h"
#include "mxkit/resolve/loader.h"

using namespace mxkit;
namespace fs = std::filesystem;

namespace {

constexpr int kSide = 8;

struct Corpus {
    fs::path root = corpusRoot() / "materialx";
    LibrarySet libraries = loadLibraries(LibraryRootOptions{});
    SearchPath searchPath;
    Corpus() {
        searchPath.addPath(root);
        for (const fs::path& r : libraries.roots()) searchPath.addLibraryRoot(r);
    }
    // A test-suite document with its XIncludes expanded, by its path below TestSuite/.
    Document load(const std::string& testSuitePath) const {
        const fs::path file = root / "resources/Materials/TestSuite" / testSuitePath;
        REQUIRE(fs::exists(file));
        LoadResult loaded = loadDocument(file, searchPath);
        REQUIRE(loaded.document);
        return std::move(*loaded.document);
    }
};

std::vector<float> valueAt(const Document& doc, const std::string& path, const Corpus& corpus, int x, int y) {
    eval::LibraryLookup lookup(doc, corpus.libraries);
    eval::CompileOptions options;
    options.searchPath = &corpus.searchPath;
    eval::CompileResult compiled = eval::compile(doc, path, "", lookup, options);
    std::string why;
    for (const Diagnostic& d : compiled.diagnostics) why += formatDiagnostic(d) + "\n";
    REQUIRE_MESSAGE(compiled.program, path << ": " << why);
    bake::RenderRequest grid;
    grid.grid = {kSide, kSide};
    return eval::evaluateAt(*compiled.program, bake::texelPoint(grid, x, y)).at(0);
}

// Bakes the materials of `source` into `folder`, checks that the baked document lints clean, and returns
// it, read back from disk with its includes.
Document bakeAndRead(const Document& source, const fs::path& folder, const Corpus& corpus) {
    bake::BakeOptions options;
    options.output = folder;
    options.width = options.height = kSide;
    options.format = bake::ImageFormat::Exr;
    options.depth = bake::BitDepth::Float;
    options.threads = 1;
    options.allowMissing = true;  // the corpus holds no images: the bake takes the defaults mxeval gives
    options.searchPath = &corpus.searchPath;
    bake::BakeResult r = bake::bake(source, corpus.libraries, options);
    std::string why;
    for (const Diagnostic& d : r.diagnostics) why += formatDiagnostic(d) + "\n";
    REQUIRE_MESSAGE(r.status == bake::BakeResult::Status::Ok, source.path() << ": " << why);
    REQUIRE(r.document);

    // Lint clean: no error, with nothing but the embedded libraries and no search path of the source's.
    lint::LintOptions lintOptions;
    lintOptions.environmentSearchPath = false;
    lintOptions.useConfig = false;
    lint::Linter linter(lintOptions);
    lint::FileLint lint = linter.lintFile(*r.document);
    REQUIRE_FALSE(lint.fatal);
    for (const lint::Finding& f : lint.findings)
        CHECK_MESSAGE(f.diagnostic.severity != Severity::Error, formatDiagnostic(f.diagnostic));

    LoadResult loaded = loadDocument(*r.document, corpus.searchPath);
    REQUIRE(loaded.document);
    return std::move(*loaded.document);
}

}  // namespace

TEST_CASE("bake corpus: a material on an XIncluded custom shader bakes and re-evaluates (brass_wire_mesh)") {
    Corpus corpus;
    const Document source = corpus.load("libraries/metal/brass_wire_mesh.mtlx");
    const fs::path folder = fs::temp_directory_path() / ("mxkit_bake_corpus_" + std::to_string(::getpid()));
    const Document baked = bakeAndRead(source, folder, corpus);

    CHECK(baked.root.findChild("ND_TestMetal"));
    CHECK(baked.root.findChild("NG_TestMetal"));
    const Element* shader = baked.root.findChild("shaderref0");
    const Element* original = source.root.findChild("shaderref0");
    REQUIRE(shader);
    REQUIRE(original);
    int compared = 0;
    for (const Element* in : original->childElements("input")) {
        if (!in->hasAttribute("nodegraph")) continue;
        const std::string path = std::string(in->attribute("nodegraph")) + "/" + std::string(in->attribute("output"));
        const Element* bakedInput = shader->findChild(in->name());
        REQUIRE(bakedInput);
        for (auto [x, y] : std::initializer_list<std::pair<int, int>>{{0, 0}, {kSide - 1, 0}, {3, 4}, {0, kSide - 1}, {kSide - 1, kSide - 1}}) {
            const std::vector<float> want = valueAt(source, path, corpus, x, y);
            std::vector<float> got;
            if (std::string_view image = bakedInput->attribute("nodename"); !image.empty()) {
                got = valueAt(baked, std::string(image), corpus, x, y);
            } else {
                ValueResult v = parseValue(std::string(bakedInput->type()), bakedInput->attribute("value"));
                REQUIRE(v);
                got = v.value->floats;
            }
            REQUIRE(got.size() == want.size());
            for (std::size_t c = 0; c < want.size(); ++c)
                CHECK_MESSAGE(std::fabs(got[c] - want[c]) <= 1e-5f * std::max(1.0f, std::fabs(want[c])), path << " at " << x << "," << y);
        }
        ++compared;
    }
    CHECK(compared == 3);
    std::error_code ec;
    fs::remove_all(folder, ec);
}

TEST_CASE("bake corpus: a custom shader defined in the document keeps its nodedef and graph (network_surfaceshader)") {
    Corpus corpus;
    const Document source = corpus.load("pbrlib/surfaceshader/network_surfaceshader.mtlx");
    const fs::path folder = fs::temp_directory_path() / ("mxkit_bake_corpus_net_" + std::to_string(::getpid()));
    const Document baked = bakeAndRead(source, folder, corpus);
    CHECK(baked.root.findChild("ND_network_surface"));
    CHECK(baked.root.findChild("NG_network_surface"));
    CHECK(baked.root.findChild("N_surfaceshader"));
    CHECK(baked.root.findChild("N_surfacematerial"));
    // The shader's filename (found on the search path at the corpus root) names the same image from the
    // baked document's folder.
    const Element* file = baked.root.findChild("N_surfaceshader")->findChild("base_color_filename");
    REQUIRE(file);
    std::error_code ec;
    CHECK_MESSAGE(fs::equivalent(folder / std::string(file->attribute("value")), corpus.root / "resources/Images/grid.png", ec),
                  file->attribute("value"));
    fs::remove_all(folder, ec);
}
