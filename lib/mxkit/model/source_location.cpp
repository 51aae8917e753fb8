#include "mxkit/model/source_location.h"

namespace mxkit {

const std::string& SourceLocation::path() const {
    static const std::string empty;
    return file ? *file : empty;
}

std::string SourceLocation::str() const {
    std::string out = path();
    if (line == 0) return out;
    if (!out.empty()) out += ':';
    out += std::to_string(line);
    if (column != 0) {
        out += ':';
        out += std::to_string(column);
    }
    return out;
}

}  // namespace mxkit
