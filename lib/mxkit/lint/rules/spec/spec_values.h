#pragma once
// What spec/invalid-value and spec/value-separator share.

#include <string>
#include <string_view>

namespace mxkit::lint::spec {

// The value with runs of whitespace between components turned into commas ("0.5 0.5" -> "0.5,0.5"), as
// MaterialX's reader splits vector values on both.
inline std::string commaSeparated(std::string_view text) {
    std::string out;
    bool pendingSpace = false;
    for (char c : text) {
        if (c == ' ' || c == '\t') {
            pendingSpace = !out.empty();
            continue;
        }
        if (pendingSpace && c != ',' && out.back() != ',') out += ',';
        pendingSpace = false;
        out += c;
    }
    return out;
}

}  // namespace mxkit::lint::spec
