#include "mxkit/semantics/connections.h"

namespace mxkit {

namespace {

using Index = std::unordered_map<const Element*, std::unordered_map<std::string_view, const Element*>>;

// The child of `parent` with that name among those `keep` takes, from `index`, which takes in all of a
// parent's on its first lookup.
template <typename Keep>
const Element* lookUp(Index& index, const Element& parent, std::string_view name, Keep keep) {
    auto [it, inserted] = index.try_emplace(&parent);
    if (inserted)
        for (const Element& c : parent.children)
            if (keep(c)) it->second.emplace(c.name(), &c);
    auto found = it->second.find(name);
    return found == it->second.end() ? nullptr : found->second;
}

bool isOutput(const Element& e) { return e.isElement() && e.is("output"); }
bool isNodeGraph(const Element& e) { return e.isElement() && e.is("nodegraph"); }

}  // namespace

const Element* GraphNodes::find(const Element& graph, std::string_view name) const {
    return lookUp(graphs_, graph, name, isNodeElement);
}

const Element* GraphNodes::nodeGraph(const Element& root, std::string_view name) const {
    return lookUp(nodeGraphs_, root, name, isNodeGraph);
}

const Element* GraphNodes::output(const Element& parent, std::string_view name) const {
    return lookUp(outputs_, parent, name, isOutput);
}

const Element* GraphNodes::interfaceInput(const Element& graph, std::string_view name) const {
    return lookUp(interfaces_, graph, name, isInterfacePort);
}

Connection connectionOf(const Element& port, const Element& graph, const Element& root, const GraphNodes& nodes,
                        const LibrarySet* libraries) {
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
    const Element* graphOutput = nullptr;  // what nodegraph= names, kept to report it when nothing else connects
    // 1. An interface input that is itself connected (a compound graph's input wired to an outer node)
    //    comes first; an interface input holding a value yields to nodename and nodegraph below.
    if (input && !iface.empty() && (!nodename.empty() || !graphName.empty())) {
        const Element* outer = nodes.interfaceInput(graph, iface);
        if (outer && (outer->hasAttribute("nodename") || outer->hasAttribute("nodegraph"))) {
            c.kind = Connection::Kind::Interface;
            c.interfaceName = iface;
            return c;
        }
    }
    // A nodename naming a top-level nodegraph, and no node, names its output as nodegraph= would: MaterialX's
    // PortElement::validate accepts it, and its test suite writes it (cascade_nodegraphs.mtlx).
    const Element* node = nodename.empty() ? nullptr : nodes.find(graph, nodename);
    if (!node && !nodename.empty() && graphName.empty() && nodes.nodeGraph(root, nodename)) graphName = nodename;
    // 2. nodegraph=: its output= (else its first output), before nodename (Input::getConnectedOutput).
    if (!graphName.empty()) {
        const Element* named = nodes.nodeGraph(root, graphName);
        if (!named && libraries) named = libraries->nodeGraph(graphName);
        if (named) {
            c.nodeGraph = named;
            if (c.outputName.empty()) {
                for (const Element& o : named->children)
                    if (o.isElement() && o.is("output")) {
                        graphOutput = &o;
                        break;
                    }
            } else {
                graphOutput = nodes.output(*named, c.outputName);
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
        if (const Element* documentOutput = nodes.output(root, c.outputName);
            documentOutput && !(node && nodes.output(*node, c.outputName))) {
            c.nodeGraph = nullptr;
            c.output = documentOutput;
            c.kind = Connection::Kind::DocumentOutput;
            return c;
        }
    // 4. nodename: a node of the port's graph.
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

const Element* compoundInterfaceInput(const Element& graph, std::string_view name) {
    for (const Element& c : graph.children)
        if (isInterfacePort(c) && c.name() == name) return &c;
    return nullptr;
}

PortDefault defaultOf(const Element& port) {
    PortDefault d;
    if (port.hasAttribute("value")) {
        d.kind = PortDefault::Kind::Value;
        d.text = port.attribute("value");
    } else if (std::string_view geomprop = port.attribute("defaultgeomprop"); !geomprop.empty()) {
        d.kind = PortDefault::Kind::GeomProp;
        d.text = geomprop;
    }
    return d;
}

GeometricProperty geometricProperty(std::string_view name, const Element* geompropdef) {
    GeometricProperty p;
    if (name == "UV0") {
        p.category = "texcoord";
        p.index = "0";
        return p;
    }
    if (name.size() > 1 && (name.substr(1) == "object" || name.substr(1) == "world")) {
        switch (name[0]) {
            case 'P': p.category = "position"; break;
            case 'N': p.category = "normal"; break;
            case 'T': p.category = "tangent"; break;
            case 'B': p.category = "bitangent"; break;
            default: break;
        }
        if (!p.category.empty()) {
            p.space = std::string(name.substr(1));
            return p;
        }
    }
    if (geompropdef && geompropdef->is("geompropdef")) {
        p.category = std::string(geompropdef->attribute("geomprop"));
        p.space = std::string(geompropdef->attribute("space"));
        p.index = std::string(geompropdef->attribute("index"));
    }
    return p;
}

Element makeGeometricNode(const GeometricProperty& property, std::string_view type, std::string name) {
    Element node = makeElement(property.category, std::move(name));
    node.setAttribute("type", type);
    auto set = [&](const char* input, const char* inputType, const std::string& value) {
        if (value.empty()) return;
        Element in = makeElement("input", input);
        in.setAttribute("type", inputType);
        in.setAttribute("value", value);
        node.addChild(std::move(in));
    };
    set("space", "string", property.space);
    set("index", "integer", property.index);
    return node;
}

}  // namespace mxkit
