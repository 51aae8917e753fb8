// coverage/function-missing: an implementation's function that its source does not contain.
#include "coverage_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    for (const Element* e : context.raw->root.childElements("implementation")) {
        const Attribute* function = e->findAttribute("function");
        if (!function || function->value.empty()) continue;
        std::optional<std::string> source = coverage::readSource(*e, context);
        if (!source || coverage::containsWord(*source, function->value)) continue;
        findings.add(*e, "implementation '" + std::string(e->name()) + "': function '" + function->value + "' is not in " +
                             std::string(e->attribute("file")),
                     &function->location);
    }
}

const RuleRegistration registration{{
    "coverage/function-missing", Severity::Warning,
    "An implementation's function is not in its source file",
    "Reports an <implementation> whose function attribute does not occur, as a whole word, in the text of its "
    "source file (file=, located as layout/source-missing does). Sources that cannot be found or read, and empty "
    "ones, are not checked: an empty file (such as the placeholders the MaterialX test corpus ships instead of "
    "its shader sources) says nothing about what the real source defines.",
    "The shader generator emits a call to a function that does not exist, and the generated shader fails to "
    "compile on the first material that uses the node.",
    R"xml(<implementation name="IM_foo_float_genglsl" nodedef="ND_foo_float" file="mx_foo.glsl" function="mx_fooo" target="genglsl"/>)xml",
    "Correct the function name, or add the function to the source.",
    check}};

}  // namespace
}  // namespace mxkit::lint
