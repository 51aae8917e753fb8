#pragma once
// textDocument/hover: what the name under the cursor means. On a node's category or a nodedef= value,
// the nodedef's signature (inputs with their types and defaults, outputs) and its doc attribute; on a
// nodegraph=, the graph's interface; on an interfacename=, the interface input; on an XInclude's href,
// the file it names.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "mxkit/lsp/document_view.h"

namespace mxkit::lsp {

// The Hover result (markdown contents and the name's range), or nothing when the position names nothing.
std::optional<nlohmann::json> hover(const DocumentView& view, const TextLines& lines, Position position);

// The signature of a nodedef as hover shows it, a fenced block followed by its doc attribute and where it
// is defined.
std::string nodeDefSignature(const DocumentView& view, const NodeDef& nodedef);

}  // namespace mxkit::lsp
