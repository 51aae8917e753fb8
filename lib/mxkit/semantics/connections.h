#pragma once
// What a port is connected to, and what an unconnected port falls back to: the one reading of nodename,
// nodegraph, output, interfacename, value and defaultgeomprop that lint, eval, flatten and bake take
// (docs/semantics.md, "What a port is connected to").

#include <string>
#include <string_view>
#include <unordered_map>

#include "mxkit/library/library.h"
#include "mxkit/model/categories.h"
#include "mxkit/model/connection.h"
#include "mxkit/model/element.h"

namespace mxkit {

// The nodes of each graph by name, built on first use: tools look nodes up once per connection, and a
// linear search per connection would make large graphs quadratic.
class GraphNodes {
public:
    // The node child of `graph` with that name, or null (an input or output of that name is no node).
    const Element* find(const Element& graph, std::string_view name) const;
    // The <nodegraph> child of `parent` (the document root, or a graph holding nested ones) with that name,
    // or null.
    const Element* nodeGraph(const Element& parent, std::string_view name) const;
    // The <output> child of `parent` (a graph, the document or a node) with that name, or null.
    const Element* output(const Element& parent, std::string_view name) const;
    // compoundInterfaceInput, indexed: a graph of thousands of nodes costs one lookup per interfacename.
    const Element* interfaceInput(const Element& graph, std::string_view name) const;

private:
    using ByName = std::unordered_map<std::string_view, const Element*>;
    mutable std::unordered_map<const Element*, ByName> graphs_;
    mutable std::unordered_map<const Element*, ByName> nodeGraphs_;
    mutable std::unordered_map<const Element*, ByName> outputs_;
    mutable std::unordered_map<const Element*, ByName> interfaces_;
};

// What `port` names (model/connection.h: resolveConnection, the order MaterialX's
// Input::getConnectedNode/getConnectedOutput read the attributes in). `graph` is where nodename and
// interfacename resolve: for a node's input, the graph holding the node; for a graph's output, the graph
// itself; for a compound nodegraph's own input, the graph around that nodegraph (and `compound`, when given,
// is that nodegraph: a nodename that names no node around it names one of its own nodes, as MaterialX falls
// back to). nodegraph= names a nodegraph nested in `graph`, else one of the document root `root`, else one
// of `libraries` when given (MaterialX imports libraries into the document, so a library's nodegraph is one
// of the document's); output= alone names an output of the document.
Connection connectionOf(const Element& port, const Element& graph, const Element& root, const GraphNodes& nodes,
                        const LibrarySet* libraries = nullptr, const Element* compound = nullptr);

// The input or token of a compound nodegraph's (or the document's) own interface that an interfacename
// names; null when there is none. (A functional nodegraph's interface is its nodedef's inputs.)
inline bool isInterfacePort(const Element& e) { return e.isElement() && (e.is("input") || e.is("token")); }
const Element* compoundInterfaceInput(const Element& graph, std::string_view name);

// What a port with no connection takes: its value; else its defaultgeomprop (a geometric node of that
// property); else nothing of its own. For a nodedef's input "nothing" is the type's zero. For a compound
// nodegraph's interface input "nothing" means the input connected to it keeps its own nodedef default, as
// MaterialX's code generator gives an unset interface input the value of the input it feeds.
struct PortDefault {
    enum class Kind { Value, GeomProp, Nothing };
    Kind kind = Kind::Nothing;
    std::string_view text;  // the value, or the geometric property's name
};
PortDefault defaultOf(const Element& port);

// The node a geometric property stands for: "UV0" is <texcoord index="0">, "Pobject" <position
// space="object">, "Nworld" <normal space="world"> (P, N, T, B with object or world), and a custom name
// the <geompropdef> of that name (`geompropdef`, null when there is none). An empty category when the
// name is none of these.
struct GeometricProperty {
    std::string category;
    std::string space;  // empty when the node has no space input to set
    std::string index;  // likewise for index
};
GeometricProperty geometricProperty(std::string_view name, const Element* geompropdef);
// The node of `property` of `type`, named `name`, its space and index set as inputs.
Element makeGeometricNode(const GeometricProperty& property, std::string_view type, std::string name);

}  // namespace mxkit
