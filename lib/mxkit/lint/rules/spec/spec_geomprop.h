#pragma once
// What spec/defaultgeomprop and spec/defaultgeomprop-ignored share: which elements carry a defaultgeomprop,
// and where one applies.

#include "mxkit/lint/context.h"

namespace mxkit::lint::spec {

// Where a defaultgeomprop is looked up: the interface inputs of definitions and nodegraphs.
inline bool takesDefaultGeomProp(const Element& element, const Element& parent) {
    return element.is("input") && (parent.is("nodedef") || parent.is("nodegraph"));
}

// Calls fn(element, parent, attribute) for each element of the linted document with a defaultgeomprop.
// Legacy documents are skipped: spec/legacy-version reports them, and their upgrade moves such attributes.
template <class Fn>
void forEachDefaultGeomProp(const LintContext& context, Fn&& fn) {
    if (context.legacy) return;
    forEachElement(context.document->root, [&](const Element& e, const std::vector<const Element*>& ancestry) {
        if (ancestry.empty()) return;
        if (const Attribute* geomprop = e.findAttribute("defaultgeomprop")) fn(e, *ancestry.back(), *geomprop);
    });
}

}  // namespace mxkit::lint::spec
