#include "mxkit/flatten/flatten_graphs.h"

#include <map>
#include <set>

#include "mxkit/flatten/definitions.h"
#include "mxkit/flatten/filenames.h"
#include "mxkit/semantics/connections.h"

namespace mxkit {

namespace {

// What an interface input of the graph, or a graph output, stands for once the graph is gone.
struct Binding {
    enum class Kind { Connection, Value, None };
    Kind kind = Kind::None;
    std::vector<Attribute> attributes;  // the connection (nodename, nodegraph, output, interfacename) or value
};

constexpr const char* kConnectionAttributes[] = {"nodename", "nodegraph", "output", "interfacename", "value"};

void apply(Element& port, const Binding& binding) {
    for (const char* a : kConnectionAttributes) port.removeAttribute(a);
    for (const Attribute& a : binding.attributes) port.setAttribute(a.name, a.value);
}

Binding connectionOf(const Element& port) {
    Binding b;
    for (const char* a : {"nodename", "nodegraph", "output", "interfacename"})
        if (const Attribute* attr = port.findAttribute(a)) b.attributes.push_back(*attr);
    if (!b.attributes.empty()) b.kind = Binding::Kind::Connection;
    return b;
}

Binding valueOf(std::string value, const Element* colorspaceFrom) {
    Binding b;
    b.kind = Binding::Kind::Value;
    b.attributes.push_back(Attribute{"value", std::move(value), {}});
    if (colorspaceFrom)
        if (const Attribute* cs = colorspaceFrom->findAttribute("colorspace")) b.attributes.push_back(*cs);
    return b;
}

class GraphFlattener {
public:
    GraphFlattener(Document& doc, const LibrarySet& libraries, const SearchPath& searchPath, Diagnostics& diagnostics,
                   const GraphFlattenOptions& options)
        : defs_(doc, libraries), searchPath_(searchPath), diagnostics_(diagnostics), options_(options) {}

    void flattenContainer(Element& container);
    // The container, then every nodegraph in it, nested ones too.
    void flattenAll(Element& container);
    std::size_t expansions = 0;

private:
    std::string uniqueName(const std::string& base) {
        std::string name = base;
        for (int n = 2; names_.count(name); ++n) name = base + "_" + std::to_string(n);
        names_.insert(name);
        return name;
    }
    void report(Severity severity, const char* code, std::string message, const SourceLocation& where) {
        diagnostics_.push_back(Diagnostic{severity, code, std::move(message), where, {}});
    }
    std::optional<std::string> geometricNode(const std::string& geomprop, const std::string& type,
                                             std::vector<Element>& added, const SourceLocation& where);
    // The nodes replacing `instance`; `outputs` receives the binding of each nodedef output.
    bool expand(const Element& instance, const FlattenDefinitions::Found& found, const Element& graph,
                std::vector<Element>& replacement, std::map<std::string, Binding>& outputs);

