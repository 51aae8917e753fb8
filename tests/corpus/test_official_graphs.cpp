// mxkit writes its own nodegraphs for the data nodes of nprlib and of bxdf's translation library. Here each
// is evaluated against the official graph of the same name, run by the same evaluator: the official library
// folder is put in front of the embedded libraries, so its graphs replace mxkit's while the stdlib kernels
// they are made of stay the same. Every input gets pseudo-random values, several times over.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <string>

#include "corpus.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/io/reader.h"
#include "mxkit/library/library.h"

using namespace mxkit;

namespace {

// A small deterministic generator, so that a failure can be replayed.
struct Random {
    std::uint32_t state;
    float next(float low, float high) {
        state = state * 1664525u + 1013904223u;
        return low + (high - low) * static_cast<float>(state >> 8) / static_cast<float>(1u << 24);
    }
};

std::string randomValue(const std::string& type, Random& random) {
    auto numbers = [&](int n, float low, float high) {
        std::string out;
        for (int i = 0; i < n; ++i) out += (i ? ", " : "") + std::to_string(random.next(low, high));
        return out;
    };
    if (type == "boolean") return random.next(0, 1) < 0.5f ? "false" : "true";
    if (type == "float") return numbers(1, 0.0f, 1.0f);
    if (type == "color3") return numbers(3, 0.0f, 1.0f);
    if (type == "vector3") return numbers(3, -1.0f, 1.0f);
    return "";
}

// The values of every output of a node of `nodedef` with the given inputs, or an error.
std::vector<std::vector<float>> evaluate(const Element& nodedef, const std::vector<std::pair<std::string, std::string>>& inputs,
                                         const LibrarySet& libraries, std::string& error) {
    Document doc;
    doc.file = std::make_shared<const std::string>("official_graphs.mtlx");
    doc.root = makeElement("materialx");
    doc.root.setAttribute("version", "1.39");
    std::vector<const Element*> outs = nodedef.childElements("output");
    Element node = makeElement(std::string(nodedef.attribute("node")), "n");
    node.setAttribute("type", outs.size() == 1 ? std::string(outs[0]->type()) : std::string("multioutput"));
    node.setAttribute("nodedef", nodedef.name());
    for (const auto& [name, value] : inputs) {
        Element in = makeElement("input", name);
        in.setAttribute("type", std::string(nodedef.findChild(name)->type()));
        in.setAttribute("value", value);
        node.addChild(std::move(in));
    }
    doc.root.addChild(std::move(node));
    eval::LibraryLookup lookup(doc, libraries);
    eval::CompileOptions options;
    eval::CompileResult compiled = eval::compile(doc, "n", "", lookup, options);
    if (!compiled.program) {
        for (const Diagnostic& d : compiled.diagnostics)
            if (d.severity == Severity::Error) error = d.message;
        return {};
    }
    return eval::evaluateAt(*compiled.program, {});
}

// Compares mxkit's graphs for the nodedefs of `file` (below the corpus's libraries/) with the official ones
// of `officialRoot`; returns how many nodedefs were compared.
std::size_t compareGraphs(const std::string& file, const std::string& officialRoot, const std::set<std::string>& skip) {
    ReadResult read = readDocumentFromFile(corpusRoot() / "materialx/libraries" / file);
    REQUIRE(read.document);
    LibrarySet ours = loadLibraries(LibraryRootOptions{});
    LibraryRootOptions withOfficial;
    withOfficial.extraRoots = {corpusRoot() / "materialx/libraries" / officialRoot};
    LibrarySet official = loadLibraries(withOfficial);

    std::size_t compared = 0;
    Random random{12345u};
    for (const Element* nd : read.document->root.childElements("nodedef")) {
        if (skip.count(std::string(nd->name()))) continue;
        for (int round = 0; round < 8; ++round) {
            std::vector<std::pair<std::string, std::string>> inputs;
            for (const Element* in : nd->childElements("input"))
                inputs.emplace_back(std::string(in->name()), randomValue(std::string(in->type()), random));
            std::string ourError, officialError;
            auto a = evaluate(*nd, inputs, ours, ourError);
            auto b = evaluate(*nd, inputs, official, officialError);
            CAPTURE(nd->name());
            CAPTURE(round);
            REQUIRE_MESSAGE(ourError.empty(), "mxkit's graph: " << ourError);
            REQUIRE_MESSAGE(officialError.empty(), "the official graph: " << officialError);
            REQUIRE(a.size() == b.size());
            std::vector<const Element*> outs = nd->childElements("output");
            for (std::size_t o = 0; o < a.size(); ++o) {
                REQUIRE(a[o].size() == b[o].size());
                for (std::size_t c = 0; c < a[o].size(); ++c)
                    CHECK_MESSAGE(std::abs(a[o][c] - b[o][c]) <= 1e-5f * (1.0f + std::abs(b[o][c])),
                                  outs[o]->name() << "[" << c << "]: mxkit " << a[o][c] << ", official " << b[o][c]);
            }
        }
        ++compared;
    }
    return compared;
}

}  // namespace

TEST_CASE("mxkit's nprlib graphs compute what the official ones compute") {
    // viewdirection is a kernel in mxkit (the official library has no graph for it).
    CHECK(compareGraphs("nprlib/nprlib_defs.mtlx", "nprlib", {"ND_viewdirection_vector3"}) == 2);
}

TEST_CASE("mxkit's translation graphs compute what the official ones compute") {
    // Not standard_surface_to_gltf_pbr: its official graph uses pbrlib's roughness_anisotropy, which has no
    // CPU kernel (mxkit's graph inlines the formula); tests/libraries/official_libraries_tests.json checks it.
    std::size_t compared = 0;
    for (const char* file : {"open_pbr_to_standard_surface.mtlx", "standard_surface_to_open_pbr.mtlx", "standard_surface_to_usd.mtlx"})
        compared += compareGraphs(std::string("bxdf/translation/") + file, "bxdf/translation", {});
    CHECK(compared == 3);
}
