#pragma once
// The errors the public API's own calls (lib/mxkit/*.cpp) give; internal, as no public header includes it.

#include <string>
#include <utility>

#include "mxkit/model/diagnostic.h"

namespace mxkit {

inline Diagnostic apiError(std::string code, std::string message, SourceLocation where = {}) {
    return Diagnostic{Severity::Error, std::move(code), std::move(message), std::move(where), {}};
}

}  // namespace mxkit
