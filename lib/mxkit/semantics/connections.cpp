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

namespace {

// The names connectionOf resolves, for resolveConnection.
struct IndexedScope {
    const Element& graph;
    const Element& root;
    const GraphNodes& nodes;
    const LibrarySet* libraries;
    const Element* compound;

    const Element* node(std::string_view name) const { return nodes.find(graph, name); }
    const Element* ownNode(std::string_view name) const { return compound ? nodes.find(*compound, name) : nullptr; }
    // PortElement::getConnectedOutput's scope first (the graph holding the port's node), then the root.
    const Element* nodeGraph(std::string_view name) const {
        const Element* named = &graph == &root ? nullptr : nodes.nodeGraph(graph, name);
        if (!named) named = nodes.nodeGraph(root, name);
        if (!named && libraries) named = libraries->nodeGraph(name);
        return named;
    }
    const Element* output(const Element& parent, std::string_view name) const { return nodes.output(parent, name); }
    const Element* documentOutput(std::string_view name) const { return nodes.output(root, name); }
    const Element* interfaceInput(std::string_view name) const { return nodes.interfaceInput(graph, name); }
};

}  // namespace

Connection connectionOf(const Element& port, const Element& graph, const Element& root, const GraphNodes& nodes,
                        const LibrarySet* libraries, const Element* compound) {
    return resolveConnection(port, IndexedScope{graph, root, nodes, libraries, compound});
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
