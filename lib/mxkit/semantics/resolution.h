#pragma once
// Which nodedef a node resolves to, how that nodedef is implemented for a target, and which shader nodes a
// material uses: the one answer lint, eval, flatten and bake all take (docs/semantics.md).
//
// A document's own definitions come first, then the loaded libraries' — MaterialX's order, since it imports
// libraries without replacing what a document defines.

#include <string>
#include <string_view>
#include <vector>

#include "mxkit/library/library.h"

namespace mxkit {

// The nodedef of a node instance, as MaterialX's Node::getNodeDef finds it: the nodedef= attribute when
// present (the document's own, else the libraries'); else the first nodedef of the category (the
// document's, then the libraries') whose output type, version and target fit and that declares every
// <input> the instance sets with the instance's type. The instance's <token>s are its own, for filename
// substitution, and play no part. A namespaced category ("ns:node") also matches a nodedef that carries
// namespace="ns" itself. `own` may be empty. `ns` is the namespace in force at the node (inheritance.h:
// activeNamespace): as MaterialX's Node::getNodeDef, a name qualified by it is tried before the name as
// written, so a namespaced library's graph uses its own nodes and nodedefs unprefixed.
NodeDefResolution resolveNodeDef(const LibrarySet& own, const LibrarySet& libraries, const Element& node,
                                 std::string_view target = {}, std::string_view ns = {});

// A document's definitions in front of the libraries', for the tools that resolve its nodes.
class DocumentDefinitions {
public:
    // Indexes a copy of `document`'s definitions.
    DocumentDefinitions(const Document& document, const LibrarySet& libraries);
    // Indexes `document` in place: the caller keeps it alive and unchanged while this lives (the linter).
    struct Borrow {};
    DocumentDefinitions(const Document& document, const LibrarySet& libraries, Borrow);

    struct Found {
        const NodeDef* nodedef = nullptr;
        const LibrarySet* set = nullptr;  // the set that holds it: own() or libraries()
        explicit operator bool() const { return nodedef != nullptr; }
    };
    // The nodedef of a node instance (resolveNodeDef, `ns` the namespace in force at it); `why` says
    // what failed.
    Found nodedefFor(const Element& node, std::string& why, std::string_view ns = {}) const;
    NodeDefResolution resolve(const Element& node, std::string_view target = {}, std::string_view ns = {}) const {
        return resolveNodeDef(own_, *libraries_, node, target, ns);
    }
    Found nodeDef(std::string_view name) const;
    // The record of a nodedef element of the document or the libraries (LibrarySet::nodeDefOf): its name
    // is the qualified one, which a namespace (the element's own, or its file's root's) makes differ from
    // the name attribute.
    Found record(const Element& nodedef) const;
    // The inputs (and tokens), and the outputs, of a nodedef with the ones it inherits
    // (LibrarySet::allInputs), its own replacing a base's; a document's nodedef may inherit from a
    // library's (the document's set inherits from the libraries: LibrarySet::inheritFrom).
    std::vector<PortDef> allInputs(const NodeDef& nodedef) const;
    std::vector<PortDef> allOutputs(const NodeDef& nodedef) const;
    // The implementation of a nodedef for a target (LibrarySet::implementationFor), among the document's
    // own, then the libraries'.
    const ImplementationDef* implementationFor(std::string_view nodedefName, std::string_view target) const;
    // A top-level element by name, the document's own first.
    const Element* element(std::string_view name) const;

    const LibrarySet& own() const { return own_; }
    const LibrarySet& libraries() const { return *libraries_; }

private:
    const LibrarySet& setOf(const NodeDef& nodedef) const;  // own_ or the libraries, whichever holds it

    LibrarySet own_;
    const LibrarySet* libraries_;
};

// A shader node a material uses: the node and the graph holding it (the document root, or the nodegraph
// whose output the material's input connects to), with the material input that reaches it and the material
// node holding that input: the material asked about, or a material node of its implementation graph.
struct MaterialShader {
    const Element* input = nullptr;
    const Element* shader = nullptr;
    const Element* graph = nullptr;
    const Element* material = nullptr;       // the node holding `input`
    const Element* materialGraph = nullptr;  // the graph holding `material`
};
// The shader nodes of a material node (surfacematerial, volumematerial, ...), as MaterialX's
// getShaderNodes gives them: for each of its shader-typed inputs, in order, the node it is connected to
// (by nodename in the material's graph, or through a nodegraph's output to the node behind it), each node
// once. `root` is the document root; `graph` the graph holding the material (the root when null). An input
// that names nothing is left out here (spec/invalid-connection reports it); `unresolved` receives it when
// given. A material node whose inputs reach no shader (it may have none, or only data inputs), of a nodedef
// implemented by a nodegraph (a material of the document's own definition), has the shaders of the material
// nodes upstream of that graph's material outputs, when `definitions` are given to find the graph, as
// getShaderNodes falls back when it found no shader node.
std::vector<MaterialShader> materialShaders(const Element& material, const Element& root,
                                            std::vector<const Element*>* unresolved = nullptr,
                                            const DocumentDefinitions* definitions = nullptr,
                                            const Element* graph = nullptr);
// Whether a type is a shader type (surfaceshader, volumeshader, displacementshader, lightshader, ...).
bool isShaderType(std::string_view type);

}  // namespace mxkit
