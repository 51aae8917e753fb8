#pragma once
// Node instances of a document: every node element of the root and of its nodegraphs.

#include "mxkit/lint/rules/spec/spec_graph.h"

namespace mxkit::lint::spec {

// Calls visit(node, graph) for every node instance. At the top level only elements with a type count as
// nodes, so that custom elements of other categories are left alone.
template <typename Visit>
void forEachNode(const Document& document, Visit&& visit) {
    forEachElement(document.root, [&](const Element& e, const std::vector<const Element*>& ancestry) {
        const Element* parent = ancestry.empty() ? &document.root : ancestry.back();
        if (!isGraph(*parent) || !isNode(e)) return;
        if (parent == &document.root && !e.hasAttribute("type")) return;
        visit(e, *parent);
    });
}

}  // namespace mxkit::lint::spec
