#pragma once
// What a port's nodename, nodegraph, output and interfacename attributes name, in the order MaterialX reads
// them: the one reading that the semantic layer (semantics/connections.h: connectionOf) and the reader's
// upgrade (io/upgrade.cpp) share. It lives with the model, below both, and is a template over the lookups
// of names, because the two look names up differently: the semantic layer in indexes of immutable
// documents and the libraries, the upgrade in the graph it is rewriting.

#include <string_view>

#include "mxkit/model/element.h"

namespace mxkit {

// What a port (an input or output) names.
struct Connection {
    enum class Kind {
        None,            // no connection attribute: the port holds a value, or falls back to a default
        Node,            // nodename: a node of the port's graph; outputName picks one of its outputs
        GraphOutput,     // nodegraph: an output of a nodegraph (output=, else its first output)
        DocumentOutput,  // output=: an output of the document, when nodegraph= names none and no node declares it
        Interface,       // interfacename: an input of the enclosing graph's interface
        Missing,         // names something that is not there; `attribute` says which of the attributes
    };
    Kind kind = Kind::None;
    const Element* node = nullptr;       // Node
    const Element* nodeGraph = nullptr;  // GraphOutput: the nodegraph named
    const Element* output = nullptr;     // GraphOutput, DocumentOutput: the output connected to
    std::string_view outputName;         // the output= attribute, empty when absent
    std::string_view interfaceName;      // Interface
    const char* attribute = nullptr;     // Missing: "nodename", "nodegraph" or "output"
    std::string_view name;               // Missing: the name that names nothing; empty (with attribute
                                         // "output" and nodeGraph set) when nodegraph= without output=
                                         // names a nodegraph that has no output at all
};

// What `port` names, as MaterialX's Input::getConnectedNode/getConnectedOutput read it, with `scope` looking
// the names up:
//   const Element* node(std::string_view) const            a node of the port's graph
//   const Element* ownNode(std::string_view) const         for a compound nodegraph's own input, a node of
//                                                          that nodegraph (the last place nodename looks);
//                                                          null for every other port
//   const Element* nodeGraph(std::string_view) const       a nodegraph nodegraph= names: one nested in the
//                                                          port's graph, else a top-level one
//   const Element* output(const Element&, std::string_view) const   an <output> child of a graph or node
//   const Element* documentOutput(std::string_view) const  a top-level output of the document
//   const Element* interfaceInput(std::string_view) const  an input of the port graph's own interface
// For an input, in Input::getConnectedNode's order: an interfacename whose interface input is itself
// connected; nodegraph= (its output=, else its first output); an output of the document named by output=
// (unless the nodename's node declares that <output>); nodename; interfacename. output= never names an
// output of the enclosing nodegraph. A graph's output is connected by nodename or nodegraph= only.
template <typename Scope>
Connection resolveConnection(const Element& port, const Scope& scope) {
    // The four attributes in one pass over the port's: lint asks this of every port, in several rules.
    std::string_view nodename, graphName, iface;
    Connection c;
    for (const Attribute& a : port.attributes) {
        std::string_view n = a.name;
        if (n.size() == 6 && n == "output") c.outputName = a.value;
        else if (n.size() == 8 && n == "nodename") nodename = a.value;
        else if (n.size() == 9 && n == "nodegraph") graphName = a.value;
        else if (n.size() == 13 && n == "interfacename") iface = a.value;
    }
    if (nodename.empty() && graphName.empty() && iface.empty() && c.outputName.empty()) return c;
    auto missing = [&](const char* attribute, std::string_view name) {
        c.kind = Connection::Kind::Missing;
        c.attribute = attribute;
        c.name = name;
        return c;
    };
    // A graph's own output is read by its nodename alone (MaterialX's PortElement::getConnectedNode); the
    // rest of the order below is Input::getConnectedNode's.
    const bool input = !port.is("output");
    // 1. An interface input that is itself connected (a compound graph's input wired to an outer node)
    //    comes first; an interface input holding a value yields to nodename and nodegraph below.
    if (input && !iface.empty() && (!nodename.empty() || !graphName.empty())) {
        const Element* outer = scope.interfaceInput(iface);
        if (outer && (outer->hasAttribute("nodename") || outer->hasAttribute("nodegraph"))) {
            c.kind = Connection::Kind::Interface;
            c.interfaceName = iface;
            return c;
        }
    }
    // A nodename naming a nodegraph, and no node, names its output as nodegraph= would: MaterialX's
    // PortElement::validate accepts it, and its test suite writes it (cascade_nodegraphs.mtlx).
    const Element* node = nodename.empty() ? nullptr : scope.node(nodename);
    const Element* named = nullptr;  // the nodegraph nodegraph= (or such a nodename) names
    if (!node && !nodename.empty() && graphName.empty())
        if ((named = scope.nodeGraph(nodename))) graphName = nodename;
    // 2. nodegraph=: its output= (else its first output), before nodename (Input::getConnectedOutput).
    if (!graphName.empty()) {
        if (!named) named = scope.nodeGraph(graphName);
        if (named) {
            c.nodeGraph = named;
            const Element* graphOutput = nullptr;
            if (c.outputName.empty()) {
                for (const Element& o : named->children)
                    if (o.isElement() && o.is("output")) {
                        graphOutput = &o;
                        break;
                    }
            } else {
                graphOutput = scope.output(*named, c.outputName);
            }
            if (graphOutput) {
                c.output = graphOutput;
                c.kind = Connection::Kind::GraphOutput;
                return c;
            }
        }
    }
    // 3. Whatever else output= names when nodegraph= found none, an output of the document by that name
    //    (Input::getConnectedOutput's last resort, also beside a nodename whose node declares no such
    //    <output> child). Never the enclosing nodegraph's outputs.
    if (input && !c.outputName.empty())
        if (const Element* documentOutput = scope.documentOutput(c.outputName);
            documentOutput && !(node && scope.output(*node, c.outputName))) {
            c.nodeGraph = nullptr;
            c.output = documentOutput;
            c.kind = Connection::Kind::DocumentOutput;
            return c;
        }
    // 4. nodename: a node of the port's graph; for a compound nodegraph's own input, at last one of the
    //    nodegraph's own nodes (PortElement::getConnectedNode, which Input::getConnectedNode ends with).
    if (!node && !nodename.empty() && graphName != nodename && input) node = scope.ownNode(nodename);
    if (node) {
        c.nodeGraph = nullptr;
        c.node = node;
        c.kind = Connection::Kind::Node;
        return c;
    }
    if (!graphName.empty() && graphName != nodename) {
        if (!c.nodeGraph) return missing("nodegraph", graphName);
        return missing("output", c.outputName);
    }
    if (!nodename.empty()) {
        if (c.nodeGraph) return missing("output", c.outputName);
        return missing("nodename", nodename);
    }
    // 5. interfacename: an input of the enclosing graph's interface.
    if (!iface.empty()) {
        c.kind = Connection::Kind::Interface;
        c.interfaceName = iface;
        return c;
    }
    // output= alone on an input names nothing found above; on a graph's own output it is no connection.
    if (input) return missing("output", c.outputName);
    return c;
}

}  // namespace mxkit
