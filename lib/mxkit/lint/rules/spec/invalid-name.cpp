// spec/invalid-name: an element name with characters MaterialX does not allow.
#include <cctype>

#include "mxkit/lint/context.h"

namespace mxkit::lint {
namespace {

bool validPart(std::string_view part) {
    if (part.empty() || std::isdigit(static_cast<unsigned char>(part[0]))) return false;
    for (char c : part)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    return true;
}

// Letters, digits and '_', not starting with a digit; "ns:name" (one namespace prefix) is allowed too,
// since MaterialX names elements of a namespaced library that way.
bool validName(std::string_view name) {
    std::size_t colon = name.find(':');
    if (colon == std::string_view::npos) return validPart(name);
    return validPart(name.substr(0, colon)) && validPart(name.substr(colon + 1));
}

void check(const LintContext& context, Findings& findings) {
    forEachElement(context.document->root, [&](const Element& e, const std::vector<const Element*>&) {
        const Attribute* name = e.findAttribute("name");
        if (!name || name->value.empty() || validName(name->value)) return;
        findings.add(e, "the name '" + name->value + "' is not a valid MaterialX name (letters, digits and '_', "
                        "not starting with a digit)", &name->location);
    });
}

const RuleRegistration registration{{
    "spec/invalid-name", Severity::Error,
    "An element name has characters MaterialX does not allow",
    "Reports a name attribute that is not made of ASCII letters, digits and underscores, or that starts with a "
    "digit. A single namespace prefix (\"ns:name\") is accepted.",
    "MaterialX rejects such documents in Document::validate (\"Invalid element name\"), and names are used as "
    "identifiers in generated shader code, where other characters cannot appear.",
    R"xml(<nodegraph name="my graph">)xml",
    "Rename the element, e.g. to my_graph, and update every nodename, nodegraph and output that refers to it.",
    check}};

}  // namespace
}  // namespace mxkit::lint
