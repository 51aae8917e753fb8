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

// Attributes in their order, comments and text kept, '<', '>', '&' and '"' escaped.
std::string writeDocumentToString(const Document& document, const WriteOptions& options = {});

// Writes atomically: the text goes to a temporary file beside `path`, which is renamed over it only when
// complete, so a failure never leaves a partial or clobbered file. Returns an error diagnostic on failure.
std::optional<Diagnostic> writeDocumentToFile(const Document& document, const std::filesystem::path& path,
                                              const WriteOptions& options = {});

// The same atomic write for any text; used by every tool that writes a file.
std::optional<Diagnostic> writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace mxkit
