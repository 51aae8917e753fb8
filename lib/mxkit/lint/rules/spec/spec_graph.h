#pragma once
// What the spec/ rules share: which elements are nodes, the graph a port belongs to, and the interface an
// interfacename resolves against. What a port is connected to is semantics/connections.h's answer.

#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "mxkit/lint/context.h"
#include "mxkit/semantics/connections.h"

namespace mxkit::lint::spec {

inline bool isNode(const Element& e) { return isNodeElement(e); }
inline bool isGraph(const Element& e) { return isGraphElement(e); }

// The nodes of each graph by name (semantics/connections.h), shared by the rules of a file.
using NodeIndex = GraphNodes;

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

// What a port of the linted document is connected to (semantics/connections.h); a compound nodegraph's own
// input may name one of the graph's own nodes.
inline Connection connectionOf(const LintContext& context, const Port& port) {
    const Element* compound = port.graph != port.owner && port.owner->is("nodegraph") ? port.owner : nullptr;
    return mxkit::connectionOf(*port.element, *port.graph, context.document->root, context.shared<NodeIndex>(),
                               &context.definitions->libraries(), compound);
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
        if (const Element* input = compoundInterfaceInput(*i.graph, name))
            return std::string(input->type().empty() ? "?" : input->type());
    return {};
}

// The outputs of a node: its nodedef's when it resolves, else nothing.
inline std::vector<PortDef> nodeOutputs(const LintContext& context, const Element& node) {
    NodeDefResolution r = context.definitions->resolveNodeDef(node);
    if (!r.nodedef) return {};
    return context.definitions->allOutputs(*r.nodedef);
}

}  // namespace mxkit::lint::spec
