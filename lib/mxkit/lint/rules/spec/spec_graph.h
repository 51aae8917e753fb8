#pragma once
// What the spec/ rules share: which elements are nodes, the graph a port belongs to, and how connection
// attributes (nodename, nodegraph, output, interfacename) resolve, following MaterialX's rules.

#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "mxkit/lint/context.h"

namespace mxkit::lint::spec {

// Whether `c` is one of `names`.
inline bool oneOf(std::string_view c, std::initializer_list<std::string_view> names) {
    for (std::string_view n : names)
        if (c == n) return true;
    return false;
}

// Categories that are never node instances, at a document's top level or inside a nodegraph. Rules ask
// this for every element they walk, several times per element and file: a switch on the length compares
// a category with the few names of its length only.
inline bool isNonNodeCategory(std::string_view c) {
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
    // An XInclude, whatever its prefix ("xi:include").
    std::size_t colon = c.find(':');
    return colon != std::string_view::npos && c.substr(colon) == ":include";
}

inline bool isNode(const Element& e) { return e.isElement() && !isNonNodeCategory(e.category); }
inline bool isGraph(const Element& e) { return e.is("nodegraph") || e.is("materialx"); }

// The nodes of each graph by name, built on first use: rules look nodes up once per connection, and a
// linear search per connection would make large graphs quadratic.
class NodeIndex {
public:
    const Element* find(const Element& graph, std::string_view name) {
        auto [it, inserted] = graphs_.try_emplace(&graph);
        if (inserted)
            for (const Element& c : graph.children)
                if (isNode(c)) it->second.emplace(c.name(), &c);
        auto found = it->second.find(name);
        return found == it->second.end() ? nullptr : found->second;
    }

private:
    std::unordered_map<const Element*, std::unordered_map<std::string_view, const Element*>> graphs_;
};

inline const Element* findChildOf(const Element& parent, std::string_view category, std::string_view name) {
    for (const Element& c : parent.children)
        if (c.isElement() && c.category == category && c.name() == name) return &c;
    return nullptr;
}

// A port (input or output) with what it connects to. `graph` is where nodename and output resolve: for a
// node's input, the graph holding the node; for a graph's output, the graph itself.
struct Port {
    const Element* element = nullptr;
    const Element* owner = nullptr;  // the node (or graph, nodedef) the port belongs to
    const Element* graph = nullptr;
};

// Every input and output of a node or graph of the document, with its graph; ports of nodedefs are skipped.
template <typename Visit>
void forEachPort(const Document& document, Visit&& visit) {
    forEachElement(document.root, [&](const Element& e, const std::vector<const Element*>& ancestry) {
        if (!e.is("input") && !e.is("output")) return;
        const Element* owner = ancestry.empty() ? &document.root : ancestry.back();
        if (owner->is("nodedef") || owner->is("implementation")) return;
        const Element* graph = nullptr;
        if (isGraph(*owner) && e.is("input")) {
            // A nodegraph's own input connects to the scope around the graph.
            if (owner == &document.root) return;
            graph = ancestry.size() >= 2 ? ancestry[ancestry.size() - 2] : &document.root;
        } else if (isGraph(*owner)) {
            graph = owner;
        } else if (isNode(*owner)) {
            graph = ancestry.size() >= 2 ? ancestry[ancestry.size() - 2] : &document.root;
            if (!isGraph(*graph)) return;
        } else {
            return;
        }
        visit(Port{&e, owner, graph});
    });
}

// The document's top-level nodegraph of that name, else a library's.
inline const Element* findNodeGraph(const LintContext& context, std::string_view name) {
    if (const Element* g = findChildOf(context.document->root, "nodegraph", name)) return g;
    const Element* e = context.definitions->element(name);
    return e && e->is("nodegraph") ? e : nullptr;
}

// The declaration whose inputs an interfacename inside `graph` names: the nodedef of a functional nodegraph,
// else the nodegraph itself. Null for the document root.
struct Interface {
    const Element* graph = nullptr;
    const NodeDef* nodedef = nullptr;
};
inline Interface interfaceOf(const LintContext& context, const Element& graph) {
    Interface i;
    // At the top level, interfacename names an <input> of the document itself.
    i.graph = &graph;
    if (!graph.is("nodegraph")) return i;
    i.nodedef = context.definitions->nodeDefOfGraph(graph);
    return i;
}

// The type of the interface input named `name`, or empty when there is none.
inline std::string interfaceInputType(const LintContext& context, const Interface& i, std::string_view name) {
    if (i.nodedef) {
        for (const PortDef& p : context.definitions->allInputs(*i.nodedef))
            if (p.name == name) return p.type.empty() ? std::string("?") : p.type;
        return {};
    }
    if (i.graph)
        for (const Element& c : i.graph->children)
            if (c.isElement() && (c.is("input") || c.is("token")) && c.name() == name)
                return std::string(c.type().empty() ? "?" : c.type());
    return {};
}

// The outputs of a node: its nodedef's when it resolves, else nothing.
inline std::vector<PortDef> nodeOutputs(const LintContext& context, const Element& node) {
    NodeDefResolution r = context.definitions->resolveNodeDef(node);
    if (!r.nodedef) return {};
    return context.definitions->allOutputs(*r.nodedef);
}

}  // namespace mxkit::lint::spec
