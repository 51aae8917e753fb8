// coverage/orphan-implementation: an implementation whose nodedef does not exist.
#include "coverage_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;
    // A nodegraph with a missing nodedef is spec/nodegraph-outputs' finding already.
    for (const Element* e : context.raw->root.childElements("implementation")) {
        const Attribute* of = e->findAttribute("nodedef");
        if (!of || of->value.empty()) continue;
        if (context.definitions->nodeDef(of->value) || context.definitions->nodeDef(coverage::qualified(context, of->value))) continue;
        findings.add(*e, e->category + " '" + std::string(e->name()) + "' implements nodedef '" + of->value + "', which does not exist",
                     &of->location);
    }
}

const RuleRegistration registration{{
    "coverage/orphan-implementation", Severity::Warning,
    "An implementation points at a nodedef that does not exist",
    "Reports an <implementation> whose nodedef attribute names no nodedef of the document, its library or the "
    "libraries it is checked against. A <nodegraph> whose nodedef does not exist is reported by "
    "spec/nodegraph-outputs, not here.",
    "Nothing can ever select it: the nodedef was renamed or removed and the implementation was left behind, or "
    "the name has a typo and the nodedef it was meant for has no implementation.",
    R"xml(<implementation name="IM_foo_float_genglsl" nodedef="ND_fooo_float" target="genglsl"/>)xml",
    "Point it at the right nodedef, or delete it.",
    check}};

}  // namespace
}  // namespace mxkit::lint
