// xinclude/cycle: XIncludes form a cycle
#include "mxkit/lint/rules/diagnostic_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) { reportDiagnostics(context, findings, {"xinclude/cycle", "xinclude/too-deep"}); }

const RuleRegistration registration{{
    "xinclude/cycle", Severity::Error,
    "XIncludes form a cycle",
    "Reports an include that leads back to a file already being included (a includes b includes a), or chains deeper than the loader's limit.",
    "A cyclic include cannot be expanded; MaterialX stops with an error.",
    R"xml(<!-- a.mtlx --> <xi:include href="b.mtlx"/>
<!-- b.mtlx --> <xi:include href="a.mtlx"/>)xml",
    "Remove one of the includes of the cycle; put shared definitions in a third file both include.",
    check}};

}  // namespace
}  // namespace mxkit::lint
