#include "mxkit/io/upgrade.h"

#include <algorithm>
#include <map>
#include <cstdio>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "mxkit/model/categories.h"
#include "mxkit/model/connection.h"

namespace mxkit {

std::optional<std::pair<int, int>> parseVersion(std::string_view version) {
    int major = 0, minor = 0;
    char tail = 0;
    std::string text(version);
    int matched = std::sscanf(text.c_str(), "%d.%d%c", &major, &minor, &tail);
    if (matched == 2 || (matched == 3 && tail == '.')) return std::make_pair(major, minor);
    return std::nullopt;
}

bool isLegacyVersion(std::string_view version) {
    std::optional<std::pair<int, int>> parsed = parseVersion(version);
    return parsed && *parsed < std::make_pair(1, 39);
}

namespace {

// ---- The model as the steps see it ---------------------------------------------------------------------

// Whether an element of a graph (the document root or a nodegraph) is a node: as in a 1.39 document
// (model/categories.h), except for the categories only legacy documents hold, which the steps below
// rewrite or remove.
bool isNode(const Element& e) { return isNodeElement(e) && !(e.is("opgraph") || e.is("shader") || e.is("assign")); }

bool isGraph(const Element& e) { return e.is("materialx") || e.is("nodegraph") || e.is("opgraph"); }

// Sets an attribute; one the element did not have takes `where` (what it was made from) as its location.
Attribute& put(Element& e, std::string_view name, std::string_view value, const SourceLocation& where) {
    if (Attribute* a = e.findAttribute(name)) {
        a->value = std::string(value);
        return *a;
    }
    e.attributes.push_back(Attribute{std::string(name), std::string(value), where});
    return e.attributes.back();
}
Attribute& put(Element& e, std::string_view name, std::string_view value) { return put(e, name, value, e.location); }

// Renames an attribute where it stands, keeping its location; an attribute already holding the new name
// gives way, as a set-then-remove would leave only one.
void renameAttribute(Element& e, std::string_view from, std::string_view to) {
    Attribute* a = e.findAttribute(from);
    if (!a) return;
    std::string value = a->value;
    if (e.hasAttribute(to)) {
        e.setAttribute(to, value);
        e.removeAttribute(from);
        return;
    }
    a->name = std::string(to);
}

void rename(Element& e, std::string_view name) { put(e, "name", name); }

Element made(std::string category, std::string_view name, const SourceLocation& from) {
    Element e;
    e.category = std::move(category);
    e.location = from;
    if (!name.empty()) put(e, "name", name, from);
    return e;
}

Element* childOf(Element& parent, std::string_view category, std::string_view name) {
    for (Element& c : parent.children)
        if (c.isElement() && c.is(category) && c.name() == name) return &c;
    return nullptr;
}
const Element* childOf(const Element& parent, std::string_view category, std::string_view name) {
    return childOf(const_cast<Element&>(parent), category, name);
}
Element* input(Element& node, std::string_view name) { return childOf(node, "input", name); }

void removeChildren(Element& parent, std::string_view category, std::string_view name) {
    auto& c = parent.children;
    c.erase(std::remove_if(c.begin(), c.end(),
                           [&](const Element& e) { return e.isElement() && e.is(category) && e.name() == name; }),
            c.end());
}

Element& addInput(Element& node, std::string_view name, std::string_view type, const SourceLocation& from) {
    Element in = made("input", name, from);
    put(in, "type", type, from);
    return node.addChild(std::move(in));
}

// Makes `dest` hold everything `source` holds but its name: its attributes (so a value or a connection
// moves with it) and its children.
void copyContent(Element& dest, const Element& source) {
    std::vector<Attribute> attributes;
    if (const Attribute* name = dest.findAttribute("name")) attributes.push_back(*name);
    for (const Attribute& a : source.attributes)
        if (a.name != "name") attributes.push_back(a);
    dest.attributes = std::move(attributes);
    dest.children = source.children;
}

// Copies a node's input, with its value or connection, to another node's input (made when missing).
void copyInput(const Element& from, std::string_view fromName, Element& to, std::string_view toName) {
    const Element* source = childOf(from, "input", fromName);
    if (!source) return;
    Element* dest = input(to, toName);
    if (!dest) dest = &addInput(to, toName, source->type(), source->location);
    copyContent(*dest, *source);
}

// Points a port at a node of its graph, dropping what it held instead.
void connect(Element& port, std::string_view nodeName) {
    for (const char* attr : {"value", "interfacename", "nodegraph", "output"}) port.removeAttribute(attr);
    put(port, "nodename", nodeName);
}

// "name", "name2", "name3", ...: how MaterialX makes a name unique (a trailing number counts up).
std::string nextName(const std::string& name) {
    std::size_t digits = name.size();
    while (digits > 0 && name[digits - 1] >= '0' && name[digits - 1] <= '9') --digits;
    if (digits == name.size() || name.size() - digits > 9) return name + "2";
    return name.substr(0, digits) + std::to_string(std::stol(name.substr(digits)) + 1);
}

// Adding nodes to a graph while walking it: new nodes wait in `before`/`after` of the child being looked
// at, and are placed beside it when the walk is over (so the new nodes sit next to the node they serve).
// The graph's children stay where they are during a walk, and the names in use are kept in a set, so that
// a legacy document with thousands of swizzles upgrades in linear time.
class GraphEdit {
public:
    explicit GraphEdit(Element& graph) : graph(graph) { index(); }

    Element& graph;
    std::vector<Element> before, after;
    std::vector<std::string> removed;  // names of children to drop when the walk is over

