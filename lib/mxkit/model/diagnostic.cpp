#include "mxkit/model/diagnostic.h"

namespace mxkit {

const char* severityName(Severity severity) {
    switch (severity) {
        case Severity::Note: return "note";
        case Severity::Warning: return "warning";
        case Severity::Error: return "error";
    }
    return "error";
}

bool hasErrors(const Diagnostics& diagnostics) {
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Severity::Error) return true;
    return false;
}

std::string formatDiagnostic(const Diagnostic& diagnostic) {
    std::string out = diagnostic.location.str();
    if (!out.empty()) out += ": ";
    out += severityName(diagnostic.severity);
    out += ": ";
    out += diagnostic.message;
    if (!diagnostic.code.empty()) {
        out += " [";
        out += diagnostic.code;
        out += ']';
    }
    for (const Diagnostic::Related& r : diagnostic.related) {
        out += "\n  ";
        std::string where = r.location.str();
        if (!where.empty()) {
            out += where;
            out += ": ";
        }
        out += "note: ";
        out += r.message;
    }
    return out;
}

}  // namespace mxkit
