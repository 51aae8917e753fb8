#include "mxkit/diff/interface.h"

#include <algorithm>
#include <set>
#include <unordered_map>

#include <fmt/core.h>

#include "mxkit/diff/content.h"
#include "mxkit/model/value.h"

namespace mxkit::diff {
namespace {

struct Sides {
    const LibraryVersion& oldVersion;
    const LibraryVersion& newVersion;
    std::vector<Change>& changes;

    Change& add(std::string kind, Impact impact, std::string nodedef, std::string element, const SourceLocation& where,
                bool inOld, std::string message) {
        Change c;
        c.kind = std::move(kind);
        c.impact = impact;
        c.nodedef = std::move(nodedef);
        c.element = std::move(element);
        c.location = (inOld ? oldVersion : newVersion).shown(where);
        c.message = std::move(message);
        changes.push_back(std::move(c));
        return changes.back();
    }
};

std::string joined(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& s : items) out += (out.empty() ? "" : ",") + s;
    return out;
}

// What an unconnected input takes: its value, else its defaultgeomprop (marked so that the two never compare
// equal), else nothing.
std::string defaultOfInput(const Element& input) {
    if (const Attribute* v = input.findAttribute("value")) return normalizedValue(v->value);
    if (const Attribute* g = input.findAttribute("defaultgeomprop")) return "defaultgeomprop:" + g->value;
    return {};
}

bool hasDefault(const Element& input) { return input.hasAttribute("value") || input.hasAttribute("defaultgeomprop"); }

// Two values of one type mean the same: compared parsed where they parse ("1" and "1.0"), else as written.
bool sameValue(std::string_view type, std::string_view a, std::string_view b, const TypeTable& types) {
    if (a == b) return true;
    if (a.rfind("defaultgeomprop:", 0) == 0 || b.rfind("defaultgeomprop:", 0) == 0) return false;
    ValueResult va = parseValue(type, a, &types), vb = parseValue(type, b, &types);
    return va && vb && *va.value == *vb.value;
}

// The node, outputs and inputs (names and types, in no order): what a rename keeps.
std::string signatureOf(const LibrarySet& set, const NodeDef& nd) {
    std::vector<std::string> ports;
    for (const PortDef& p : set.allInputs(nd)) ports.push_back("i:" + p.name + ":" + p.type);
    for (const PortDef& p : set.allOutputs(nd)) ports.push_back("o:" + p.name + ":" + p.type);
    std::sort(ports.begin(), ports.end());
    return nd.node + "|" + joined(ports);
}

// The implementations of a nodedef, each as its target and its content without its own name and nodedef.
std::string implementationsKey(const LibrarySet& set, const NodeDef& nd) {
    std::vector<std::string> keys;
    for (const ImplementationDef* impl : set.implementationsOf(nd.name))
        keys.push_back(impl->target + "|" + contentKey(*impl->element, {"name", "nodedef"}));
    std::sort(keys.begin(), keys.end());
    return joined(keys);
}

// The targets a nodedef has an implementation for ("" for one that serves every target).
std::set<std::string> targetsOf(const LibrarySet& set, const NodeDef& nd) {
    std::set<std::string> targets;
    for (const ImplementationDef* impl : set.implementationsOf(nd.name)) {
        if (impl->target.empty()) targets.insert("");
        for (std::string& t : splitStringArray(impl->target)) targets.insert(std::move(t));
    }
    return targets;
}

std::string targetName(const std::string& target) { return target.empty() ? "every target" : "target '" + target + "'"; }

void compareInputs(Sides& s, const NodeDef& o, const NodeDef& n) {
    const LibrarySet& os = s.oldVersion.definitions;
    const LibrarySet& ns = s.newVersion.definitions;
    std::vector<PortDef> oldInputs = os.allInputs(o), newInputs = ns.allInputs(n);
    auto find = [](const std::vector<PortDef>& ports, const std::string& name) -> const PortDef* {
        for (const PortDef& p : ports)
            if (p.name == name) return &p;
        return nullptr;
    };
    std::vector<std::size_t> removed, added;
    for (std::size_t i = 0; i < oldInputs.size(); ++i)
        if (!find(newInputs, oldInputs[i].name)) removed.push_back(i);
    for (std::size_t i = 0; i < newInputs.size(); ++i)
        if (!find(oldInputs, newInputs[i].name)) added.push_back(i);

    // A removed and an added input at the same position, with the same type and default, is one renamed. The
    // position is the nearest input before it that both versions have, so that an input removed or added
    // elsewhere does not move it.
    auto anchor = [&](const std::vector<PortDef>& ports, std::size_t index, const std::vector<PortDef>& other) {
        for (std::size_t i = index; i-- > 0;)
            if (find(other, ports[i].name)) return ports[i].name;
        return std::string();
    };
    for (auto r = removed.begin(); r != removed.end();) {
        const PortDef& op = oldInputs[*r];
        std::string position = anchor(oldInputs, *r, newInputs);
        auto a = std::find_if(added.begin(), added.end(), [&](std::size_t i) {
            const PortDef& np = newInputs[i];
            return np.type == op.type && anchor(newInputs, i, oldInputs) == position &&
                   sameValue(op.type, defaultOfInput(*op.element), defaultOfInput(*np.element), ns.types());
        });
        if (a == added.end()) {
            ++r;
            continue;
        }
        const PortDef& np = newInputs[*a];
        Change& c = s.add("input-renamed", Impact::Breaking, n.name, n.name + "/" + np.name, np.element->location, false,
                          fmt::format("input '{}' of {} is renamed '{}': documents setting '{}' no longer resolve to it",
                                      op.name, n.name, np.name, op.name));
        c.oldValue = op.name;
        c.newValue = np.name;
        added.erase(a);
        r = removed.erase(r);
    }
    for (std::size_t i : removed) {
        const PortDef& op = oldInputs[i];
        s.add("input-removed", Impact::Breaking, n.name, n.name + "/" + op.name, op.element->location, true,
              fmt::format("input '{}' ({}) of {} is removed: documents setting it no longer resolve", op.name, op.type, n.name));
    }
    for (std::size_t i : added) {
        const PortDef& np = newInputs[i];
        bool withDefault = hasDefault(*np.element) || np.element->is("token");
        Change& c = s.add("input-added", withDefault ? Impact::Compatible : Impact::Breaking, n.name, n.name + "/" + np.name,
                          np.element->location, false,
                          withDefault ? fmt::format("input '{}' ({}) is added to {}", np.name, np.type, n.name)
                                      : fmt::format("input '{}' ({}) is added to {} without a default value", np.name, np.type, n.name));
        if (hasDefault(*np.element)) c.newValue = defaultOfInput(*np.element);
    }
    for (const PortDef& op : oldInputs) {
        const PortDef* np = find(newInputs, op.name);
        if (!np) continue;
        std::string element = n.name + "/" + op.name;
        if (op.type != np->type) {
            Change& c = s.add("input-type-changed", Impact::Breaking, n.name, element, np->element->location, false,
                              fmt::format("input '{}' of {} changes type from {} to {}", op.name, n.name, op.type, np->type));
            c.oldValue = op.type;
            c.newValue = np->type;
            continue;
        }
        std::string od = defaultOfInput(*op.element), nd = defaultOfInput(*np->element);
        if (!sameValue(op.type, od, nd, ns.types())) {
            Change& c = s.add("input-default-changed", Impact::Look, n.name, element, np->element->location, false,
                              fmt::format("the default of input '{}' of {} changes from '{}' to '{}'", op.name, n.name, od, nd));
            c.oldValue = od;
            c.newValue = nd;
        }
        std::vector<std::string> oe = splitStringArray(op.element->attribute("enum"));
        std::vector<std::string> ne = splitStringArray(np->element->attribute("enum"));
        if (oe != ne) {
            // Values only appended keep every document's meaning; a value removed or moved changes what an
            // enumvalues index or a string value selects.
            bool appended = ne.size() > oe.size() && std::equal(oe.begin(), oe.end(), ne.begin());
            Change& c = s.add("input-enum-changed", appended ? Impact::Compatible : Impact::Look, n.name, element,
                              np->element->location, false,
                              fmt::format("the choices of input '{}' of {} change from '{}' to '{}'", op.name, n.name,
                                          joined(oe), joined(ne)));
            c.oldValue = joined(oe);
            c.newValue = joined(ne);
        }
    }
}

void compareOutputs(Sides& s, const NodeDef& o, const NodeDef& n) {
    const LibrarySet& os = s.oldVersion.definitions;
    const LibrarySet& ns = s.newVersion.definitions;
    std::vector<PortDef> oldOutputs = os.allOutputs(o), newOutputs = ns.allOutputs(n);
    // A node's type is its single output's type, or multioutput: going from one to several changes it.
    bool typeChanges = os.outputType(o) != ns.outputType(n);
    for (const PortDef& op : oldOutputs) {
        auto np = std::find_if(newOutputs.begin(), newOutputs.end(), [&](const PortDef& p) { return p.name == op.name; });
        const Element* oe = op.element ? op.element : o.element;
        if (np == newOutputs.end()) {
            s.add("output-removed", Impact::Breaking, n.name, n.name + "/" + op.name, oe->location, true,
                  fmt::format("output '{}' ({}) of {} is removed", op.name, op.type, n.name));
        } else if (np->type != op.type) {
            Change& c = s.add("output-type-changed", Impact::Breaking, n.name, n.name + "/" + op.name,
                              (np->element ? np->element : n.element)->location, false,
                              fmt::format("output '{}' of {} changes type from {} to {}", op.name, n.name, op.type, np->type));
            c.oldValue = op.type;
            c.newValue = np->type;
        }
    }
    for (const PortDef& np : newOutputs) {
        if (std::any_of(oldOutputs.begin(), oldOutputs.end(), [&](const PortDef& p) { return p.name == np.name; })) continue;
        Change& c = s.add("output-added", typeChanges ? Impact::Breaking : Impact::Compatible, n.name, n.name + "/" + np.name,
                          (np.element ? np.element : n.element)->location, false,
                          typeChanges ? fmt::format("output '{}' ({}) is added to {}, whose nodes change type from {} to {}",
                                                    np.name, np.type, n.name, os.outputType(o), ns.outputType(n))
                                      : fmt::format("output '{}' ({}) is added to {}", np.name, np.type, n.name));
        c.newValue = np.type;
    }
}

void compareNodeDef(Sides& s, const NodeDef& o, const NodeDef& n) {
    compareInputs(s, o, n);
    compareOutputs(s, o, n);
    auto attributeChange = [&](std::string_view attribute, const char* kind, Impact impact, const char* what) {
        std::string_view ov = o.element->attribute(attribute), nv = n.element->attribute(attribute);
        if (ov == nv) return;
        Change& c = s.add(kind, impact, n.name, n.name, n.element->location, false,
                          fmt::format("the {} of {} changes from '{}' to '{}'", what, n.name, ov, nv));
        c.oldValue = std::string(ov);
        c.newValue = std::string(nv);
    };
    // A node asking for the old version no longer finds it; an unversioned nodedef gaining a version is
    // still found by unversioned nodes only when it is the default version.
    bool versionBreaks = !o.version.empty() || !n.isDefaultVersion;
    attributeChange("version", "version-changed", versionBreaks ? Impact::Breaking : Impact::Compatible, "version");
    attributeChange("inherit", "inherit-changed", Impact::Look, "base nodedef (inherit)");
    attributeChange("nodegroup", "nodegroup-changed", Impact::Compatible, "nodegroup");

    // Coverage of a target: an implementation for it, for a target it inherits from (1.39's genmsl inherits
    // genglsl, and keeps only its own overrides), or for every target.
    const LibrarySet& os = s.oldVersion.definitions;
    const LibrarySet& ns = s.newVersion.definitions;
    auto covers = [](const LibrarySet& set, const NodeDef& nd, const std::string& t) {
        return t.empty() ? targetsOf(set, nd).count("") > 0 : set.implementationFor(nd.name, t) != nullptr;
    };
    // An implementation for every target stands for each target either version declares (1.38's
    // NG_extract_color3 for all, 1.39's implementations per target): only a declared target left without
    // one is coverage lost. With no targetdefs known, "every target" is compared as it is.
    auto expanded = [&](std::set<std::string> targets) {
        std::set<std::string> known;
        for (const LibrarySet* set : {&os, &ns})
            for (const Element* t : set->elements("targetdef")) known.insert(std::string(t->name()));
        if (targets.count("") && !known.empty()) {
            targets.erase("");
            targets.insert(known.begin(), known.end());
        }
        return targets;
    };
    std::set<std::string> oldTargets = expanded(targetsOf(os, o)), newTargets = expanded(targetsOf(ns, n));
    for (const std::string& t : oldTargets)
        if (!covers(ns, n, t)) {
            Change& c = s.add("implementation-removed", Impact::Breaking, n.name, n.name, n.element->location, false,
                              fmt::format("{} has no implementation for {} any more", n.name, targetName(t)));
            c.oldValue = t;
        }
    for (const std::string& t : newTargets)
        if (!covers(os, o, t)) {
            Change& c = s.add("implementation-added", Impact::Compatible, n.name, n.name, n.element->location, false,
                              fmt::format("{} gains an implementation for {}", n.name, targetName(t)));
            c.newValue = t;
        }
}

void compareTypeDefs(Sides& s) {
    const LibrarySet& os = s.oldVersion.definitions;
    const LibrarySet& ns = s.newVersion.definitions;
    for (const Element* oe : os.elements("typedef")) {
        const Element* ne = ns.element(oe->name());
        if (!ne || !ne->is("typedef")) {
            s.add("typedef-changed", Impact::Breaking, "", std::string(oe->name()), oe->location, true,
                  fmt::format("typedef '{}' is removed", oe->name()));
        } else if (contentKey(*oe, {"doc"}) != contentKey(*ne, {"doc"})) {
            s.add("typedef-changed", Impact::Breaking, "", std::string(ne->name()), ne->location, false,
                  fmt::format("typedef '{}' changes its members or semantic", ne->name()));
        }
    }
    for (const Element* ne : ns.elements("typedef")) {
        const Element* oe = os.element(ne->name());
        if (!oe || !oe->is("typedef"))
            s.add("typedef-changed", Impact::Compatible, "", std::string(ne->name()), ne->location, false,
                  fmt::format("typedef '{}' is added", ne->name()));
    }
}

// Per node category, the nodedef that is its default version.
std::map<std::string, const NodeDef*> defaultVersions(const LibrarySet& set) {
    std::map<std::string, const NodeDef*> out;
    for (const NodeDef* nd : set.nodeDefs())
        if (nd->isDefaultVersion) out.emplace(nd->node + "|" + set.outputType(*nd), nd);
    return out;
}

}  // namespace

