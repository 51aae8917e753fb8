// xml/raw-lt-in-attribute: An attribute value holds a raw '<'
#include "mxkit/lint/rules/diagnostic_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) { reportDiagnostics(context, findings, {"xml/raw-lt-in-attribute"}); }

const RuleRegistration registration{{
    "xml/raw-lt-in-attribute", Severity::Note,
    "An attribute value holds a raw '<'",
    "Reports a '<' written as such inside an attribute value. MaterialX's own reader accepts it, and so does mxkit.",
    "Strict XML parsers (xmllint, most editors' validators, Python's ElementTree) reject the file, so other tools in the pipeline fail on it.",
    R"xml(<input name="op" type="string" value="a<b"/>)xml",
    "Write the character as &lt; in the attribute value.",
    check}};

}  // namespace
}  // namespace mxkit::lint
