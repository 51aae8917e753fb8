#pragma once
// What one document defines at its top level — nodedefs, implementations, typedefs, targetdefs, and every
// named element — worked out once per document and shared by every LibrarySet that loads it.
//
// A linter run builds one library set per library folder it meets, each holding the embedded libraries
// again. Building the NodeDef and ImplementationDef records anew for each set was most of what a set cost
// (about 4,000 instructions an element, nearly all of it allocation); a set now only files pointers to
// these records in its own indexes. The records depend on the document alone (the namespace in force at
// an element, its own or its document root's, qualifies its names; an including file's does not pass into
// a library file it includes), so one index serves every set.

#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/library/library.h"

namespace mxkit {

struct DocumentIndex {
    // A top-level element, in document order; XInclude elements are left out (a set follows them).
    struct Entry {
        const Element* element = nullptr;
        std::string_view name;  // qualified by the document's namespace; empty for an unnamed element
        // What the element defines, when it is one of these; at most one is set.
        const NodeDef* nodedef = nullptr;
        const ImplementationDef* implementation = nullptr;  // an <implementation> or a nodegraph with nodedef=
        const TypeDef* typeDef = nullptr;
        bool targetDef = false;  // a <targetdef>; targetInherit is its inherit= (qualified as written)
        std::string_view targetInherit;
    };
    std::vector<Entry> entries;

    // Storage the entries point into; deques, so that addresses stay put while the index is built.
    std::deque<NodeDef> nodeDefs;
    std::deque<ImplementationDef> implementations;
    std::deque<TypeDef> typeDefs;
    std::deque<std::string> qualifiedNames;  // names a namespace qualifies; others view the document
};

// The index of `document`, which must outlive it and stay unchanged (library sets keep both together).
std::shared_ptr<const DocumentIndex> indexDocument(const Document& document);

}  // namespace mxkit
