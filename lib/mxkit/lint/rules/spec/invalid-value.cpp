// spec/invalid-value: a value that does not parse as its element's type.
#include "mxkit/lint/context.h"
#include "mxkit/model/value.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    const Definitions& definitions = *context.definitions;
    forEachElement(context.document->root, [&](const Element& e, const std::vector<const Element*>&) {
        const Attribute* value = e.findAttribute("value");
        if (!value) return;
        std::string_view type = e.type();
        if (type.empty() || !definitions.knownType(type)) return;  // spec/unknown-type
        const TypeDef* custom = definitions.types().find(type);
        if (type == "multioutput" || type == "none" || (custom && custom->members.empty() && !builtinType(type))) return;
        ValueResult parsed = parseValue(type, value->value, &definitions.types());
        if (parsed) return;
        findings.add(e, "the value '" + value->value + "' is not a valid " + std::string(type) +
                            (parsed.error ? ": " + parsed.error->message : std::string()),
                     &value->location);
    });
}

const RuleRegistration registration{{
    "spec/invalid-value", Severity::Error,
    "A value does not parse as its type",
    "Reports a value attribute that is not valid for the element's type: the wrong number of components, a "
    "component that is not a number, a boolean other than true/false, a struct value that does not match its "
    "typedef's members. Custom types are taken from the document's and the libraries' typedefs.",
    "MaterialX rejects it in Document::validate (\"Invalid value\"), and each renderer reads a malformed value "
    "differently, or not at all.",
    R"xml(<input name="base_color" type="color3" value="0.8, 0.8"/>)xml",
    "Write the value in the type's syntax: three comma-separated numbers for color3, \"true\"/\"false\" for "
    "boolean, \"{m1; m2}\" for a struct.",
    check}};

}  // namespace
}  // namespace mxkit::lint
