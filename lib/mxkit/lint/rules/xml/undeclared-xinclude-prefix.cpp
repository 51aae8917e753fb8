// xml/undeclared-xinclude-prefix: xi:include is used without declaring the xi namespace
#include "mxkit/lint/rules/diagnostic_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) { reportDiagnostics(context, findings, {"xml/undeclared-xinclude-prefix"}); }

const RuleRegistration registration{{
    "xml/undeclared-xinclude-prefix", Severity::Note,
    "xi:include is used without declaring the xi namespace",
    "Reports <xi:include> elements in a document whose root does not bind the xi prefix with xmlns:xi=\"http://www.w3.org/2001/XInclude\". MaterialX accepts it, and so does mxkit.",
    "Namespace-aware XML tools reject an undeclared prefix or do not see the include.",
    R"xml(<materialx version="1.39">
  <xi:include href="defs.mtlx"/>
</materialx>)xml",
    "Add xmlns:xi=\"http://www.w3.org/2001/XInclude\" to the <materialx> root.",
    check}};

}  // namespace
}  // namespace mxkit::lint
