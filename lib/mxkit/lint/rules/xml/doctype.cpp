// xml/doctype: The file has a DOCTYPE declaration
#include "mxkit/lint/rules/diagnostic_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) { reportDiagnostics(context, findings, {"xml/doctype"}); }

const RuleRegistration registration{{
    "xml/doctype", Severity::Error,
    "The file has a DOCTYPE declaration",
    "Reports a <!DOCTYPE> declaration.",
    "MaterialX documents have no DTD; a DOCTYPE can define entities that expand without bound, and parsers disagree on it.",
    R"xml(<!DOCTYPE materialx [ <!ENTITY e "x"> ]>)xml",
    "Remove the DOCTYPE declaration.",
    check}};

}  // namespace
}  // namespace mxkit::lint
