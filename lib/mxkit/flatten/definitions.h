#pragma once
// The definitions a document's nodes resolve against while it is flattened: its own (inlined ones
// included) first, then the loaded libraries — the order eval::LibraryLookup uses, with the same
// LibrarySet::resolveNodeDef underneath, so that flattening and evaluation agree on every node.

#include <string>

#include "mxkit/library/library.h"

namespace mxkit {

class FlattenDefinitions {
public:
    FlattenDefinitions(const Document& document, const LibrarySet& libraries);

    struct Found {
        const NodeDef* nodedef = nullptr;
        const LibrarySet* set = nullptr;  // the set that holds it: own() or the libraries
    };
    // The nodedef of a node instance (nodedef= attribute, else by signature); `why` says what failed.
    Found nodedefFor(const Element& node, std::string& why) const;
    Found nodeDef(std::string_view name) const;
    // Whether a definition is core: in a library set file under a stdlib, pbrlib or bxdf folder. The
    // document's own definitions never are.
    bool isCore(const Found& found) const;
    // The nodegraph implementing a nodedef for every target (no target= attribute), in the set holding the
    // nodedef, else in the other; null when there is none.
    const Element* graphImplementation(const Found& found) const;

    const LibrarySet& own() const { return own_; }

private:
    LibrarySet own_;
    const LibrarySet& libraries_;
};

}  // namespace mxkit
