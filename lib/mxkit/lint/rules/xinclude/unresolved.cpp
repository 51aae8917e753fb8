// xinclude/unresolved: An XInclude names no file that can be found
#include "mxkit/lint/rules/diagnostic_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) { reportDiagnostics(context, findings, {"xinclude/unresolved", "xinclude/missing-href"}); }

const RuleRegistration registration{{
    "xinclude/unresolved", Severity::Error,
    "An XInclude names no file that can be found",
    "Reports an <xi:include> whose href is missing, or names a file that is found neither beside the including document nor on the search path.",
    "Every definition the missing file would bring is missing too; the document fails to load in MaterialX.",
    R"xml(<xi:include href="nowhere.mtlx"/>)xml",
    "Correct the href, or add the folder holding the file with --path (or 'paths' in .mxlint.json).",
    check}};

}  // namespace
}  // namespace mxkit::lint
