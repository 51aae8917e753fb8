#pragma once
// The DefinitionLookup the tools evaluate with: the DefinitionLookup face of semantics/resolution.h (a
// document's own definitions first, then the loaded libraries).

#include "mxkit/eval/definitions.h"
#include "mxkit/semantics/resolution.h"

namespace mxkit::eval {

class LibraryLookup : public DefinitionLookup {
public:
    LibraryLookup(const Document& document, const LibrarySet& libraries);

    const Element* nodedefFor(const Element& node, std::string& why) const override;
    const Element* nodedefIn(const Element& node, std::string_view ns, std::string& why) const override;
    const Element* findNodeDef(std::string_view name) const override;
    NodeDefPorts portsOf(const Element& nodedef) const override;
    std::optional<Implementation> implementationFor(const Element& nodedef, std::string_view target) const override;
    const Element* findGeomPropDef(std::string_view name) const override;
    std::string_view namespaceOf(const Element& topLevel) const override;
    const TypeTable* types() const override { return &types_; }
    // The index the lookup answers from, for callers that need more of it (which set a nodedef is in).
    const DocumentDefinitions& definitions() const { return definitions_; }

private:
    DocumentDefinitions definitions_;
    std::string documentNamespace_;  // the document root's
    TypeTable types_;                // the document's typedefs in front of the libraries'
};

}  // namespace mxkit::eval