    // `base`, or the first of base2, base3, ... that no child has; the name is taken from then on.
    std::string freshName(const std::string& base) {
        // Names are only ever added: the search goes on from where the last one for this base ended.
        auto last = lastFresh_.find(base);
        std::string name = last != lastFresh_.end() ? last->second : base;
        while (names_.count(name)) name = nextName(name);
        names_.insert(name);
        lastFresh_[base] = name;
        return name;
    }
    Element& addBefore(std::string category, std::string_view name, std::string_view type, const SourceLocation& from) {
        Element node = made(std::move(category), name, from);
        if (!type.empty()) put(node, "type", type, from);
        names_.insert(std::string(name));
        before.push_back(std::move(node));
        return before.back();
    }
    // Walks the graph's children; `visit(child)` may change the child, add nodes and mark children removed.
    template <typename Visit>
    void walk(Visit&& visit) {
        std::vector<std::pair<std::size_t, std::vector<Element>>> inserts;  // at child index, before it
        for (std::size_t i = 0; i < graph.children.size(); ++i) {
            if (!graph.children[i].isElement()) continue;
            visit(graph.children[i]);
            if (!before.empty()) inserts.emplace_back(i, std::move(before));
            if (!after.empty()) inserts.emplace_back(i + 1, std::move(after));
            before.clear();
            after.clear();
        }
        std::set<std::string_view> drop(removed.begin(), removed.end());
        if (!inserts.empty() || !drop.empty()) {
            std::vector<Element> children;
            children.reserve(graph.children.size());
            std::size_t next = 0;
            for (std::size_t i = 0; i <= graph.children.size(); ++i) {
                for (; next < inserts.size() && inserts[next].first == i; ++next)
                    for (Element& e : inserts[next].second) children.push_back(std::move(e));
                if (i == graph.children.size()) break;
                Element& c = graph.children[i];
                if (!(c.isElement() && drop.count(c.name()))) children.push_back(std::move(c));
            }
            graph.children = std::move(children);
        }
        removed.clear();
        index();
    }
    // The node of that name among the graph's children and the nodes waiting to be added.
    Element* node(std::string_view name) {
        auto it = nodes_.find(name);
        if (it != nodes_.end() && it->second < graph.children.size()) {
            Element& c = graph.children[it->second];
            if (c.name() == name) return &c;
        }
        for (Element& c : before)
            if (c.name() == name) return &c;
        return nullptr;
    }

private:
    void index() {
        names_.clear();
        nodes_.clear();
        lastFresh_.clear();
        for (std::size_t i = 0; i < graph.children.size(); ++i) {
            const Element& c = graph.children[i];
            if (!c.isElement()) continue;
            names_.insert(std::string(c.name()));
            if (isNode(c)) nodes_.emplace(std::string(c.name()), i);
        }
    }
    std::unordered_set<std::string> names_;
    std::unordered_map<std::string, std::string> lastFresh_;
    std::map<std::string, std::size_t, std::less<>> nodes_;
};

// Calls visit(element, parent) for every element below root, parents before children. visit may change
// the element and its own children, not its siblings.
template <typename Visit>
void forEachElement(Element& parent, Visit&& visit) {
    for (Element& c : parent.children) {
        if (!c.isElement()) continue;
        visit(c, parent);
        forEachElement(c, visit);
    }
}

// Calls visit(graph) for the document root and every nodegraph below it.
template <typename Visit>
void forEachGraph(Element& root, Visit&& visit) {
    visit(root);
    for (Element& c : root.children)
        if (c.isElement() && (c.is("nodegraph") || c.is("opgraph"))) forEachGraph(c, visit);
}

// The names a port of the graph being rewritten names, for resolveConnection (model/connection.h): nodes
// among the graph's children and the nodes waiting to be added.
struct EditScope {
    GraphEdit& edit;
    const Element& root;

