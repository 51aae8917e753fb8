#pragma once
// What the naming/ rules share: the signature a definition's name is judged by (library/naming.h), the
// naming baseline (libraries/naming_exceptions.txt), and the check itself, one kind of definition per rule.

#include <fstream>
#include <set>
#include <string>

#include "mxkit/library/default_libraries.h"
#include "mxkit/library/naming.h"
#include "mxkit/lint/context.h"

namespace mxkit::lint::naming {

// The official names the convention does not fit, kept for compatibility: read once from the embedded
// libraries' naming_exceptions.txt (none when mxkit's libraries are not found).
inline const std::set<std::string>& exceptions() {
    static const std::set<std::string> names = [] {
        std::set<std::string> out;
        auto root = embeddedLibraryRoot();
        if (!root) return out;
        std::ifstream in(*root / "naming_exceptions.txt");
        std::string line;
        while (std::getline(in, line)) {
            line = line.substr(0, line.find('#'));
            line.erase(line.find_last_not_of(" \t\r") + 1);
            line.erase(0, line.find_first_not_of(" \t"));
            if (!line.empty()) out.insert(line);
        }
        return out;
    }();
    return names;
}

inline std::string unqualified(std::string_view name) {
    std::size_t colon = name.rfind(':');
    return std::string(colon == std::string_view::npos ? name : name.substr(colon + 1));
}

// The signature of a nodedef: its node, its outputs (inherited ones counted), its own inputs' types,
// target and version; whether it is its node's only definition.
inline DefinitionSignature signatureOf(const NodeDef& nodedef, const Definitions& definitions) {
    DefinitionSignature s;
    s.node = unqualified(nodedef.node);
    for (const PortDef& out : definitions.allOutputs(nodedef)) s.outputTypes.push_back(out.type);
    for (const PortDef& in : nodedef.inputs)
        if (in.element && in.element->category == "input") s.inputTypes.push_back(in.type);
    s.target = nodedef.target;
    s.version = nodedef.version;
    s.onlyDefinition = definitions.nodeDefsFor(nodedef.node).size() == 1;
    return s;
}

// The nodedef's name if it is acceptable (conventional or baselined), else the conventional one it is to get.
// `signature` is signatureOf(nodedef, ...).
inline std::string acceptedNodeDefName(const NodeDef& nodedef, const DefinitionSignature& signature) {
    std::string name = unqualified(nodedef.name);
    if (exceptions().count(name) || followsNamingConvention(DefinitionKind::NodeDef, name, signature)) return name;
    return conventionalName(DefinitionKind::NodeDef, signature);
}

inline const char* categoryOf(DefinitionKind kind) {
    switch (kind) {
        case DefinitionKind::NodeDef: return "nodedef";
        case DefinitionKind::Implementation: return "implementation";
        case DefinitionKind::NodeGraph: return "nodegraph";
    }
    return "";
}

// Reports the top-level definitions of one kind in the linted file whose names break the convention, with
// the conventional name as the fix.
inline void checkNames(const LintContext& context, Findings& findings, DefinitionKind kind) {
    const Definitions& definitions = *context.definitions;
    std::string prefix(definitionPrefix(kind));
    for (const Element* e : context.raw->root.childElements(categoryOf(kind))) {
        std::string name(e->name());
        if (name.empty() || exceptions().count(name)) continue;
        const NodeDef* nodedef = nullptr;
        DefinitionSignature signature;
        std::string mirror;  // the name after the nodedef's, for an implementation or nodegraph
        if (kind == DefinitionKind::NodeDef) {
            nodedef = definitions.nodeDef(name);
            if (!nodedef && !std::string(context.raw->root.attribute("namespace")).empty())
                nodedef = definitions.nodeDef(std::string(context.raw->root.attribute("namespace")) + ":" + name);
            if (!nodedef) continue;
            signature = signatureOf(*nodedef, definitions);
        } else {
            // Only definitions of a nodedef are named after one; a compound nodegraph may be named anything.
            std::string_view of = e->attribute("nodedef");
            if (of.empty()) continue;
            nodedef = definitions.nodeDef(of);
            if (!nodedef) continue;  // coverage/orphan-implementation
            signature = signatureOf(*nodedef, definitions);
            // (Before the target is replaced: the nodedef's own signature.)
            std::string ndName = acceptedNodeDefName(*nodedef, signature);
            signature.target = std::string(e->attribute("target"));
            // Named after its nodedef: ND_ replaced by IM_/NG_, optionally followed by the target; that
            // holds only while the nodedef's own name is acceptable, so that fixing a nodedef's name fixes
            // the names mirroring it in the same pass.
            if (ndName.compare(0, 3, "ND_") == 0) {
                mirror = prefix + ndName.substr(3);
                if (name == mirror || (!signature.target.empty() && name == mirror + "_" + signature.target)) continue;
                if (!signature.target.empty()) mirror += "_" + signature.target;
            }
        }
        if (followsNamingConvention(kind, name, signature)) continue;
        // For an implementation or nodegraph, the name that mirrors its nodedef's keeps the pair recognisable.
        std::string conventional = mirror.empty() ? conventionalName(kind, signature) : mirror;
        std::string types;
        for (const std::string& t : signature.outputTypes) types += (types.empty() ? "" : ", ") + t;
        const Attribute* at = e->findAttribute("name");
        findings.add(*e, std::string(categoryOf(kind)) + " '" + name + "' does not follow the naming convention for node '" +
                             signature.node + "' (output " + (types.empty() ? "none" : types) +
                             (signature.target.empty() ? "" : ", target " + signature.target) + "): it should be '" +
                             conventional + "'",
                     at ? &at->location : nullptr);
        if (conventional != name) findings.items().back().renameTo = conventional;
    }
}

}  // namespace mxkit::lint::naming
