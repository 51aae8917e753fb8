#pragma once
// textDocument/definition: where the name under the cursor is defined. A node's category or a nodedef=
// value goes to the nodedef element (in the document, its library or the embedded libraries); nodegraph=
// to the nodegraph; interfacename= to the interface input; an XInclude's href to the file.

#include <nlohmann/json.hpp>

#include "mxkit/lsp/document_view.h"

namespace mxkit::lsp {

// An array of Locations (empty when the position names nothing, or nothing defines it).
nlohmann::json definition(const DocumentView& view, const TextLines& lines, Position position, const TextSource& texts);

}  // namespace mxkit::lsp
