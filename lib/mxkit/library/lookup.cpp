// Lookups over an indexed LibrarySet: nodedef inheritance, nodedef resolution for node instances, and
// implementations per target.
#include <algorithm>
#include <set>

#include "mxkit/library/library.h"

namespace mxkit {
namespace {

// A target attribute may list several targets ("genglsl,genmsl"); it matches when any of them is `target`.
bool targetListHas(std::string_view list, std::string_view target) {
    std::size_t start = 0;
    while (start <= list.size()) {
        std::size_t end = list.find(',', start);
        if (end == std::string_view::npos) end = list.size();
        std::string_view item = list.substr(start, end - start);
        while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
        while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
        if (item == target) return true;
        start = end + 1;
    }
    return false;
}

}  // namespace

const NodeDef* LibrarySet::nodeDef(std::string_view name) const {
    auto it = byName_.find(name);
    return it == byName_.end() ? nullptr : it->second.nodedef;
}

const NodeDef* LibrarySet::nodeDefOf(const Element& element) const {
    NodeDefsByElement& index = *nodeDefsByElement_;
    std::call_once(index.built, [&] {
        index.map.reserve(nodeDefs_.size());
        for (const NodeDef* nd : nodeDefs_) index.map.emplace(nd->element, nd);
    });
    auto it = index.map.find(&element);
    return it == index.map.end() ? nullptr : it->second;
}

std::vector<const NodeDef*> LibrarySet::nodeDefsFor(std::string_view category) const {
    auto it = nodeDefsByCategory_.find(category);
    return it == nodeDefsByCategory_.end() ? std::vector<const NodeDef*>{} : it->second;
}

const NodeDef* LibrarySet::baseNodeDef(std::string_view name) const {
    const NodeDef* nd = nodeDef(name);
    return nd || !bases_ ? nd : bases_->nodeDef(name);
}

std::vector<const NodeDef*> LibrarySet::inheritChain(const NodeDef& nodedef) const {
    std::vector<const NodeDef*> chain{&nodedef};
    std::set<const NodeDef*> seen{&nodedef};
    for (const NodeDef* nd = &nodedef; !nd->inherit.empty();) {
        nd = baseNodeDef(nd->inherit);
        if (!nd || !seen.insert(nd).second) break;  // a missing base or a cycle is the linter's to report
        chain.push_back(nd);
    }
    return chain;
}

namespace {

// The chain runs [nearest, farthest): the nodedef itself first, then its bases.
std::vector<PortDef> mergePorts(const NodeDef* const* nearest, const NodeDef* const* farthest, bool inputs) {
    // Walk from the farthest base to the nodedef itself, so that a nearer definition replaces the port in
    // place (keeping the base's order) and new ports are appended. (Sized once: growing the vector copied
    // every port's strings again.)
    std::size_t count = 0;
    for (const NodeDef* const* nd = nearest; nd != farthest; ++nd) count += (inputs ? (*nd)->inputs : (*nd)->outputs).size();
    std::vector<PortDef> merged;
    merged.reserve(count);
    for (const NodeDef* const* it = farthest; it != nearest;) {
        --it;
        for (const PortDef& port : inputs ? (*it)->inputs : (*it)->outputs) {
            auto same = std::find_if(merged.begin(), merged.end(),
                                     [&](const PortDef& p) { return p.name == port.name; });
            if (same != merged.end()) *same = port;
            else merged.push_back(port);
        }
    }
    return merged;
}

std::vector<PortDef> mergePorts(const std::vector<const NodeDef*>& chain, bool inputs) {
    return mergePorts(chain.data(), chain.data() + chain.size(), inputs);
}

}  // namespace

// (Most nodedefs inherit from none: no chain to look up or build, and no set to build for finding a cycle in it.)
std::vector<PortDef> LibrarySet::allInputs(const NodeDef& nodedef) const {
    const NodeDef* self = &nodedef;
    return nodedef.inherit.empty() ? mergePorts(&self, &self + 1, true) : mergePorts(inheritChain(nodedef), true);
}

std::vector<PortDef> LibrarySet::allOutputs(const NodeDef& nodedef) const {
    const NodeDef* self = &nodedef;
    return nodedef.inherit.empty() ? mergePorts(&self, &self + 1, false) : mergePorts(inheritChain(nodedef), false);
}

std::string LibrarySet::outputType(const NodeDef& nodedef) const {
    if (!nodedef.outputs.empty() || nodedef.inherit.empty()) return nodedef.type;
    std::vector<PortDef> outputs = allOutputs(nodedef);
    if (outputs.empty()) return nodedef.type;
    return outputs.size() == 1 ? outputs.front().type : std::string("multioutput");
}

const PortDef* LibrarySet::findInput(const NodeDef& nodedef, std::string_view inputName) const {
    // Resolution asks this for every input of every candidate nodedef: the chain is walked in place, without
    // building it. Inheritance is a few levels deep; past kShortChain steps (a deep chain, or a cycle) the
    // walk falls back to inheritChain, which stops at a cycle.
    constexpr int kShortChain = 16;
    const NodeDef* nd = &nodedef;
    for (int step = 0; nd && step < kShortChain; ++step) {
        for (const PortDef& port : nd->inputs)
            if (port.name == inputName) return &port;
        nd = nd->inherit.empty() ? nullptr : baseNodeDef(nd->inherit);
    }
    if (!nd) return nullptr;
    for (const NodeDef* each : inheritChain(nodedef))
        for (const PortDef& port : each->inputs)
            if (port.name == inputName) return &port;
    return nullptr;
}

NodeDefResolution LibrarySet::resolveNodeDef(const Element& node, std::string_view target, std::string_view category) const {
    NodeDefResolution result;
    if (node.hasAttribute("nodedef")) {
        std::string_view name = node.attribute("nodedef");
        result.nodedef = nodeDef(name);
        if (result.nodedef) result.via = NodeDefResolution::Via::Explicit;
        else result.message = "no nodedef named '" + std::string(name) + "'";
        return result;
    }

    if (category.empty()) category = node.category;
    auto byCategory = nodeDefsByCategory_.find(category);
    if (byCategory == nodeDefsByCategory_.end() || byCategory->second.empty()) {
        result.message = "no nodedef for node category '" + std::string(category) + "'";
        return result;
    }
    const std::vector<const NodeDef*>& candidates = byCategory->second;
    std::string_view type = node.type();
    std::string_view version = node.attribute("version");
    // Inputs only: an instance's <token>s are its own, for filename substitution (MaterialX's
    // hasExactInputMatch looks at inputs alone).
    std::vector<const Element*> setInputs;
    for (const Element& child : node.children)
        if (child.isElement() && child.is("input")) setInputs.push_back(&child);

    std::size_t typeMatches = 0;
    for (const NodeDef* nd : candidates) {
        if (!target.empty() && !nd->target.empty() && !targetListHas(nd->target, target)) continue;
        // An untyped instance is already wrong; matching on inputs alone still lets a linter name the
        // nodedef it was probably meant to be. (Its own type is its output type unless it inherits outputs.)
        bool ownType = !nd->outputs.empty() || nd->inherit.empty();
        if (!type.empty() && (ownType ? std::string_view(nd->type) != type : outputType(*nd) != type)) continue;
        if (version.empty() ? !(nd->version.empty() || nd->isDefaultVersion) : nd->version != version) continue;
        ++typeMatches;
        bool inputsFit = std::all_of(setInputs.begin(), setInputs.end(), [&](const Element* in) {
            const PortDef* port = findInput(*nd, in->name());
            return port && (in->type().empty() || port->type == in->type());
        });
        if (!inputsFit) continue;
        result.nodedef = nd;
        result.via = NodeDefResolution::Via::Signature;
        return result;
    }
    std::string what = "<" + std::string(category) + (type.empty() ? "" : " type=\"" + std::string(type) + "\"") +
                       (version.empty() ? "" : " version=\"" + std::string(version) + "\"") + ">";
    if (typeMatches == 0)
        result.message = "no nodedef of " + what + " has that output type and version (" +
                         std::to_string(candidates.size()) + " nodedefs for the category)";
    else
        result.message = "no nodedef of " + what + " declares every input the node sets with the node's types";
    return result;
}

const ImplementationDef* LibrarySet::implementation(std::string_view name) const {
    auto it = byName_.find(name);
    return it == byName_.end() ? nullptr : it->second.implementation;
}

const Element* LibrarySet::nodeGraph(std::string_view name) const {
    const Element* e = element(name);
    return e && e->is("nodegraph") ? e : nullptr;
}

std::vector<const ImplementationDef*> LibrarySet::implementationsOf(std::string_view nodedefName) const {
    auto it = implementationsByNodeDef_.find(nodedefName);
    return it == implementationsByNodeDef_.end() ? std::vector<const ImplementationDef*>{} : it->second;
}

std::vector<std::string> LibrarySet::matchingTargets(std::string_view target) const {
    std::vector<std::string> chain;
    std::string current(target);
    while (!current.empty() && std::find(chain.begin(), chain.end(), current) == chain.end()) {
        chain.push_back(current);
        auto it = targetInherit_.find(current);
        current = it == targetInherit_.end() ? std::string() : it->second;
    }
    return chain;
}

const ImplementationDef* LibrarySet::implementationFor(std::string_view nodedefName, std::string_view target) const {
    std::vector<const ImplementationDef*> impls = implementationsOf(nodedefName);
    if (impls.empty()) return nullptr;
    if (target.empty()) return impls.front();
    // A target-specific implementation (of the target or a base) beats a generic one, so that a
    // native genglsl function is preferred over a nodegraph that works everywhere.
    for (const std::string& t : matchingTargets(target))
        for (const ImplementationDef* impl : impls)
            if (!impl->target.empty() && targetListHas(impl->target, t)) return impl;
    for (const ImplementationDef* impl : impls)
        if (impl->target.empty()) return impl;
    return nullptr;
}

}  // namespace mxkit
