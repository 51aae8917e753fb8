#include "mxkit/semantics/connections.h"

namespace mxkit {
namespace {

const Element* childOutput(const Element& parent, std::string_view name) {
    for (const Element& c : parent.children)
        if (c.isElement() && c.is("output") && c.name() == name) return &c;
    return nullptr;
}

}  // namespace

const Element* GraphNodes::find(const Element& graph, std::string_view name) const {
    auto [it, inserted] = graphs_.try_emplace(&graph);
    if (inserted)
        for (const Element& c : graph.children)
            if (isNodeElement(c)) it->second.emplace(c.name(), &c);
    auto found = it->second.find(name);
    return found == it->second.end() ? nullptr : found->second;
}

const Element* GraphNodes::nodeGraph(const Element& root, std::string_view name) const {
    auto [it, inserted] = nodeGraphs_.try_emplace(&root);
    if (inserted)
        for (const Element& c : root.children)
            if (c.isElement() && c.is("nodegraph")) it->second.emplace(c.name(), &c);
    auto found = it->second.find(name);
    return found == it->second.end() ? nullptr : found->second;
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
    auto missing = [&](const char* attribute, std::string_view name) {
        c.kind = Connection::Kind::Missing;
        c.attribute = attribute;
        c.name = name;
        return c;
    };
    if (!nodename.empty()) {
        c.node = nodes.find(graph, nodename);
        if (c.node) {
            c.kind = Connection::Kind::Node;
            return c;
        }
        // A nodename naming a top-level nodegraph names its output, as nodegraph= would: MaterialX's
        // PortElement::validate accepts it, and its test suite writes it (cascade_nodegraphs.mtlx).
        if (!nodes.nodeGraph(root, nodename)) return missing("nodename", nodename);
        graphName = nodename;
    }
    if (!graphName.empty()) {
        const Element* named = nodes.nodeGraph(root, graphName);
        if (!named && libraries) named = libraries->nodeGraph(graphName);
        if (!named) return missing("nodegraph", graphName);
        c.nodeGraph = named;
        if (c.outputName.empty()) {
            for (const Element& o : named->children)
                if (o.isElement() && o.is("output")) {
                    c.output = &o;
                    break;
                }
        } else {
            c.output = childOutput(*named, c.outputName);
        }
        if (!c.output) return missing("output", c.outputName);
        c.kind = Connection::Kind::GraphOutput;
        return c;
    }
    if (!iface.empty()) {
        c.kind = Connection::Kind::Interface;
        c.interfaceName = iface;
        return c;
    }
    // An output alone names an output of the enclosing graph or the document; on a graph's own output it
    // is no connection.
    if (!c.outputName.empty() && &port != childOutput(graph, port.name())) {
        c.output = childOutput(graph, c.outputName);
        if (!c.output && &graph != &root) c.output = childOutput(root, c.outputName);
        if (!c.output) return missing("output", c.outputName);
        c.kind = Connection::Kind::DocumentOutput;
        return c;
    }
    return c;
}

const Element* compoundInterfaceInput(const Element& graph, std::string_view name) {
    for (const Element& c : graph.children)
        if (c.isElement() && (c.is("input") || c.is("token")) && c.name() == name) return &c;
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
