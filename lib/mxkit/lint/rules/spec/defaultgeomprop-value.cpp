// spec/defaultgeomprop-value: an input with both a value and a defaultgeomprop.
#include "mxkit/lint/context.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    forEachElement(context.document->root, [&](const Element& e, const std::vector<const Element*>&) {
        if (!e.is("input") || !e.hasAttribute("defaultgeomprop") || !e.hasAttribute("value")) return;
        findings.add(e, "input '" + std::string(e.name()) + "' has both a value and a defaultgeomprop ('" +
                            std::string(e.attribute("defaultgeomprop")) + "'): which one applies differs between tools",
                     &e.findAttribute("value")->location);
    });
}

const RuleRegistration registration{{
    "spec/defaultgeomprop-value", Severity::Warning,
    "An input has both a value and a defaultgeomprop",
    "Reports an input that has a value attribute and a defaultgeomprop attribute. MaterialX's validator "
    "accepts it.",
    "defaultgeomprop says which geometric stream feeds the input when it is not connected; a value says "
    "which constant does. With both, one of them is dead, and tools disagree on which.",
    R"xml(<input name="normal" type="vector3" value="0, 0, 1" defaultgeomprop="Nworld"/>)xml",
    "Remove the value (keep the geometric default) or the defaultgeomprop (keep the constant).",
    check}};

}  // namespace
}  // namespace mxkit::lint