    const Element* node(std::string_view name) const { return edit.node(name); }
    const Element* ownNode(std::string_view) const { return nullptr; }
    const Element* nodeGraph(std::string_view name) const {
        const Element* nested = &edit.graph == &root ? nullptr : childOf(edit.graph, "nodegraph", name);
        return nested ? nested : childOf(root, "nodegraph", name);
    }
    const Element* output(const Element& parent, std::string_view name) const { return childOf(parent, "output", name); }
    const Element* documentOutput(std::string_view name) const { return childOf(root, "output", name); }
    const Element* interfaceInput(std::string_view name) const { return childOf(edit.graph, "input", name); }
};

// The node a port takes its value from, as the semantic layer reads its attributes (MaterialX's
// Input::getConnectedNode), followed through a nodegraph's or the document's output to the node behind
// it; null when it is not wired to a node (a value, an interface input, or a name that is not there).
// `edit` is the port's graph.
const Element* connectedNode(const Element& port, GraphEdit& edit, const Element& root) {
    Connection c = resolveConnection(port, EditScope{edit, root});
    if (c.kind == Connection::Kind::Node) return c.node;
    if (c.kind != Connection::Kind::GraphOutput && c.kind != Connection::Kind::DocumentOutput) return nullptr;
    const Element& graph = c.nodeGraph ? *c.nodeGraph : root;
    std::string_view behind = c.output->attribute("nodename");
    if (&graph == &edit.graph) return edit.node(behind);
    for (const Element& n : graph.children)
        if (isNode(n) && n.name() == behind) return &n;
    return nullptr;
}

// Ports of `graph` wired to the node of that name: its nodes' inputs and its outputs.
template <typename Visit>
void forEachDownstreamPort(Element& graph, std::string_view nodeName, Visit&& visit) {
    for (Element& c : graph.children) {
        if (c.is("output") && c.attribute("nodename") == nodeName) visit(c);
        if (!isNode(c)) continue;
        for (Element& port : c.children)
            if (port.is("input") && port.attribute("nodename") == nodeName && !port.hasAttribute("nodegraph")) visit(port);
    }
}

std::string replaceChars(std::string text, char from, char to) {
    std::replace(text.begin(), text.end(), from, to);
    return text;
}

std::string replaceAll(std::string text, std::string_view from, std::string_view to) {
    for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size())
        text.replace(at, from.size(), to);
    return text;
}

// ---- Shader references (the material elements of 1.26 - 1.37) -------------------------------------------

std::string nodeDefType(const Element& nodedef) {
    if (nodedef.hasAttribute("type")) return std::string(nodedef.type());
    std::vector<const Element*> outputs = nodedef.childElements("output");
    if (outputs.size() == 1) return std::string(outputs[0]->type());
    return outputs.empty() ? std::string() : "multioutput";
}

// The document's own nodedef a shaderref names, by its nodedef attribute or by its node, type and target.
Element* shaderNodeDef(Element& root, const Element& shaderRef) {
    if (shaderRef.hasAttribute("nodedef")) return childOf(root, "nodedef", shaderRef.attribute("nodedef"));
    if (!shaderRef.hasAttribute("node")) return nullptr;
    std::string_view node = shaderRef.attribute("node"), type = shaderRef.type(), target = shaderRef.attribute("target");
    for (Element& nd : root.children) {
        if (!nd.is("nodedef") || nd.attribute("node") != node) continue;
        if (!target.empty() && nd.hasAttribute("target") && nd.attribute("target") != target) continue;
        if (!type.empty() && nodeDefType(nd) != type) continue;
        return &nd;
    }
    return nullptr;
}

// ---- The steps, each from the version it is named after to the next ------------------------------------

void from1_22(Element& root, Diagnostics&) {
    forEachElement(root, [](Element& e, Element&) {
        if (e.type() == "vector") put(e, "type", "vector3");
    });
}

void from1_23(Element& root, Diagnostics&) {
    forEachElement(root, [](Element& e, Element&) {
        if (e.is("shader")) renameAttribute(e, "shadername", "node");
        if (e.is("assign")) e.category = "materialassign";
    });
}

void from1_24(Element& root, Diagnostics&) {
    forEachElement(root, [](Element& e, Element&) {
        if (e.is("input")) renameAttribute(e, "graphname", "opgraph");
    });
}

void from1_25(Element& root, Diagnostics&) {
    forEachElement(root, [](Element& e, Element&) {
        if (!e.is("constant")) return;
        for (Element& c : e.children)
            if (c.isElement() && c.name() == "color") {
                rename(c, "value");
                break;
            }
    });
}

void from1_26(Element& root, Diagnostics&) {
    // Categories renamed in place; an opgraph node reference (a parameter of type opgraphnode) becomes a
    // connection.
    forEachGraph(root, [&](Element& graph) {
        GraphEdit edit(graph);  // for looking nodes up: nothing is added
        for (Element& child : graph.children) {
            if (child.is("opgraph")) child.category = "nodegraph";
            if (child.is("output")) {
                auto& c = child.children;
                for (const Element& p : c)
                    if (p.is("parameter") && p.type() == "opgraphnode" && p.name() == "in")
                        put(child, "nodename", p.attribute("value"), p.location);
                c.erase(std::remove_if(c.begin(), c.end(),
                                       [](const Element& p) { return p.is("parameter") && p.type() == "opgraphnode"; }),
                        c.end());
            }
            if (!isNode(child)) continue;
            for (Element& p : child.children) {
                if (!p.is("parameter") || p.type() != "opgraphnode") continue;
                p.category = "input";
                renameAttribute(p, "value", "nodename");
                const Element* node = connectedNode(p, edit, root);
                put(p, "type", node && !node->type().empty() ? node->type() : "color3");
            }
        }
    });
    for (Element& child : root.children) {
        if (child.is("shader")) {
            child.category = "nodedef";
            if (child.hasAttribute("shadertype")) put(child, "type", "surfaceshader", child.findAttribute("shadertype")->location);
            if (child.hasAttribute("shaderprogram"))
                put(child, "node", child.attribute("shaderprogram"), child.findAttribute("shaderprogram")->location);
        }
        if (child.is("material"))
            for (Element& ref : child.children)
                if (ref.is("shaderref") && ref.hasAttribute("shadertype")) {
                    put(ref, "type", "surfaceshader", ref.findAttribute("shadertype")->location);
                    ref.removeAttribute("shadertype");
                }
    }

    // A shaderref that names its shader only by its own name gets the nodedef and node spelled out.
    for (Element& mat : root.children) {
        if (!mat.is("material")) continue;
        for (Element& ref : mat.children) {
            if (!ref.is("shaderref") || shaderNodeDef(root, ref)) continue;
            if (Element* nd = childOf(root, "nodedef", ref.name())) {
                put(ref, "nodedef", nd->name());
                put(ref, "node", nd->attribute("node"));
            }
        }
    }

    // A nodedef input wired to an opgraph output becomes a bindinput on each shaderref of that nodedef.
    for (Element& nd : root.children) {
        if (!nd.is("nodedef")) continue;
        for (Element& in : nd.children) {
            if (!in.is("input") || !in.hasAttribute("opgraph") || !in.hasAttribute("graphoutput")) continue;
            for (Element& mat : root.children) {
                if (!mat.is("material")) continue;
                for (Element& ref : mat.children) {
                    if (!ref.is("shaderref") || shaderNodeDef(root, ref) != &nd || ref.findChild(in.name())) continue;
                    Element bind = made("bindinput", in.name(), in.location);
                    put(bind, "type", in.type(), in.location);
                    put(bind, "nodegraph", in.attribute("opgraph"), in.findAttribute("opgraph")->location);
                    put(bind, "output", in.attribute("graphoutput"), in.findAttribute("graphoutput")->location);
                    ref.addChild(std::move(bind));
                }
            }
            in.removeAttribute("opgraph");
            in.removeAttribute("graphoutput");
        }
    }

    // Per-geometry udim assignments are gathered into one udimset.
    std::set<std::string> udims;
    const Element* firstUdim = nullptr;
    bool haveSet = false;
    for (Element& gi : root.children) {
        if (!gi.is("geominfo")) continue;
        for (Element& c : gi.children) {
            if (c.is("geomattr")) c.category = "geomprop";
            if (!c.is("geomprop")) continue;
            if (c.name() == "udimset") haveSet = true;
            if (c.name() == "udim") {
                udims.insert(std::string(c.attribute("value")));
                if (!firstUdim) firstUdim = &c;
            }
        }
    }
    if (firstUdim && !haveSet) {
        std::string joined;
        for (const std::string& u : udims) joined += (joined.empty() ? "" : ", ") + u;
        SourceLocation where = firstUdim->location;
        GraphEdit names(root);
        Element info = made("geominfo", names.freshName("geominfo1"), where);
        Element prop = made("geomprop", "udimset", where);
        put(prop, "type", "stringarray", where);
        put(prop, "value", joined, where);
        info.addChild(std::move(prop));
        root.addChild(std::move(info));
    }
}

void from1_34(Element& root, Diagnostics&) {
    forEachElement(root, [](Element& e, Element&) {
        if (e.type() == "matrix") put(e, "type", "matrix44");
        if (e.hasAttribute("default") && !e.hasAttribute("value")) renameAttribute(e, "default", "value");
        if (e.is("materialassign")) put(e, "material", e.name());
    });
}

void from1_35(Element& root, Diagnostics&) {
    forEachElement(root, [](Element& e, Element&) {
        if (e.type() == "geomname" && e.attribute("value") == "*") put(e, "value", "/");
        if (e.type() == "filename" && e.hasAttribute("value"))
            put(e, "value", replaceAll(replaceAll(std::string(e.attribute("value")), "%UDIM", "<UDIM>"), "%UVTILE", "<UVTILE>"));
    });
    forEachElement(root, [&](Element& e, Element&) {
        if (e.is("material")) {
            for (const Element* o : e.childElements("override"))
                for (Element& ref : e.children) {
                    if (!ref.is("shaderref")) continue;
                    Element* nd = shaderNodeDef(root, ref);
                    if (!nd) continue;
                    for (const Element& port : nd->children) {
                        if (!port.isElement() || port.attribute("publicname") != o->name() || ref.findChild(o->name()))
                            continue;
                        if (!port.is("parameter") && !port.is("input")) continue;
                        Element bind = made(port.is("parameter") ? "bindparam" : "bindinput", port.name(), o->location);
                        put(bind, "type", port.type(), o->location);
                        put(bind, "value", o->attribute("value"), o->location);
                        ref.addChild(std::move(bind));
                    }
                }
            for (const Element* inherit : e.childElements("materialinherit"))
                put(e, "inherit", inherit->attribute("material"), inherit->location);
            auto& c = e.children;
            c.erase(std::remove_if(c.begin(), c.end(),
                                   [](const Element& x) { return x.is("override") || x.is("materialinherit"); }),
                    c.end());
        }
        if (e.is("look")) {
            for (const Element* inherit : e.childElements("lookinherit"))
                put(e, "inherit", inherit->attribute("look"), inherit->location);
            auto& c = e.children;
            c.erase(std::remove_if(c.begin(), c.end(), [](const Element& x) { return x.is("lookinherit"); }), c.end());
        }
    });
}

void from1_36(Element& root, Diagnostics&) {
    // A nodedef's type attribute becomes its output "out".
    for (Element& nd : root.children) {
        if (!nd.is("nodedef") || !nd.hasAttribute("type")) continue;
        SourceLocation where = nd.findAttribute("type")->location;
        std::string type(nd.type());
        Element* out = nullptr;
        if (!type.empty() && type != "multioutput") {
            out = childOf(nd, "output", "out");
            if (!out) {
                Element o = made("output", "out", where);
                put(o, "type", type, where);
                out = &nd.addChild(std::move(o));
            }
        }
        nd.removeAttribute("type");
        if (const Attribute* def = nd.findAttribute("defaultinput")) {
            if (out) put(*out, "defaultinput", def->value, def->location);
            nd.removeAttribute("defaultinput");
        }
    }
    // Shader nodedefs of the old shader element (marked by shadertype) go, and so do references to them.
    std::vector<std::string> shaderDefs;
    for (const Element& nd : root.children)
        if (nd.is("nodedef") && nd.hasAttribute("shadertype")) shaderDefs.emplace_back(nd.name());
    for (const std::string& name : shaderDefs) {
        for (Element& mat : root.children)
            if (mat.is("material"))
                for (Element& ref : mat.children)
                    if (ref.is("shaderref") && ref.attribute("nodedef") == name) ref.removeAttribute("nodedef");
        removeChildren(root, "nodedef", name);
    }
    for (Element& gi : root.children)
        if (gi.is("geominfo"))
            for (Element& c : gi.children)
                if (c.is("geomattr")) c.category = "geomprop";

    forEachGraph(root, [&](Element& graph) {
        for (Element& node : graph.children) {
            if (node.is("backdrop") && !node.childElements("parameter").empty()) {
                // The backdrop node becomes a backdrop element; its parameters become its attributes.
                Element backdrop = made("backdrop", node.name(), node.location);
                for (const Element* p : node.childElements("parameter"))
                    if (p->hasAttribute("value")) put(backdrop, p->name(), p->attribute("value"), p->location);
                node = std::move(backdrop);
                continue;
            }
            if (!isNode(node)) continue;
            std::string_view type = node.type();
            if (node.is("geomattrvalue")) {
                node.category = "geompropvalue";
                renameAttribute(node, "attrname", "geomprop");
            } else if (node.is("invert") && (type == "matrix33" || type == "matrix44")) {
                node.category = "invertmatrix";
            } else if (node.is("rotate")) {
                node.category = type == "vector2" ? "rotate2d" : "rotate3d";
            } else if (node.is("compare")) {
                node.category = "ifgreatereq";
                if (Element* in = input(node, "intest")) rename(*in, "value1");
                if (Element* cutoff = node.findChild("cutoff")) {
                    cutoff->category = "input";
                    rename(*cutoff, "value2");
                }
                Element* in1 = input(node, "in1");
                Element* in2 = input(node, "in2");
                if (in1 && in2) {
                    rename(*in1, "in2");
                    rename(*in2, "in1");
                }
            } else if (node.is("transformpoint") || node.is("transformvector") || node.is("transformnormal")) {
                if (!node.findChild("fromspace") && !node.findChild("tospace")) node.category = "transformmatrix";
            } else if (node.is("combine")) {
                node.category = node.findChild("in4") ? "combine4" : node.findChild("in3") ? "combine3" : "combine2";
            } else if (node.is("separate")) {
                if (const Element* in = input(node, "in")) {
                    std::string_view t = in->type();
                    node.category = t == "vector4" || t == "color4"   ? "separate4"
                                    : t == "vector3" || t == "color3" ? "separate3"
                                                                      : "separate2";
                }
            }
        }
    });
}

// The BSDF nodes renamed in 1.38, with whether their old form layered over a "base" input.
struct BsdfRename {
    const char* from;
    const char* to;
    bool layered;
};
constexpr BsdfRename kBsdfRenames[] = {
    {"dielectric_brdf", "dielectric_bsdf", true},
    {"generalized_schlick_brdf", "generalized_schlick_bsdf", true},
    {"sheen_brdf", "sheen_bsdf", true},
    {"thin_film_brdf", "thin_film_bsdf", true},
    {"diffuse_brdf", "oren_nayar_diffuse_bsdf", false},
    {"burley_diffuse_brdf", "burley_diffuse_bsdf", false},
    {"diffuse_btdf", "translucent_bsdf", false},
    {"subsurface_brdf", "subsurface_bsdf", false},
};

void from1_37(Element& root, Diagnostics& notes) {
    // color2 is gone: vector2 takes its place, and channel letters r and a become x and y downstream of a
    // node with a color2 port (as MaterialX decides it: by the ports, not by the node's own type).
    auto remap = [](std::string s) { return replaceChars(replaceChars(std::move(s), 'a', 'y'), 'r', 'x'); };
    forEachGraph(root, [&](Element& graph) {
        std::set<std::string, std::less<>> remapped;  // the nodes whose downstream channels are remapped
        for (Element& node : graph.children) {
            if (node.type() == "color2") put(node, "type", "vector2");
            if (!isNode(node)) continue;
            bool hadColor2 = false;
            for (Element& port : node.children)
                if (port.isElement() && port.type() == "color2") {
                    put(port, "type", "vector2");
                    hadColor2 = true;
                }
            if (!hadColor2) continue;
            remapped.insert(std::string(node.name()));
            if (Element* channels = node.findChild("channels"); channels && channels->hasAttribute("value"))
                put(*channels, "value", remap(std::string(channels->attribute("value"))));
        }
        if (remapped.empty()) return;
        // One pass over the graph's ports for all of them (a port per node would make the step quadratic).
        auto visit = [&](Element& port) {
            if (!remapped.count(port.attribute("nodename")) || port.hasAttribute("nodegraph")) return;
            if (port.hasAttribute("channels")) put(port, "channels", remap(std::string(port.attribute("channels"))));
            if (port.hasAttribute("output")) put(port, "output", remap(std::string(port.attribute("output"))));
        };
        for (Element& c : graph.children) {
            if (c.is("output")) visit(c);
            if (isNode(c))
                for (Element& port : c.children)
                    if (port.is("input")) visit(port);
        }
    });
    forEachElement(root, [](Element& e, Element&) {
        if (e.type() == "color2") put(e, "type", "vector2");
    });

    // Material elements become a shader node per shaderref and a surfacematerial node wired to them.
    GraphEdit edit(root);  // for its names only: the materials are replaced here, not in a walk
    for (std::size_t i = 0; i < root.children.size(); ++i) {
        if (!root.children[i].is("material")) continue;
        Element mat = root.children[i];
        edit.before.clear();
        std::optional<Element> material;
        for (const Element& ref : mat.children) {
            if (!ref.is("shaderref")) continue;
            const Element* nd = shaderNodeDef(root, ref);
            std::string type = nd ? nodeDefType(*nd) : "surfaceshader";
            std::string category(nd ? nd->attribute("node") : ref.attribute("node"));
            if (!material) {
                material = made("surfacematerial", mat.name(), mat.location);
                put(*material, "type", "material", mat.location);
            }
            if (category.empty()) {
                // MaterialX makes a node with no category of it, which no file can hold: the shaderref is
                // kept as written (renamed if its name is taken), the material's shader input left unset
                // (reported: the document is not fully upgraded).
                Element& kept = edit.before.emplace_back(ref);
                std::string name = edit.freshName(std::string(ref.name()));
                put(kept, "name", name);
                notes.push_back({Severity::Warning, "spec/legacy-version",
                                 "shaderref '" + std::string(ref.name()) +
                                     "' names no shader (no nodedef found, no node=): kept as it is, not upgraded" +
                                     (name == ref.name() ? std::string() : " (renamed '" + name + "', its name is taken)"),
                                 ref.location,
                                 {}});
                continue;
            }
            Element& shader = edit.addBefore(category, edit.freshName(std::string(ref.name())), type, ref.location);
            for (const char* attr : {"nodedef", "target", "version"})
                if (const Attribute* a = ref.findAttribute(attr)) put(shader, attr, a->value, a->location);
            for (const Element& bind : ref.children) {
                const char* as = bind.is("bindinput") || bind.is("bindparam") ? "input" : bind.is("bindtoken") ? "token" : nullptr;
                if (!as) continue;
                Element port = made(as, bind.name(), bind.location);
                copyContent(port, bind);
                shader.addChild(std::move(port));
            }
            if (!childOf(*material, "input", type)) {
                Element& in = addInput(*material, type, type, ref.location);
                put(in, "nodename", shader.name(), ref.location);
            }
        }
        std::vector<Element> replacement = std::move(edit.before);
        if (material) {
            for (const Attribute& a : mat.attributes)
                if (!material->hasAttribute(a.name)) material->attributes.push_back(a);
            replacement.push_back(std::move(*material));
        }
        root.children.erase(root.children.begin() + static_cast<std::ptrdiff_t>(i));
        root.children.insert(root.children.begin() + static_cast<std::ptrdiff_t>(i),
                             std::make_move_iterator(replacement.begin()), std::make_move_iterator(replacement.end()));
        i += replacement.size();
        --i;
    }

    forEachGraph(root, [&](Element& graph) {
        GraphEdit edit(graph);
        edit.walk([&](Element& node) {
            if (!isNode(node)) return;
            if (node.is("atan2")) {
                Element* in1 = input(node, "in1");
                Element* in2 = input(node, "in2");
                if (in1) rename(*in1, "in2");
                if (in2) rename(*in2, "in1");
            } else if (node.is("rotate3d")) {
                if (Element* axis = node.findChild("axis")) axis->category = "input";
            } else if (node.is("dielectric_btdf")) {
                node.category = "dielectric_bsdf";
                removeChildren(node, "input", "interior");
                put(addInput(node, "scatter_mode", "string", node.location), "value", "T");
            } else if (node.is("conductor_brdf")) {
                // The artistic parameters move to an artistic_ior node, which gives the physical ones.
                node.category = "conductor_bsdf";
                std::string name = edit.freshName(std::string(node.name()) + "__artistic_ior");
                Element& ior = edit.addBefore("artistic_ior", name, "multioutput", node.location);
                for (const char* out : {"ior", "extinction"}) {
                    Element o = made("output", out, node.location);
                    put(o, "type", "color3");
                    ior.addChild(std::move(o));
                }
                copyInput(node, "reflectivity", ior, "reflectivity");
                copyInput(node, "edge_color", ior, "edge_color");
                removeChildren(node, "input", "reflectivity");
                removeChildren(node, "input", "edge_color");
                for (const char* out : {"ior", "extinction"}) {
                    Element& in = addInput(node, out, "color3", node.location);
                    put(in, "nodename", name);
                    put(in, "output", out);
                }
            } else if (node.is("artistic_ior")) {
                for (Element& o : node.children)
                    if (o.is("output") && (o.name() == "ior" || o.name() == "extinction")) put(o, "type", "color3");
            } else {
                for (const BsdfRename& r : kBsdfRenames) {
                    if (!node.is(r.from)) continue;
                    node.category = r.to;
                    if (!r.layered) break;
                    // A base input layered this BSDF over another; a layer node now does that, under the
                    // BSDF's old name so that what was wired to it stays wired.
                    Element* base = input(node, "base");
                    if (base) {
                        if (const Element* baseNode = connectedNode(*base, edit, root)) {
                            std::string oldName(node.name());
                            std::string baseName(baseNode->name());
                            std::string topName = edit.freshName(oldName + "__layer_top");
                            rename(node, topName);
                            Element layer = made("layer", oldName, node.location);
                            put(layer, "type", "BSDF");
                            put(addInput(layer, "top", "BSDF", node.location), "nodename", topName);
                            put(addInput(layer, "base", "BSDF", base->location), "nodename", baseName);
                            edit.after.push_back(std::move(layer));
                        }
                        removeChildren(node, "input", "base");
                    }
                    break;
                }
            }
        });
        // artistic_ior's outputs are color3 now: a vector3 input wired to one goes through a convert node.
        edit.walk([&](Element& node) {
            if (!isNode(node)) return;
            for (Element& in : node.children) {
                if (!in.is("input") || in.type() != "vector3") continue;
                std::string_view out = in.attribute("output");
                if (out != "ior" && out != "extinction") continue;
                const Element* upstream = connectedNode(in, edit, root);
                if (!upstream || !upstream->is("artistic_ior")) continue;
                std::string upstreamName(upstream->name());
                std::string outName(out);
                Element& convert = edit.addBefore("convert", edit.freshName(std::string(node.name()) + "__convert_" + outName),
                                                  "vector3", in.location);
                Element& cin = addInput(convert, "in", "color3", in.location);
                put(cin, "nodename", upstreamName);
                put(cin, "output", outName);
                put(in, "nodename", convert.name());
                in.removeAttribute("output");
            }
        });
    });

    // In a nodegraph, a node may not share its name with an interface input its nodes refer to.
    for (Element& graph : root.children) {
        if (!graph.is("nodegraph")) continue;
        graph.removeAttribute("version");
        std::set<std::string> interfaceNames;
        for (const Element& node : graph.children)
            if (isNode(node))
                for (const Element& port : node.children)
                    if (port.isElement() && port.hasAttribute("interfacename"))
                        interfaceNames.insert(std::string(port.attribute("interfacename")));
        GraphEdit edit(graph);
        for (const std::string& name : interfaceNames) {
            Element* clash = edit.node(name);
            if (!clash) continue;
            std::string fresh = edit.freshName(name);
            forEachDownstreamPort(graph, name, [&](Element& port) { put(port, "nodename", fresh); });
            rename(*clash, fresh);
        }
    }

    // Parameters are inputs now; a nodedef's are uniform.
    forEachElement(root, [](Element& e, Element& parent) {
        bool interface = e.is("nodedef") || e.is("nodegraph") || e.is("implementation") || (isGraph(parent) && isNode(e));
        if (!interface) return;
        for (Element& p : e.children)
            if (p.is("parameter")) {
                p.category = "input";
                if (e.is("nodedef")) put(p, "uniform", "true");
            }
    });
}

// ---- 1.38 -> 1.39: channels, swizzle, and the nodes that changed their signature ---------------------------

int channelIndex(char c) {
    switch (c) {
        case 'r': case 'x': return 0;
        case 'g': case 'y': return 1;
        case 'b': case 'z': return 2;
        case 'a': case 'w': return 3;
        default: return -1;
    }
}
bool isChannelConstant(char c) { return c == '0' || c == '1'; }

int channelCount(std::string_view type) {
    if (type == "float") return 1;
    if (type == "vector2") return 2;
    if (type == "color3" || type == "vector3") return 3;
    if (type == "color4" || type == "vector4") return 4;
    return 0;
}

std::vector<std::string> valueTokens(std::string_view value) {
    std::vector<std::string> tokens;
    std::string current;
    for (char c : value) {
        if (c == ',' || c == ' ') {
            if (!current.empty()) tokens.push_back(std::move(current));
            current.clear();
        } else {
            current += c;
        }
    }
    if (!current.empty()) tokens.push_back(std::move(current));
    return tokens;
}

// A channels attribute on a port becomes a swizzle node in front of it (rewritten by swizzleToNodes).
void channelsToSwizzle(Element& graph, Element& root) {
    GraphEdit edit(graph);
    edit.walk([&](Element& child) {
        auto handle = [&](Element& port) {
            std::string channels(port.attribute("channels"));
            if (channels.empty()) return;
            const Element* upstream = connectedNode(port, edit, root);
            std::string upstreamType(upstream ? upstream->type() : std::string_view());
            if (upstreamType.empty() || upstreamType == "multioutput") {
                if (channels == "xx" || channels == "xxx" || channels == "xxxx") upstreamType = "float";
                else if (channels == "xyz" || channels == "x" || channels == "y" || channels == "z") upstreamType = "vector3";
                else if (channels == "rgba" || channels == "a") upstreamType = "color4";
                else upstreamType = port.type() == "color3" ? "color4" : "color3";
            }
            if (upstreamType == "float" && port.type() == "float") {
                port.removeAttribute("channels");
                return;
            }
            SourceLocation where = port.findAttribute("channels")->location;
            Element& swizzle = edit.addBefore("swizzle", edit.freshName("swizzle"), port.type(), where);
            Element& in = addInput(swizzle, "in", upstreamType, port.location);
            copyContent(in, port);
            in.removeAttribute("channels");
            put(in, "type", upstreamType);
            put(addInput(swizzle, "channels", "string", where), "value", channels, where);
            std::string graphRef(port.attribute("nodegraph"));
            for (const char* attr : {"output", "interfacename", "channels", "nodegraph", "value"}) port.removeAttribute(attr);
            put(port, "nodename", swizzle.name(), where);
            // A reference to a nodegraph now names the graph the swizzle is in (none at the document's level).
            if (!graphRef.empty() && !graph.is("materialx")) put(port, "nodegraph", graph.name());
        };
        if (child.is("output")) {
            handle(child);
        } else if (isNode(child)) {
            for (Element& port : child.children)
                if (port.is("input")) handle(port);
        }
    });
}

void swizzleToNodes(Element& node, GraphEdit& edit) {
    Element* in = input(node, "in");
    if (!in) return;
    int sourceCount = channelCount(in->type()), destCount = channelCount(node.type());
    if (!sourceCount || !destCount) return;
    const Element* channelsInput = input(node, "channels");
    std::string channels(channelsInput ? channelsInput->attribute("value") : std::string_view());
    std::string sourceType(in->type()), destType(node.type());
    if (in->hasAttribute("value") &&
        (in->hasAttribute("nodename") || in->hasAttribute("nodegraph") || in->hasAttribute("interfacename")))
        in->removeAttribute("value");
    auto isConvertPattern = [&] {
        static const std::pair<const char*, int> patterns[] = {{"rgb", 3},  {"rgb", 4}, {"rgba", 4}, {"xyz", 3}, {"xyz", 4},
                                                               {"xyzw", 4}, {"rr", 1},  {"rrr", 1},  {"xx", 1},  {"xxx", 1}};
        for (const auto& [p, n] : patterns)
            if (channels == p && sourceCount == n) return true;
        return false;
    };
    SourceLocation where = node.location;
    if (in->hasAttribute("value")) {
        // A swizzle of a constant is the swizzled constant.
        std::vector<std::string> tokens = valueTokens(in->attribute("value"));
        std::string first = tokens.empty() ? std::string() : tokens[0];
        std::string value;
        auto append = [&](const std::string& t) { value += (value.empty() ? "" : ", ") + t; };
        for (int i = 0; i < destCount; ++i) {
            char c = i < static_cast<int>(channels.size()) ? channels[static_cast<std::size_t>(i)] : 0;
            int index = channelIndex(c);
            if (index >= 0) {
                if (index < static_cast<int>(tokens.size())) append(tokens[static_cast<std::size_t>(index)]);
            } else if (isChannelConstant(c)) {
                append(c == '1' ? "1" : "0");
            } else {
                append(first);
            }
        }
        node.category = "constant";
        node.removeAttribute("nodedef");
        SourceLocation valueAt = in->location;
        removeChildren(node, "input", "in");
        put(addInput(node, "value", destType, valueAt), "value", value, valueAt);
    } else if (destCount == 1) {
        node.category = "extract";
        node.removeAttribute("nodedef");
        if (!channels.empty() && channelIndex(channels[0]) >= 0)
            put(addInput(node, "index", "integer", channelsInput->location), "value", std::to_string(channelIndex(channels[0])));
    } else if (sourceType != destType && isConvertPattern()) {
        node.category = "convert";
        node.removeAttribute("nodedef");
    } else if (sourceCount == 1) {
        node.category = "combine" + std::to_string(destCount);
        node.removeAttribute("nodedef");
        for (int i = 0; i < destCount; ++i) {
            std::string name = "in" + std::to_string(i + 1);
            char c = i < static_cast<int>(channels.size()) ? channels[static_cast<std::size_t>(i)] : 0;
            Element& ci = addInput(node, name, "float", in->location);
            if (isChannelConstant(c)) put(ci, "value", c == '1' ? "1" : "0");
            else copyInput(node, "in", node, name);
            in = input(node, "in");  // addInput may have moved it
        }
        removeChildren(node, "input", "in");
    } else {
        // Channels picked from a vector or colour: a separate node in front, a combine node here.
        std::string separateName = edit.freshName("separate");
        Element& separate = edit.addBefore("separate" + std::to_string(sourceCount), separateName, "multioutput", where);
        copyInput(node, "in", separate, "in");
        node.category = "combine" + std::to_string(destCount);
        node.removeAttribute("nodedef");
        bool colour = sourceType.rfind("color", 0) == 0;
        for (int i = 0; i < destCount; ++i) {
            Element& ci = addInput(node, "in" + std::to_string(i + 1), "float", channelsInput ? channelsInput->location : where);
            char c = i < static_cast<int>(channels.size()) ? channels[static_cast<std::size_t>(i)] : 0;
            if (c == 0 || channelIndex(c) >= 0) {
                put(ci, "nodename", separateName);
                put(ci, "output", c ? std::string("out") + c : colour ? "outr" : "outx");
            } else if (isChannelConstant(c)) {
                put(ci, "value", c == '1' ? "1" : "0");
            }
            channelsInput = input(node, "channels");
        }
        removeChildren(node, "input", "in");
    }
    removeChildren(node, "input", "channels");
}

// The BSDFs that take thin-film parameters of their own since 1.39.
bool takesThinFilm(const Element& node) {
    return node.is("dielectric_bsdf") || node.is("conductor_bsdf") || node.is("generalized_schlick_bsdf");
}

// Nodes of the graph upstream of `start` (itself included), each once.
std::vector<std::string> upstreamNodes(GraphEdit& edit, const Element& start) {
    std::vector<std::string> seen{std::string(start.name())};
    for (std::size_t i = 0; i < seen.size(); ++i) {
        Element* n = edit.node(seen[i]);
        if (!n) continue;
        for (const Element& port : n->children) {
            if (!port.is("input") || port.hasAttribute("nodegraph")) continue;
            std::string up(port.attribute("nodename"));
            if (!up.empty() && std::find(seen.begin(), seen.end(), up) == seen.end()) seen.push_back(up);
        }
    }
    return seen;
}

void from1_38(Element& root, Diagnostics&) {
    forEachGraph(root, [&](Element& graph) { channelsToSwizzle(graph, root); });
    forEachGraph(root, [&](Element& graph) {
        GraphEdit edit(graph);
        edit.walk([&](Element& node) {
            if (!isNode(node)) return;
            if (node.is("layer")) {
                // A thin_film_bsdf layered over a BSDF becomes the thin-film inputs of the BSDFs below it.
                Element* topIn = input(node, "top");
                Element* baseIn = input(node, "base");
                const Element* top = topIn ? connectedNode(*topIn, edit, root) : nullptr;
                const Element* base = baseIn ? connectedNode(*baseIn, edit, root) : nullptr;
                if (!top || !base || !top->is("thin_film_bsdf")) return;
                std::string topName(top->name()), baseName(base->name()), layerName(node.name());
                for (const std::string& name : upstreamNodes(edit, node)) {
                    Element* up = edit.node(name);
                    if (!up || !takesThinFilm(*up)) continue;
                    const Element* mode = input(*up, "scatter_mode");
                    if (mode && mode->attribute("value") == "T") continue;
                    const Element* film = edit.node(topName);
                    copyInput(*film, "thickness", *up, "thinfilm_thickness");
                    copyInput(*film, "ior", *up, "thinfilm_ior");
                }
                forEachDownstreamPort(graph, layerName, [&](Element& port) { put(port, "nodename", baseName); });
                edit.removed.push_back(layerName);
                edit.removed.push_back(topName);
            } else if (node.is("subsurface_bsdf")) {
                Element* radius = input(node, "radius");
                if (!radius || radius->type() != "vector3") return;
                Element& convert = edit.addBefore("convert", edit.freshName("convert"), "color3", radius->location);
                copyInput(node, "radius", convert, "in");
                radius = input(node, "radius");
                connect(*radius, convert.name());
                put(*radius, "type", "color3");
            } else if (node.is("switch")) {
                // Five inputs became ten; a constant "which" past the old five fell back to the first.
                Element* which = input(node, "which");
                if (!which || !which->hasAttribute("value")) return;
                float value = 0;
                if (std::sscanf(std::string(which->attribute("value")).c_str(), "%f", &value) == 1 && value >= 5)
                    put(*which, "value", "0");
            } else if (node.is("swizzle")) {
                swizzleToNodes(node, edit);
            } else if (node.is("atan2")) {
                if (Element* in1 = input(node, "in1")) rename(*in1, "iny");
                if (Element* in2 = input(node, "in2")) rename(*in2, "inx");
            } else if (node.is("normalmap")) {
                Element* space = input(node, "space");
                if (space && space->attribute("value") == "object") {
                    // An object-space normal map is a remap to [-1, 1] and a normalize.
                    SourceLocation where = space->location;
                    std::string multiplyName = edit.freshName("multiply");
                    Element& multiply = edit.addBefore("multiply", multiplyName, "vector3", where);
                    copyInput(node, "in", multiply, "in1");
                    put(addInput(multiply, "in2", "float", where), "value", "2");
                    std::string subtractName = edit.freshName("subtract");
                    Element& subtract = edit.addBefore("subtract", subtractName, "vector3", where);
                    put(addInput(subtract, "in1", "vector3", where), "nodename", multiplyName);
                    put(addInput(subtract, "in2", "float", where), "value", "1");
                    node.category = "normalize";
                    auto& c = node.children;
                    c.erase(std::remove_if(c.begin(), c.end(), [](const Element& e) { return e.is("input"); }), c.end());
                    put(addInput(node, "in", "vector3", where), "nodename", subtractName);
                    if (node.hasAttribute("nodedef")) put(node, "nodedef", "ND_normalize_vector3");
                } else {
                    // Tangent space is the only space left; a missing bitangent is cross(N, T).
                    removeChildren(node, "input", "space");
                    const Element* normal = input(node, "normal");
                    const Element* tangent = input(node, "tangent");
                    if ((normal || tangent) && !input(node, "bitangent")) {
                        SourceLocation where = normal ? normal->location : tangent->location;
                        std::string crossName = edit.freshName("normalmap_cross");
                        Element& cross = edit.addBefore("crossproduct", crossName, "vector3", where);
                        copyInput(node, "normal", cross, "in1");
                        copyInput(node, "tangent", cross, "in2");
                        std::string normName = edit.freshName("normalmap_cross_norm");
                        Element& norm = edit.addBefore("normalize", normName, "vector3", where);
                        put(addInput(norm, "in", "vector3", where), "nodename", crossName);
                        put(addInput(node, "bitangent", "vector3", where), "nodename", normName);
                    }
                    if (node.attribute("nodedef") == "ND_normalmap") put(node, "nodedef", "ND_normalmap_float");
                }
            }
        });
    });
}

struct Step {
    int fromMinor;
    int toMinor;
    void (*apply)(Element& root, Diagnostics& notes);
};
constexpr Step kSteps[] = {
    {22, 23, from1_22}, {23, 24, from1_23}, {24, 25, from1_24}, {25, 26, from1_25}, {26, 34, from1_26},
    {34, 35, from1_34}, {35, 36, from1_35}, {36, 37, from1_36}, {37, 38, from1_37}, {38, 39, from1_38},
};

}  // namespace

UpgradeResult upgradeDocument(Document& document) {
    UpgradeResult result;
    Attribute* version = document.root.findAttribute("version");
    if (!version) return result;
    result.fromVersion = version->value;
    if (!isLegacyVersion(version->value)) return result;
    std::optional<std::pair<int, int>> parsed = parseVersion(version->value);
    int minor = parsed->second;
    bool startsChain = parsed->first == 1 && std::any_of(std::begin(kSteps), std::end(kSteps),
                                                          [&](const Step& s) { return s.fromMinor == minor; });
    if (!startsChain) {
        result.status = UpgradeStatus::Unsupported;
        return result;
    }
    for (const Step& step : kSteps)
        if (step.fromMinor == minor) {
            step.apply(document.root, result.diagnostics);
            minor = step.toMinor;
        }
    // The steps may have appended attributes to the root; find the version attribute again.
    document.root.findAttribute("version")->value = std::string(kCurrentVersion);
    result.status = UpgradeStatus::Upgraded;
    return result;
}

}  // namespace mxkit
