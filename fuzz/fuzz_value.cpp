// Fuzz target: type + string -> value (parseValue), and formatValue's text parses back to a value that
// formats the same (text is compared, so NaN and -0 are judged by what is written).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "mxkit/model/value.h"

namespace {
// Every built-in type, and one name that is none.
const char* const kTypes[] = {"float", "integer", "boolean", "string", "filename", "geomname", "color3",
                              "color4", "vector2", "vector3", "vector4", "matrix33", "matrix44",
                              "floatarray", "integerarray", "booleanarray", "stringarray", "color3array",
                              "color4array", "vector2array", "vector3array", "vector4array", "geomnamearray",
                              "BSDF", "surfaceshader", "material", "displacementshader", "mystruct"};
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const char* type = kTypes[data[0] % (sizeof(kTypes) / sizeof(kTypes[0]))];
    std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
    mxkit::ValueResult parsed = mxkit::parseValue(type, text);
    if (!parsed) {
        if (!parsed.error || parsed.error->offset > text.size()) {
            std::fprintf(stderr, "a failed parse without an error in range\n");
            std::abort();
        }
        return 0;
    }
    std::string formatted = mxkit::formatValue(*parsed.value);
    mxkit::ValueResult again = mxkit::parseValue(type, formatted);
    if (!again || mxkit::formatValue(*again.value) != formatted) {
        std::fprintf(stderr, "%s '%.*s' formats as '%s', which does not read back the same\n", type,
                     int(text.size()), text.data(), formatted.c_str());
        std::abort();
    }
    mxkit::splitStringArray(text);
    return 0;
}
