#pragma once
// Errors and findings are returned as values, never thrown across layers.

#include <string>
#include <vector>

#include "mxkit/export.h"
#include "mxkit/model/source_location.h"

namespace mxkit {

enum class Severity { Note, Warning, Error };

MXKIT_API const char* severityName(Severity severity);

struct Diagnostic {
    Severity severity = Severity::Error;
    // Stable identifier of what went wrong, e.g. "xml/syntax" or "xinclude/cycle"; lint rules reuse these ids.
    std::string code;
    std::string message;
    SourceLocation location;
    // Secondary places that explain the first one (the include chain of a cycle, the first definition of a
    // duplicate), each with its own message.
    struct Related {
        std::string message;
        SourceLocation location;
    };
    std::vector<Related> related;
};

using Diagnostics = std::vector<Diagnostic>;

MXKIT_API bool hasErrors(const Diagnostics& diagnostics);

// "file:line:col: severity: message [code]", the format every tool prints.
MXKIT_API std::string formatDiagnostic(const Diagnostic& diagnostic);

}  // namespace mxkit
