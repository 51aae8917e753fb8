#pragma once
// Writing the document model back as .mtlx text.

#include <filesystem>
#include <optional>
#include <string_view>
#include <string>

#include "mxkit/model/diagnostic.h"
#include "mxkit/model/document.h"

namespace mxkit {

struct WriteOptions {
    int indent = 2;  // spaces per level
};

// The document's text, or why it has none: an element with an empty category has no XML form (it would
// be written as malformed XML), so no text is made and `error` names the element.
struct DocumentText {
    std::string text;
    std::optional<Diagnostic> error;
};

// Attributes in their order, comments and text kept, '<', '>', '&' and '"' escaped.
DocumentText writeDocumentToString(const Document& document, const WriteOptions& options = {});

// Writes atomically: the text goes to a temporary file beside `path`, which is renamed over it only when
// complete, so a failure never leaves a partial or clobbered file. Returns an error diagnostic on failure
// (also when the document cannot be written as text, see DocumentText: then nothing is written).
std::optional<Diagnostic> writeDocumentToFile(const Document& document, const std::filesystem::path& path,
                                              const WriteOptions& options = {});

// The same atomic write for any text; used by every tool that writes a file.
std::optional<Diagnostic> writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace mxkit
