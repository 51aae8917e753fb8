#pragma once
// Typed values parsed from the strings a document holds, with errors that say which component is wrong.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/model/types.h"

namespace mxkit {

struct Value {
    TypeKind kind = TypeKind::Float;
    std::string typeName;            // as written: "color3", or the custom type's name
    std::vector<float> floats;       // float, colorN, vectorN, matrices (row-major) and their arrays
    std::vector<int> integers;       // integer, boolean (0/1) and their arrays
    std::vector<std::string> strings;  // string, filename, geomname and their arrays
    std::vector<Value> members;      // struct members, in typedef order

    bool operator==(const Value& other) const;
    bool operator!=(const Value& other) const { return !(*this == other); }
};

struct ValueError {
    std::string message;  // "component 2 of color3 is 'banana', not a number"
    std::size_t offset = 0;  // byte offset in the value string where the problem starts
};

struct ValueResult {
    std::optional<Value> value;
    std::optional<ValueError> error;
    explicit operator bool() const { return value.has_value(); }
};

// Parses `text` as a value of the named type. Custom types are looked up in `types` (may be null, in which
// case any non-built-in type is an error). The components of vectors, colours, matrices and numeric arrays
// are separated by any run of commas and spaces, as MaterialX's reader takes them ("0.5 0.25" and
// "0.5, 0.25" are one value); a scalar is one component. An empty string is a valid value only for
// string-like, array and opaque types. Inside struct values, string members are trimmed and "\;", "\{", "\}", "\\" stand for the
// character itself, so that any string can be written without breaking the struct syntax. A struct whose
// members are all single numbers may also be written with commas ("{0.0,1.0}"), as the spec's example does.
ValueResult parseValue(std::string_view typeName, std::string_view text, const TypeTable* types = nullptr);

// Writes a value back in the document syntax: "0.5, 0.5, 0.5", "true", "{1; 0.2, 0.3}".
// Floats are written with the fewest digits that read back to the same float.
std::string formatValue(const Value& value);

// Splits a stringarray the way MaterialX does: commas separate, "\," and "\;" are literal, "\\" is one
// backslash, and whitespace around each item is dropped.
std::vector<std::string> splitStringArray(std::string_view text);

}  // namespace mxkit
