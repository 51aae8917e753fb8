// spec/unknown-type: a type attribute naming no built-in type and no typedef.
#include "mxkit/lint/context.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    const Definitions& definitions = *context.definitions;
    forEachElement(context.document->root, [&](const Element& e, const std::vector<const Element*>&) {
        const Attribute* type = e.findAttribute("type");
        if (!type || type->value.empty() || definitions.knownType(type->value)) return;
        findings.add(e, "unknown type '" + type->value + "': no built-in type and no typedef of that name", &type->location);
    });
}

const RuleRegistration registration{{
    "spec/unknown-type", Severity::Error,
    "A type names no built-in type and no typedef",
    "Reports a type attribute whose value is neither a MaterialX built-in type (float, color3, vector2, "
    "string, filename, ...) nor a typedef of the document or the libraries, nor \"multioutput\".",
    "Nothing can be connected to or from a port of an unknown type, no nodedef matches a node of one, and "
    "its values cannot be read; it is usually a misspelling (colour3, vec3).",
    R"xml(<input name="tint" type="colour3" value="1, 1, 1"/>)xml",
    "Correct the type name, or declare the type with a <typedef> in the document or a library.",
    check}};

}  // namespace
}  // namespace mxkit::lint
