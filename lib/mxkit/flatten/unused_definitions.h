#pragma once
// Dropping the definitions a document does not use: nodedefs no node resolves to (directly, through
// nodedef inheritance, or from inside a used nodegraph implementation), their implementations and
// implementing nodegraphs, and typedefs no kept element names as its type. Every other top-level element
// (nodes, compound nodegraphs, materials, looks, geompropdefs, targetdefs, units...) stays.

#include <cstddef>

#include "mxkit/library/library.h"
#include "mxkit/model/document.h"

namespace mxkit {

// Whether a top-level element is a definition that dropUnusedDefinitions weighs: a nodedef, an
// implementation, a typedef, or a nodegraph implementing a nodedef.
bool isDefinitionElement(const Element& element);

// Returns the number of top-level definitions removed. A comment standing right before a removed
// definition (its description) goes with it.
std::size_t dropUnusedDefinitions(Document& document, const LibrarySet& libraries);

}  // namespace mxkit
