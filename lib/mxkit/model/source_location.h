#pragma once
// Where something the user can point at came from: every element, attribute and diagnostic carries one.

#include <cstdint>
#include <memory>
#include <string>

#include "mxkit/export.h"

namespace mxkit {

struct SourceLocation {
    // Shared by every location in one file, so that elements merged from XIncludes keep their own file.
    std::shared_ptr<const std::string> file;
    std::uint32_t line = 0;    // 1-based; 0 when unknown
    std::uint32_t column = 0;  // 1-based, in characters (UTF-8 code points); 0 when unknown

    bool known() const { return line != 0; }
    MXKIT_API const std::string& path() const;

    // "file:line:col", "file:line", "file" or "" depending on what is known.
    MXKIT_API std::string str() const;
};

}  // namespace mxkit
