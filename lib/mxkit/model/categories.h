#pragma once
// Which elements are nodes: the one answer the reader's upgrade (io/upgrade.cpp) and the semantic layer
// (semantics/connections.h: what a port names) share. It lives with the model because both need it and
// the upgrade sits below the semantic layer.

#include <initializer_list>
#include <string_view>

#include "mxkit/model/element.h"

namespace mxkit {

namespace detail {
inline bool oneOf(std::string_view c, std::initializer_list<std::string_view> names) {
    for (std::string_view n : names)
        if (c == n) return true;
    return false;
}
}  // namespace detail

// Categories that are never node instances, at a document's top level or inside a nodegraph. Asked for every
// element a lint rule walks, several times per element and file: inline, and a switch on the length compares
// a category with the few names of its length only.
inline bool isNonNodeCategory(std::string_view c) {
    using detail::oneOf;
    bool listed = false;
    switch (c.size()) {
        case 4: listed = oneOf(c, {"unit", "look"}); break;
        case 5: listed = oneOf(c, {"input", "token"}); break;
        case 6: listed = oneOf(c, {"output", "member"}); break;
        case 7:
            listed = oneOf(c, {"nodedef", "typedef", "unitdef", "variant", "comment", "generic", "newline"});
            break;
        case 8: listed = oneOf(c, {"property", "geominfo", "geomprop", "backdrop", "material", "override"}); break;
        case 9:
            listed = oneOf(c, {"parameter", "nodegraph", "targetdef", "lookgroup", "shaderref", "bindinput",
                            "bindparam", "bindtoken"});
            break;
        case 10: listed = oneOf(c, {"visibility", "variantset", "collection"}); break;
        case 11: listed = oneOf(c, {"unittypedef", "geompropdef", "propertyset"}); break;
        case 12: listed = oneOf(c, {"attributedef"}); break;
        case 13: listed = oneOf(c, {"variantassign"}); break;
        case 14: listed = oneOf(c, {"implementation", "materialassign", "propertyassign"}); break;
        case 15: listed = oneOf(c, {"materialinherit"}); break;
        case 17: listed = oneOf(c, {"propertysetassign"}); break;
        default: break;
    }
    if (listed) return true;
    // An XInclude, whatever its prefix ("xi:include"): the first colon starts ":include". (The ending is
    // checked first: node categories, nearly every call, then need no search for a colon.)
    constexpr std::string_view kInclude = ":include";
    return c.size() >= kInclude.size() && c.substr(c.size() - kInclude.size()) == kInclude &&
           c.find(':') == c.size() - kInclude.size();
}

inline bool isNodeElement(const Element& e) { return e.isElement() && !isNonNodeCategory(e.category); }
inline bool isGraphElement(const Element& e) { return e.is("nodegraph") || e.is("materialx"); }

}  // namespace mxkit
