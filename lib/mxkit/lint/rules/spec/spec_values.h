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

// Whether commaSeparated would put a comma where there is none: whitespace between two characters that are
// not commas. When it would not, the value with commas parses exactly as the value does (components are
// trimmed either way), so there is no space-separated value to report.
inline bool needsCommas(std::string_view text) {
    bool pendingSpace = false;
    char last = 0;  // the last character that is not whitespace
    for (char c : text) {
        if (c == ' ' || c == '\t') {
            pendingSpace = last != 0;
            continue;
        }
        if (pendingSpace && c != ',' && last != ',') return true;
        pendingSpace = false;
        last = c;
    }
    return false;
}

}  // namespace mxkit::lint::spec
