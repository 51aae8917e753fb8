#pragma once
// textDocument/publishDiagnostics: the lint's findings for one document, each with the range of what it
// is about (the tag's name, the attribute with its value) in the editor's text.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mxkit/lint/context.h"
#include "mxkit/lsp/locations.h"

namespace mxkit::lsp {

// The protocol Diagnostic of a finding in the document `path` with text `lines`. A finding located in
// another file (a problem reading what the document includes) is shown at the document's start, its
// place named in the message and in the related information.
nlohmann::json diagnosticOf(const lint::Finding& finding, const std::string& path, const TextLines& lines,
                            const TextSource& texts);

// Whether a finding has a quick fix (code_actions.h): a rename, or a legacy document's upgrade.
bool fixable(const lint::Finding& finding);

}  // namespace mxkit::lsp
