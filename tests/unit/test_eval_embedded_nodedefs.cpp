// Every nodedef of the embedded libraries that the cpu target implements (whatever libraries/ holds: a new
// library is covered the moment it is embedded) has a cpu implementation and evaluates at its defaults to
// values of its output types.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/library/library.h"
#include "mxkit/library/target_types.h"

using namespace mxkit;

namespace {

// Nodedefs that have their implementation but cannot be evaluated yet. Each must still fail here, so that
// the list cannot go stale. (ND_UsdUVTexture, version 2.2, which inherits all its inputs from
// ND_UsdUVTexture_23, was one until the compiler took a nodedef's inherited inputs.)
const std::set<std::string> kPending = {};

// A document holding one instance of `nodedef`, named "n", with no inputs set.
Document instanceOf(const LibrarySet& libraries, const NodeDef& nodedef) {
    Document doc;
    doc.file = std::make_shared<const std::string>("every_embedded_nodedef.mtlx");
    doc.root = makeElement("materialx");
    doc.root.setAttribute("version", "1.39");
    Element node = makeElement(nodedef.node, "n");
    node.setAttribute("type", libraries.outputType(nodedef));
    node.setAttribute("nodedef", nodedef.name);
    doc.root.addChild(std::move(node));
    return doc;
}

}  // namespace

TEST_CASE("every embedded nodedef the cpu target implements evaluates at its defaults") {
    LibrarySet libraries = loadLibraries(LibraryRootOptions{});
    SearchPath searchPath;
    for (const auto& root : libraries.roots()) searchPath.addLibraryRoot(root);
    const std::vector<std::string> unimplemented = unimplementedTypes(libraries, "cpu");
    REQUIRE_MESSAGE(!unimplemented.empty(), "the cpu targetdef declares the types it does not implement");
    const std::vector<std::string> accepted = libraries.matchingTargets("cpu");

    std::size_t evaluated = 0, textual = 0, notImplemented = 0, pending = 0;
    std::set<std::string> libraryFiles;
    std::vector<std::string> failures;
    for (const NodeDef* nodedef : libraries.nodeDefs()) {
        if (!nodedef->target.empty() && std::find(accepted.begin(), accepted.end(), nodedef->target) == accepted.end()) continue;
        const std::vector<PortDef> outputs = libraries.allOutputs(*nodedef);
        if (!implementable(outputs, unimplemented)) {
            ++notImplemented;
            continue;
        }
        libraryFiles.insert(libraries.fileOf(nodedef->element)->path.parent_path().filename().string());
        if (!libraries.implementationFor(nodedef->name, "cpu")) {
            failures.push_back(nodedef->name + ": no cpu implementation");
            continue;
        }
        // Values of types with no register (string and filename outputs) are text, which the evaluator
        // passes on inside a graph and does not give as a result: having the implementation is what there is
        // to check of them alone.
        bool registers = true;
        for (const PortDef& o : outputs) registers = registers && eval::registerComponents(o.type) > 0;
        if (!registers) {
            ++textual;
            continue;
        }
        Document doc = instanceOf(libraries, *nodedef);
        eval::LibraryLookup lookup(doc, libraries);
        eval::CompileOptions options;
        options.searchPath = &searchPath;
        eval::CompileResult compiled = eval::compile(doc, "n", "", lookup, options);
        const bool isPending = kPending.count(nodedef->name) != 0;
        if (!compiled.program) {
            std::string why;
            for (const Diagnostic& d : compiled.diagnostics)
                if (d.severity == Severity::Error) why = d.message;
            if (isPending) ++pending;
            else failures.push_back(nodedef->name + ": " + why);
            continue;
        }
        CHECK_MESSAGE(!isPending, nodedef->name << " evaluates now: take it off kPending");
        std::vector<std::vector<float>> values = eval::evaluateAt(*compiled.program, {});
        bool ok = values.size() == outputs.size();
        for (std::size_t i = 0; ok && i < outputs.size(); ++i) {
            ok = static_cast<int>(values[i].size()) == eval::registerComponents(outputs[i].type);
            for (float v : values[i]) ok = ok && std::isfinite(v);
        }
        if (ok) ++evaluated;
        else failures.push_back(nodedef->name + ": not a finite value of its output types");
    }
    for (const std::string& f : failures) FAIL_CHECK(f);
    MESSAGE(evaluated << " embedded nodedefs evaluated at their defaults, " << textual << " with text outputs implemented, "
                      << pending << " pending; " << notImplemented << " not implemented by cpu (closures, shaders, "
                      << "materials); libraries: " << libraryFiles.size());
    CHECK(pending == kPending.size());
    // stdlib, pbrlib and bxdf at least.
    CHECK(libraryFiles.count("stdlib") + libraryFiles.count("pbrlib") + libraryFiles.count("bxdf") == 3);
    CHECK(evaluated > 650);
}
