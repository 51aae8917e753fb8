// Every official stdlib nodedef with a data output evaluates at its defaults, through the embedded
// libraries and the CPU kernels, to a value of its type.
#include <doctest/doctest.h>

#include <cmath>
#include <set>

#include "corpus.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/io/reader.h"
#include "mxkit/library/library.h"

using namespace mxkit;

namespace {

// Nodes whose CPU kernels are not written yet. Each must still fail here, so that this list cannot go
// stale; the evaluator issue is not resolved while it is not empty.
const std::set<std::string> kPending = {
};

}  // namespace

TEST_CASE("every official stdlib nodedef with a data output evaluates at its defaults") {
    ReadResult official = readDocumentFromFile(corpusRoot() / "materialx/libraries/stdlib/stdlib_defs.mtlx");
    REQUIRE(official.document);
    LibrarySet libraries = loadLibraries(LibraryRootOptions{});
    SearchPath searchPath;
    for (const auto& root : libraries.roots()) searchPath.addLibraryRoot(root);

    std::size_t evaluated = 0, skipped = 0, pending = 0;
    std::vector<std::string> failures;
    for (const Element* nd : official.document->root.childElements("nodedef")) {
        std::vector<const Element*> outs = nd->childElements("output");
        bool data = !outs.empty();
        for (const Element* o : outs) data = data && eval::registerComponents(o->type()) > 0;
        if (!data) {  // closures, shaders, materials and string outputs
            ++skipped;
            continue;
        }
        Document doc;
        doc.file = std::make_shared<const std::string>("every_nodedef.mtlx");
        doc.root = makeElement("materialx");
        doc.root.setAttribute("version", "1.39");
        Element node = makeElement(std::string(nd->attribute("node")), "n");
        node.setAttribute("type", outs.size() == 1 ? std::string(outs[0]->type()) : std::string("multioutput"));
        node.setAttribute("nodedef", nd->name());
        doc.root.addChild(std::move(node));

        eval::LibraryLookup lookup(doc, libraries);
        eval::CompileOptions options;
        options.searchPath = &searchPath;
        eval::CompileResult compiled = eval::compile(doc, "n", "", lookup, options);
        bool isPending = kPending.count(std::string(nd->attribute("node"))) != 0;
        if (!compiled.program) {
            std::string why;
            for (const Diagnostic& d : compiled.diagnostics)
                if (d.severity == Severity::Error) why = d.message;
            if (isPending) ++pending;
            else failures.push_back(std::string(nd->name()) + ": " + why);
            continue;
        }
        CHECK_MESSAGE(!isPending, nd->name() << " evaluates now: take its node off kPending");
        std::vector<std::vector<float>> values = eval::evaluateAt(*compiled.program, {});
        bool ok = values.size() == outs.size();
        for (std::size_t i = 0; ok && i < outs.size(); ++i) {
            ok = static_cast<int>(values[i].size()) == eval::registerComponents(outs[i]->type());
            for (float v : values[i]) ok = ok && std::isfinite(v);
        }
        if (!ok) failures.push_back(std::string(nd->name()) + ": not a finite value of its type");
        else ++evaluated;
    }
    for (const std::string& f : failures) FAIL_CHECK(f);
    MESSAGE(evaluated << " nodedefs evaluated at their defaults; " << failures.size() << " failed; " << pending
                      << " pending (no kernel yet); " << skipped << " have closure, shader or string outputs");
    CHECK(evaluated > 600);
}
