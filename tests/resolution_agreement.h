#pragma once
// The tools resolve a node to the same nodedef: every node that mxlint's definitions (lint::Definitions)
// resolve, mxeval's lookup (eval::LibraryLookup) and mxflatten's (FlattenDefinitions) resolve to the same
// nodedef, and a node lint cannot resolve neither can. Shared by the unit tests (tests/data) and the corpus
// tests (../shared/corpus).
#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "mxkit/eval/library_lookup.h"
#include "mxkit/flatten/definitions.h"
#include "mxkit/lint/context.h"
#include "mxkit/lint/rules/spec/spec_nodes.h"
#include "mxkit/resolve/loader.h"
#include "mxkit/semantics/inheritance.h"

namespace mxkit::test {

struct AgreementCount {
    std::size_t documents = 0, nodes = 0, resolved = 0;
    std::vector<std::string> disagreements;
};

// Where a nodedef element was read from: the tools each hold their own copy of a document's definitions,
// so the same nodedef is the same name at the same place.
inline std::string placeOf(const Element* nodedef) {
    if (!nodedef) return "none";
    return std::string(nodedef->name()) + " (" + nodedef->location.path() + ":" + std::to_string(nodedef->location.line) + ")";
}

inline void checkResolutionAgreement(const std::filesystem::path& file, const SearchPath& searchPath,
                                     const LibrarySet& libraries, AgreementCount& count) {
    LoadResult loaded = loadDocument(file, searchPath);
    if (!loaded.document) return;
    const Document& doc = *loaded.document;
    ++count.documents;
    lint::Definitions lintDefinitions(libraries, &doc);
    eval::LibraryLookup evalLookup(doc, libraries);
    FlattenDefinitions flattenDefinitions(doc, libraries);
    lint::spec::forEachNode(doc, [&](const Element& node, const Element& graph) {
        ++count.nodes;
        NodeDefResolution lint = lintDefinitions.resolveNodeDef(node);
        std::string why;
        // The namespace in force at the node, from its ancestry (lint works it out on its own).
        ElementPath path{&doc.root};
        if (&graph != &doc.root) path.push_back(&graph);
        path.push_back(&node);
        const std::string_view ns = activeNamespace(path);
        const Element* eval = evalLookup.nodedefIn(node, ns, why);
        FlattenDefinitions::Found flatten = flattenDefinitions.nodedefFor(node, why, ns);
        std::string lintPlace = placeOf(lint.nodedef ? lint.nodedef->element : nullptr);
        std::string evalPlace = placeOf(eval), flattenPlace = placeOf(flatten ? flatten.nodedef->element : nullptr);
        if (lint.nodedef) ++count.resolved;
        if (lintPlace != evalPlace || lintPlace != flattenPlace)
            count.disagreements.push_back(file.string() + ":" + std::to_string(node.location.line) + ": <" + node.category +
                                          " name=\"" + std::string(node.name()) + "\">: lint " + lintPlace + ", eval " +
                                          evalPlace + ", flatten " + flattenPlace);
    });
}

}  // namespace mxkit::test
