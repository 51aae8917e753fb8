#pragma once
// Graph flattening: every instance of a node that a non-core library implements with a nodegraph is
// replaced by that graph's nodes, recursively, so that the document needs only the core libraries.
//
// For one instance: each node of the graph is copied beside the instance under a unique name
// (<instance>_<node>, then _2, _3 ... on a clash); inputs bound to the interface (interfacename=) take the
// instance's connection, else its value, else the nodedef's default value, else its defaultgeomprop (a
// geometric node added once per container), else zero — exactly how the evaluator binds a nodedef's
// inputs; every connection to the instance (output= choosing among several outputs) is rewired to what
// the graph's output is connected to. Filenames in the graph are rebased from the library file, with the
// instance's [tokens] substituted. Nodedefs are resolved as the evaluator resolves them (definitions.h).

#include <cstddef>
#include <optional>
#include <string>

#include "mxkit/library/library.h"
#include "mxkit/model/diagnostic.h"
#include "mxkit/model/document.h"
#include "mxkit/resolve/search_path.h"

namespace mxkit {

struct GraphFlattenOptions {
    std::size_t maxDepth = 64;            // graphs expanded inside graphs; deeper is an error (or recursion)
    std::size_t maxExpansions = 100000;   // instances replaced in one document
};

// Returns the number of instances replaced. Filenames of the document must be rebased already.
std::size_t flattenGraphs(Document& document, const LibrarySet& libraries, const SearchPath& searchPath,
                          Diagnostics& diagnostics, const GraphFlattenOptions& options = {});

// The value text of zero for a data type ("0", "false", "0, 0, 0", ...); empty for string and filename, and
// nothing for types with no value (closures, shaders).
std::optional<std::string> zeroValue(std::string_view type);

}  // namespace mxkit
