#include "mxkit/eval/library_lookup.h"

namespace mxkit::eval {

LibraryLookup::LibraryLookup(const Document& document, const LibrarySet& libraries)
    : definitions_(document, libraries), documentNamespace_(document.root.attribute("namespace")), types_(&libraries.types()) {
    for (const TypeDef& def : definitions_.own().typeDefs()) types_.add(def);
}

const Element* LibraryLookup::findNodeDef(std::string_view name) const {
    DocumentDefinitions::Found found = definitions_.nodeDef(name);
    return found ? found.nodedef->element : nullptr;
}

const Element* LibraryLookup::nodedefFor(const Element& node, std::string& why) const { return nodedefIn(node, {}, why); }

const Element* LibraryLookup::nodedefIn(const Element& node, std::string_view ns, std::string& why) const {
    DocumentDefinitions::Found found = definitions_.nodedefFor(node, why, ns);
    return found ? found.nodedef->element : nullptr;
}

NodeDefPorts LibraryLookup::portsOf(const Element& nodedef) const {
    DocumentDefinitions::Found record = definitions_.record(nodedef);
    if (!record) return DefinitionLookup::portsOf(nodedef);
    NodeDefPorts ports;
    for (const PortDef& port : definitions_.allInputs(*record.nodedef))
        if (port.element) (port.element->is("input") ? ports.inputs : ports.tokens).push_back(port.element);
    for (const PortDef& port : definitions_.allOutputs(*record.nodedef))
        if (port.element) ports.outputs.push_back(port.element);
    return ports;
}

std::optional<Implementation> LibraryLookup::implementationFor(const Element& nodedef, std::string_view target) const {
    DocumentDefinitions::Found record = definitions_.record(nodedef);
    const ImplementationDef* impl =
        definitions_.implementationFor(record ? std::string_view(record.nodedef->name) : nodedef.name(), target);
    if (!impl) return std::nullopt;
    Implementation out;
    out.element = impl->element;
    if (const NodeDef* declared = definitions_.libraries().nodeDef(impl->nodedef);
        declared && definitions_.libraries().fileOf(impl->element))
        out.declaredFor = declared->element;
    if (impl->kind == ImplementationDef::Kind::NodeGraph) out.nodegraph = impl->element;
    else out.function = std::string(impl->element->attribute("function"));
    return out;
}

std::string_view LibraryLookup::namespaceOf(const Element& topLevel) const {
    if (std::string_view ns = topLevel.attribute("namespace"); !ns.empty()) return ns;
    // A library file's root does not hand its namespace to its elements as an XInclude does.
    if (const LibraryFile* file = definitions_.libraries().fileOf(&topLevel))
        return file->document ? file->document->root.attribute("namespace") : std::string_view();
    return documentNamespace_;
}

const Element* LibraryLookup::findGeomPropDef(std::string_view name) const {
    const Element* e = definitions_.element(name);
    return e && e->is("geompropdef") ? e : nullptr;
}

}  // namespace mxkit::eval
