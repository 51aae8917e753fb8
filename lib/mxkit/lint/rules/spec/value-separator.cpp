// spec/value-separator: vector components separated by spaces instead of commas.
#include "mxkit/lint/context.h"
#include "mxkit/lint/rules/spec/spec_values.h"
#include "mxkit/model/value.h"

namespace mxkit::lint {
namespace {

using spec::commaSeparated;

void check(const LintContext& context, Findings& findings) {
    const Definitions& definitions = *context.definitions;
    forEachElement(context.document->root, [&](const Element& e, const std::vector<const Element*>&) {
        const Attribute* value = e.findAttribute("value");
        std::string_view type = e.type();
        std::optional<TypeKind> kind = builtinType(type);
        if (!value || !kind || isStringLike(*kind) || *kind == TypeKind::StringArray || *kind == TypeKind::GeomnameArray) return;
        // Only whitespace between components can be a missing comma (spec_values.h).
        if (!spec::needsCommas(value->value)) return;
        if (parseValue(type, value->value, &definitions.types())) return;
        std::string commas = commaSeparated(value->value);
        if (commas == value->value || !parseValue(type, commas, &definitions.types())) return;  // spec/invalid-value
        findings.add(e, "the components of '" + value->value + "' are separated by spaces; write '" + commas + "'",
                     &value->location);
    });
}

const RuleRegistration registration{{
    "spec/value-separator", Severity::Warning,
    "Value components are separated by spaces instead of commas",
    "Reports a value of a vector, colour, matrix or numeric array type whose components are separated by "
    "whitespace (\"0.5 0.5 0.5\") where the specification separates them with commas. MaterialX's own reader "
    "accepts both, so its validator does not report it.",
    "The specification's syntax is comma-separated; other readers (and mxkit's own value parser) read the "
    "space-separated value as malformed.",
    R"xml(<input name="base_color" type="color3" value="0.8 0.8 0.8"/>)xml",
    "Separate the components with commas: value=\"0.8, 0.8, 0.8\".",
    check}};

}  // namespace
}  // namespace mxkit::lint
