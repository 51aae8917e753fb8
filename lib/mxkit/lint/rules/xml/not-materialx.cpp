// xml/not-materialx: The root element is not <materialx>
#include "mxkit/lint/rules/diagnostic_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) { reportDiagnostics(context, findings, {"xml/not-materialx"}); }

const RuleRegistration registration{{
    "xml/not-materialx", Severity::Error,
    "The root element is not <materialx>",
    "Reports a well-formed XML file whose root element is not <materialx>.",
    "A .mtlx file that is not a MaterialX document is almost always the wrong file in the wrong place.",
    R"xml(<html><body/></html>)xml",
    "Rename the file if it is not MaterialX, or give it a <materialx version=\"1.39\"> root.",
    check}};

}  // namespace
}  // namespace mxkit::lint
