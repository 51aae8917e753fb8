#pragma once
// The DefinitionLookup the tools evaluate with: a document's own definitions first (as MaterialX, which
// imports libraries without replacing what the document defines), then the loaded libraries.

#include "mxkit/eval/definitions.h"
#include "mxkit/library/document_definitions.h"

namespace mxkit::eval {

class LibraryLookup : public DefinitionLookup {
public:
    LibraryLookup(const Document& document, const LibrarySet& libraries);

    const Element* nodedefFor(const Element& node, std::string& why) const override;
    const Element* findNodeDef(std::string_view name) const override;
    std::optional<Implementation> implementationFor(const Element& nodedef, std::string_view target) const override;
    const Element* findGeomPropDef(std::string_view name) const override;

private:
    DocumentDefinitions definitions_;
};

}  // namespace mxkit::eval
