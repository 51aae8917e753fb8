// spec/value-separator: vector components separated by spaces instead of commas.
#include "mxkit/lint/context.h"
#include "mxkit/model/value.h"

namespace mxkit::lint {
namespace {

// The value with runs of whitespace between components turned into commas ("0.5 0.5" -> "0.5,0.5"), as
// MaterialX's reader splits vector values on both.
std::string commaSeparated(std::string_view text) {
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
bool needsCommas(std::string_view text) {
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

void check(const LintContext& context, Findings& findings) {
    const Definitions& definitions = *context.definitions;
    forEachElement(context.document->root, [&](const Element& e, const std::vector<const Element*>&) {
        const Attribute* value = e.findAttribute("value");
        std::string_view type = e.type();
        std::optional<TypeKind> kind = builtinType(type);
        if (!value || !kind || isStringLike(*kind) || *kind == TypeKind::StringArray || *kind == TypeKind::GeomnameArray) return;
        // Only whitespace between components can be a missing comma. A value that does not
        // parse is spec/invalid-value's, commas or not.
        if (!needsCommas(value->value) || !parseValue(type, value->value, &definitions.types())) return;
        std::string commas = commaSeparated(value->value);
        findings.add(e, "the components of '" + value->value + "' are separated by spaces; write '" + commas + "'",
                     &value->location);
    });
}

const RuleRegistration registration{{
    "spec/value-separator", Severity::Warning,
    "Value components are separated by spaces instead of commas",
    "Reports a value of a vector, colour, matrix or numeric array type whose components are separated by "
    "whitespace (\"0.5 0.5 0.5\") where the specification separates them with commas. MaterialX's own reader "
    "splits components at commas and spaces alike, and so do mxkit's tools, so the value means what it seems "
    "to and MaterialX's validator does not report it.",
    "The specification's syntax is comma-separated; readers that follow it rather than MaterialX's code read "
    "the space-separated value as malformed.",
    R"xml(<input name="base_color" type="color3" value="0.8 0.8 0.8"/>)xml",
    "Separate the components with commas: value=\"0.8, 0.8, 0.8\".",
    check}};

}  // namespace
}  // namespace mxkit::lint