InterfaceDiff compareInterfaces(const LibraryVersion& oldVersion, const LibraryVersion& newVersion) {
    InterfaceDiff result;
    Sides s{oldVersion, newVersion, result.changes};
    const LibrarySet& os = oldVersion.definitions;
    const LibrarySet& ns = newVersion.definitions;

    std::vector<const NodeDef*> removed, added;
    for (const NodeDef* o : os.nodeDefs()) {
        if (ns.nodeDef(o->name)) result.matched[o->name] = o->name;
        else removed.push_back(o);
    }
    for (const NodeDef* n : ns.nodeDefs())
        if (!os.nodeDef(n->name)) added.push_back(n);

    // Renames: keyed by signature and implementations, so that a large library pairs them without a quadratic scan.
    std::unordered_map<std::string, std::vector<const NodeDef*>> addedByKey;
    for (const NodeDef* n : added) addedByKey[signatureOf(ns, *n) + "#" + implementationsKey(ns, *n)].push_back(n);
    std::set<const NodeDef*> renamedTo;
    for (auto r = removed.begin(); r != removed.end();) {
        auto it = addedByKey.find(signatureOf(os, **r) + "#" + implementationsKey(os, **r));
        if (it == addedByKey.end() || it->second.empty()) {
            ++r;
            continue;
        }
        const NodeDef* n = it->second.front();
        it->second.erase(it->second.begin());
        renamedTo.insert(n);
        result.matched[n->name] = (*r)->name;
        Change& c = s.add("nodedef-renamed", Impact::Breaking, n->name, n->name, n->element->location, false,
                          fmt::format("nodedef {} is renamed {}: nodes naming nodedef=\"{}\" no longer resolve", (*r)->name,
                                      n->name, (*r)->name));
        c.oldValue = (*r)->name;
        c.newValue = n->name;
        r = removed.erase(r);
    }
    for (const NodeDef* o : removed)
        s.add("nodedef-removed", Impact::Breaking, o->name, o->name, o->element->location, true,
              fmt::format("nodedef {} (node '{}', {}) is removed", o->name, o->node, os.outputType(*o)));
    for (const NodeDef* n : added)
        if (!renamedTo.count(n))
            s.add("nodedef-added", Impact::Compatible, n->name, n->name, n->element->location, false,
                  fmt::format("nodedef {} (node '{}', {}) is added", n->name, n->node, ns.outputType(*n)));

    for (const auto& [newName, oldName] : result.matched) compareNodeDef(s, *os.nodeDef(oldName), *ns.nodeDef(newName));

    std::map<std::string, const NodeDef*> oldDefaults = defaultVersions(os), newDefaults = defaultVersions(ns);
    for (const auto& [key, n] : newDefaults) {
        auto o = oldDefaults.find(key);
        if (o == oldDefaults.end()) continue;
        auto m = result.matched.find(n->name);
        if (m != result.matched.end() && m->second == o->second->name) continue;
        Change& c = s.add("default-version-moved", Impact::Look, n->name, n->name, n->element->location, false,
                          fmt::format("the default version of node '{}' moves from {} to {}: unversioned nodes resolve to it",
                                      n->node, o->second->name, n->name));
        c.oldValue = o->second->name;
        c.newValue = n->name;
    }
    compareTypeDefs(s);
    sortChanges(result.changes);
    return result;
}

}  // namespace mxkit::diff
