// xml/empty: The file is empty
#include "mxkit/lint/rules/diagnostic_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) { reportDiagnostics(context, findings, {"xml/empty"}); }

const RuleRegistration registration{{
    "xml/empty", Severity::Error,
    "The file is empty",
    "Reports a .mtlx file with no content at all.",
    "An empty file is not a MaterialX document; it is usually a truncated write or a placeholder committed by mistake.",
    R"xml()xml",
    "Write the document, or delete the file.",
    check}};

}  // namespace
}  // namespace mxkit::lint
