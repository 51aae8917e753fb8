#pragma once
// The definitions a document's nodes resolve against while it is flattened: its own (inlined ones
// included) first, then the loaded libraries, resolved by semantics/resolution.h as eval and lint resolve
// them, so that the tools agree on every node.

#include <string>

#include "mxkit/semantics/resolution.h"

namespace mxkit {

// The shared lookup (semantics/resolution.h), plus what flattening asks of a definition.
class FlattenDefinitions : public DocumentDefinitions {
public:
    using DocumentDefinitions::DocumentDefinitions;
    // Whether a definition is core: in a library set file under a stdlib, pbrlib or bxdf folder. The
    // document's own definitions never are.
    bool isCore(const Found& found) const;
    // The nodegraph implementing a nodedef for every target (no target= attribute), in the set holding the
    // nodedef, else in the other; null when there is none.
    const Element* graphImplementation(const Found& found) const;
};

}  // namespace mxkit
