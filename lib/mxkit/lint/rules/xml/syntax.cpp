// xml/syntax: The file is not well-formed XML
#include "mxkit/lint/rules/diagnostic_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) { reportDiagnostics(context, findings, {"xml/syntax", "xml/no-root", "xml/too-deep"}); }

const RuleRegistration registration{{
    "xml/syntax", Severity::Error,
    "The file is not well-formed XML",
    "Reports XML that cannot be parsed: mismatched or unclosed tags, bad attribute syntax, a missing root element, elements nested deeper than the reader's limit. The position is where the parser stopped.",
    "No MaterialX tool can read a malformed file; everything else in it goes unchecked.",
    R"xml(<nodedef name="ND_foo" node="foo">
  <output name="out" type="float">
</nodedef>)xml",
    "Correct the XML at the position given (here: close <output/>).",
    check}};

}  // namespace
}  // namespace mxkit::lint
