#pragma once
// What the compiler needs to know of node definitions: which nodedef a node instance uses, and how that
// nodedef is implemented for a target. library_lookup.h answers these for the loaded libraries together
// with the document's own definitions (through semantics/resolution.h); tests can answer them directly.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/model/diagnostic.h"
#include "mxkit/model/element.h"
#include "mxkit/model/types.h"

namespace mxkit::eval {

struct Implementation {
    const Element* nodegraph = nullptr;  // a nodegraph implementing the nodedef, or
    std::string function;                // the function of a native <implementation>
    const Element* element = nullptr;    // the <implementation> element, for messages
    // The nodedef the <implementation> was declared for, as the set holding it defines it; null when not
    // known. A native kernel takes that nodedef's ports, so a document redefining the nodedef under the same
    // name with other ports cannot use the kernel (the compiler refuses it: eval/kernel-interface).
    const Element* declaredFor = nullptr;
};

struct NodeDefPorts {
    std::vector<const Element*> inputs, tokens, outputs;
};

class DefinitionLookup {
public:
    virtual ~DefinitionLookup() = default;
    // The nodedef a node instance uses (by its nodedef attribute, else by category, type and input types).
    // Null when there is none; `why` then says what was looked for.
    virtual const Element* nodedefFor(const Element& node, std::string& why) const = 0;
    // The same for a node in whose graph the namespace `ns` is in force (semantics/inheritance.h): names
    // qualified by it are tried first (semantics/resolution.h). This default ignores the namespace.
    virtual const Element* nodedefIn(const Element& node, std::string_view ns, std::string& why) const {
        (void)ns;
        return nodedefFor(node, why);
    }
    virtual const Element* findNodeDef(std::string_view name) const = 0;
    // The <input>s, <token>s and <output>s of `nodedef` with those it inherits, its own replacing a base's
    // of the same name (DocumentDefinitions::allInputs and allOutputs, as lint takes them). This default
    // knows no inheritance.
    virtual NodeDefPorts portsOf(const Element& nodedef) const {
        return {nodedef.childElements("input"), nodedef.childElements("token"), nodedef.childElements("output")};
    }
    std::vector<const Element*> inputsOf(const Element& nodedef) const { return portsOf(nodedef).inputs; }
    // How `nodedef` is implemented for `target` (following nodedef and target inheritance); nothing when
    // it is not.
    virtual std::optional<Implementation> implementationFor(const Element& nodedef, std::string_view target) const = 0;
    // The namespace in force at a top-level element (a nodegraph whose nodes are compiled): its own, else
    // its file root's. This default knows the element's own only.
    virtual std::string_view namespaceOf(const Element& topLevel) const { return topLevel.attribute("namespace"); }
    // The custom types (<typedef>s) the document and its libraries declare, or null when none are known:
    // the members of a struct type, with their defaults.
    virtual const TypeTable* types() const { return nullptr; }
    // A <geompropdef> by name (custom geometric properties), or null.
    virtual const Element* findGeomPropDef(std::string_view name) const { (void)name; return nullptr; }
};

}  // namespace mxkit::eval