    FlattenDefinitions defs_;
    const SearchPath& searchPath_;
    Diagnostics& diagnostics_;
    const GraphFlattenOptions& options_;
    std::set<std::string> names_;                                        // of the container's elements
    std::map<std::pair<std::string, std::string>, std::string> geometric_;  // (geomprop, type) -> node name
    std::set<std::string> reportedKept_;
};

std::optional<std::string> GraphFlattener::geometricNode(const std::string& geomprop, const std::string& type,
                                                         std::vector<Element>& added, const SourceLocation& where) {
    auto key = std::make_pair(geomprop, type);
    if (auto it = geometric_.find(key); it != geometric_.end()) return it->second;
    // The standard geometric properties, and custom ones declared by <geompropdef> (as the evaluator).
    GeometricProperty property = geometricProperty(geomprop, defs_.element(geomprop));
    if (property.category.empty()) {
        report(Severity::Error, "flatten/geomprop", "unknown defaultgeomprop '" + geomprop + "'", where);
        return std::nullopt;
    }
    Element node = makeGeometricNode(
        property, type, uniqueName("geomprop_" + geomprop + (type == "vector2" || type == "vector3" ? "" : "_" + type)));
    std::string name(node.name());
    geometric_[key] = name;
    added.push_back(std::move(node));
    return name;
}

bool GraphFlattener::expand(const Element& instance, const FlattenDefinitions::Found& found, const Element& graph,
                            std::vector<Element>& replacement, std::map<std::string, Binding>& outputs) {
    const NodeDef& nodedef = *found.nodedef;
    const LibrarySet& set = *found.set;
    std::string instanceName(instance.name());

    // Interface tokens for the graph's filenames: the nodedef's defaults, then the instance's own.
    std::map<std::string, std::string> tokens;
    for (const PortDef& p : set.allInputs(nodedef))
        if (p.element && p.element->category == "token") tokens[p.name] = std::string(p.element->attribute("value"));
    for (const Element* t : instance.childElements("token")) tokens[std::string(t->name())] = std::string(t->attribute("value"));

    // Each input of the nodedef, bound as the evaluator binds it.
    std::map<std::string, Binding> interface;
    for (const PortDef& p : set.allInputs(nodedef)) {
        if (!p.element || p.element->category != "input") continue;
        const Element* given = nullptr;
        for (const Element* c : instance.childElements("input"))
            if (c->name() == p.name) given = c;
        Binding b;
        if (given) b = connectionOf(*given);
        if (b.kind == Binding::Kind::None && given && given->hasAttribute("value"))
            b = valueOf(std::string(given->attribute("value")), given->hasAttribute("colorspace") ? given : p.element);
        PortDefault fallback = defaultOf(*p.element);
        if (b.kind == Binding::Kind::None && fallback.kind == PortDefault::Kind::Value) {
            std::string value(fallback.text);
            if (p.type == "filename" && !value.empty()) {
                ElementPath path{p.element};
                const std::string& file = p.element->location.path();
                value = rebaseFilename(path, tokens, file, searchPath_, diagnostics_);
            }
            b = valueOf(std::move(value), p.element);
        }
        if (b.kind == Binding::Kind::None && fallback.kind == PortDefault::Kind::GeomProp) {
            std::optional<std::string> node = geometricNode(std::string(fallback.text), p.type, replacement, instance.location);
            if (!node) return false;
            b.kind = Binding::Kind::Connection;
            b.attributes.push_back(Attribute{"nodename", *node, {}});
        }
        if (b.kind == Binding::Kind::None)
            if (std::optional<std::string> zero = zeroValue(p.type)) b = valueOf(*zero, nullptr);
        interface[p.name] = std::move(b);
    }

    // New names first, so that connections between the graph's nodes can be rewritten in one pass.
    std::map<std::string, std::string> renamed;
    std::vector<const Element*> inner;
    for (const Element* c : graph.childElements()) {
        // A nodegraph nested in the graph goes with its nodes: their nodegraph= names it.
        if (isNonNodeCategory(c->category) && !c->is("nodegraph")) continue;
        inner.push_back(c);
        renamed[std::string(c->name())] = uniqueName(instanceName + "_" + std::string(c->name()));
    }
    auto rewire = [&](Element& port, const ElementPath& path) {
        if (std::string_view target = port.attribute("nodegraph"); !target.empty())
            if (auto it = renamed.find(std::string(target)); it != renamed.end()) port.setAttribute("nodegraph", it->second);
        if (std::string_view target = port.attribute("nodename"); !target.empty()) {
            if (auto it = renamed.find(std::string(target)); it != renamed.end()) port.setAttribute("nodename", it->second);
            return;
        }
        if (port.hasAttribute("nodegraph")) return;
        if (std::string_view iface = port.attribute("interfacename"); !iface.empty()) {
            auto it = interface.find(std::string(iface));
            if (it == interface.end()) {
                report(Severity::Error, "flatten/connection",
                       "interfacename '" + std::string(iface) + "' names no input of nodedef '" + nodedef.name + "'",
                       port.location);
                return;
            }
            apply(port, it->second);
            if (it->second.kind == Binding::Kind::None) port.removeAttribute("interfacename");
            return;
        }
        if (port.is("input") && port.type() == "filename" && port.hasAttribute("value")) {
            const std::string& file = port.location.path().empty() ? graph.location.path() : port.location.path();
            port.setAttribute("value", rebaseFilename(path, tokens, file, searchPath_, diagnostics_));
        }
    };
    for (const Element* c : inner) {
        Element copy = *c;
        copy.setAttribute("name", renamed[std::string(c->name())]);
        // What the graph's nodes inherited from it, they now carry: the colour space, and the namespace
        // their unqualified names resolve in.
        for (const char* inherited : {"colorspace", "namespace"})
            if (const Attribute* a = graph.findAttribute(inherited); a && !copy.hasAttribute(inherited))
                copy.attributes.push_back(*a);
        for (Element& port : copy.children) {
            if (!port.isElement() || !port.is("input")) continue;
            ElementPath path{&graph, c, &port};
            rewire(port, path);
        }
        // A nested graph's own inputs were rewired above, as a node's: they connect in the graph around it.
        // Its nodes keep their names and interfacenames; their filenames are located as the graph's.
        if (copy.is("nodegraph"))
            for (Element& node : copy.children) {
                if (!isNodeElement(node)) continue;
                for (Element& port : node.children) {
                    if (!port.isElement() || !port.is("input") || port.type() != "filename" || !port.hasAttribute("value") ||
                        port.hasAttribute("interfacename"))
                        continue;
                    const Element* source = c->findChild(node.name());
                    const Element* sourcePort = source ? source->findChild(port.name()) : nullptr;
                    if (!sourcePort) continue;
                    ElementPath path{&graph, c, source, sourcePort};
                    const std::string& file = port.location.path().empty() ? graph.location.path() : port.location.path();
                    port.setAttribute("value", rebaseFilename(path, tokens, file, searchPath_, diagnostics_));
                }
            }
        replacement.push_back(std::move(copy));
    }

    for (const PortDef& out : set.allOutputs(nodedef)) {
        const Element* graphOut = graph.findChild(out.name);
        if (!graphOut || !graphOut->is("output")) {
            report(Severity::Error, "flatten/connection",
                   "nodegraph '" + std::string(graph.name()) + "' has no output '" + out.name + "' for nodedef '" +
                       nodedef.name + "'",
                   graph.location);
            return false;
        }
        Element port = *graphOut;
        ElementPath path{&graph, &port};
        rewire(port, path);
        Binding b = connectionOf(port);
        if (b.kind == Binding::Kind::None && port.hasAttribute("value")) b = valueOf(std::string(port.attribute("value")), &port);
        if (b.kind == Binding::Kind::None)
            if (std::optional<std::string> zero = zeroValue(out.type)) b = valueOf(*zero, nullptr);
        outputs[out.name] = std::move(b);
    }
    return true;
}

void GraphFlattener::flattenContainer(Element& container) {
    names_.clear();
    geometric_.clear();
    for (const Element* c : container.childElements())
        if (!c->name().empty()) names_.insert(std::string(c->name()));
    std::map<std::string, std::vector<std::string>> origin;  // node -> nodedefs whose graphs it came from

    for (std::size_t i = 0; i < container.children.size();) {
        Element& node = container.children[i];
        if (!node.isElement() || isNonNodeCategory(node.category) || node.name().empty()) {
            ++i;
            continue;
        }
        std::string why;
        std::string_view ns = node.attribute("namespace");
        if (ns.empty()) ns = container.attribute("namespace");
        FlattenDefinitions::Found found = defs_.nodedefFor(node, why, ns);
        if (!found.nodedef || defs_.isCore(found)) {
            ++i;
            continue;
        }
        const Element* graph = defs_.graphImplementation(found);
        if (!graph) {
            if (reportedKept_.insert(found.nodedef->name).second)
                report(Severity::Warning, "flatten/no-graph",
                       "'" + std::string(node.name()) + "' uses nodedef '" + found.nodedef->name +
                           "', which no nodegraph implements for every target; it is kept with its definition",
                       node.location);
            ++i;
            continue;
        }
        std::string instanceName(node.name());
        std::vector<std::string> chain = origin[instanceName];
        bool recursive = false;
        for (const std::string& nd : chain) recursive = recursive || nd == found.nodedef->name;
        if (recursive || chain.size() >= options_.maxDepth || expansions >= options_.maxExpansions) {
            report(Severity::Error, "flatten/recursive",
                   recursive ? "nodegraph '" + std::string(graph->name()) + "' instantiates its own nodedef '" +
                                   found.nodedef->name + "'; it cannot be flattened"
                             : std::string("graphs nest too deeply or are too many to flatten (mxkit's limits)"),
                   node.location);
            return;
        }
        Element instance = node;
        std::vector<Element> replacement;
        std::map<std::string, Binding> outputs;
        if (!expand(instance, found, *graph, replacement, outputs)) return;
        ++expansions;
        chain.push_back(found.nodedef->name);
        for (const Element& r : replacement) origin[std::string(r.name())] = chain;

        // Connections to the instance now go to what the graph's outputs are connected to.
        auto reconnect = [&](Element& port) {
            if (port.attribute("nodename") != instanceName) return;
            std::string wanted(port.attribute("output"));
            const Binding* b = nullptr;
            if (wanted.empty() && outputs.size() == 1) b = &outputs.begin()->second;
            else if (auto it = outputs.find(wanted); it != outputs.end()) b = &it->second;
            if (!b) {
                report(Severity::Error, "flatten/connection",
                       "'" + std::string(port.name()) + "' connects to '" + instanceName + "' " +
                           (wanted.empty() ? std::string("without saying which of its outputs")
                                           : "output '" + wanted + "', which its nodedef does not declare"),
                       port.location);
                return;
            }
            apply(port, *b);
        };
        for (Element& other : container.children) {
            if (!other.isElement() || &other == &node) continue;
            if (other.is("output")) reconnect(other);
            // A compound nodegraph's interface inputs connect out to the nodes around it (the document's, or
            // those of the graph holding a nested one).
            if (other.is("nodegraph") && other.hasAttribute("nodedef")) continue;
            for (Element& port : other.children)
                if (port.isElement() && port.is("input")) reconnect(port);
        }
        names_.erase(instanceName);
        container.children.erase(container.children.begin() + static_cast<std::ptrdiff_t>(i));
        container.children.insert(container.children.begin() + static_cast<std::ptrdiff_t>(i),
                                  std::make_move_iterator(replacement.begin()), std::make_move_iterator(replacement.end()));
        // The inserted nodes are looked at next: they may be custom nodes themselves.
    }
}

void GraphFlattener::flattenAll(Element& container) {
    flattenContainer(container);
    for (Element& child : container.children)
        if (child.isElement() && child.is("nodegraph")) flattenAll(child);
}

}  // namespace

std::optional<std::string> zeroValue(std::string_view type) {
    auto zeros = [](int n) {
        std::string s;
        for (int i = 0; i < n; ++i) s += i ? ", 0" : "0";
        return s;
    };
    if (type == "float" || type == "integer") return std::string("0");
    if (type == "boolean") return std::string("false");
    if (type == "vector2") return zeros(2);
    if (type == "color3" || type == "vector3") return zeros(3);
    if (type == "color4" || type == "vector4") return zeros(4);
    if (type == "matrix33") return zeros(9);
    if (type == "matrix44") return zeros(16);
    if (type == "string" || type == "filename") return std::string();
    return std::nullopt;
}

std::size_t flattenGraphs(Document& document, const LibrarySet& libraries, const SearchPath& searchPath,
                          Diagnostics& diagnostics, const GraphFlattenOptions& options) {
    GraphFlattener flattener(document, libraries, searchPath, diagnostics, options);
    flattener.flattenAll(document.root);
    return flattener.expansions;
}

}  // namespace mxkit
