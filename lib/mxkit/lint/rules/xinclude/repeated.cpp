// xinclude/repeated: A file is included more than once
#include "mxkit/lint/rules/diagnostic_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) { reportDiagnostics(context, findings, {"xinclude/repeated"}); }

const RuleRegistration registration{{
    "xinclude/repeated", Severity::Note,
    "A file is included more than once",
    "Reports an include of a file that the document already included (directly or through another include); the second include is skipped.",
    "The repeated include has no effect, and usually hides a misunderstanding of which file brings which definitions.",
    R"xml(<xi:include href="defs.mtlx"/>
<xi:include href="defs.mtlx"/>)xml",
    "Remove the repeated include.",
    check}};

}  // namespace
}  // namespace mxkit::lint
