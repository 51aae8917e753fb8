#pragma once
// The definitions a document's nodes resolve against: the document's own first, then the loaded libraries
// — MaterialX's order, since it imports libraries without replacing what a document defines. Evaluation
// (eval::LibraryLookup) and flattening use this one lookup, so they agree on every node.

#include <string>
#include <string_view>

#include "mxkit/library/library.h"

namespace mxkit {

class DocumentDefinitions {
public:
    DocumentDefinitions(const Document& document, const LibrarySet& libraries);

    struct Found {
        const NodeDef* nodedef = nullptr;
        const LibrarySet* set = nullptr;  // the set that holds it: own() or libraries()
        explicit operator bool() const { return nodedef != nullptr; }
    };
    // The nodedef of a node instance (its nodedef= attribute, else by signature); `why` says what failed.
    Found nodedefFor(const Element& node, std::string& why) const;
    Found nodeDef(std::string_view name) const;
    // The record of a nodedef element of the document or the libraries: its name is the qualified one,
    // which a namespace (the element's own, or its file's root's) makes differ from the name attribute.
    Found record(const Element& nodedef) const;
    // The implementation of a nodedef for a target, among the document's own, then the libraries'.
    const ImplementationDef* implementationFor(std::string_view nodedefName, std::string_view target) const;
    // A top-level element by name, the document's own first.
    const Element* element(std::string_view name) const;

    const LibrarySet& own() const { return own_; }
    const LibrarySet& libraries() const { return libraries_; }

private:
    LibrarySet own_;
    const LibrarySet& libraries_;
    std::string rootNamespace_;  // the document's
};

}  // namespace mxkit
