// xml/encoding: The file is not UTF-8 text
#include "mxkit/lint/rules/diagnostic_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) { reportDiagnostics(context, findings, {"xml/encoding"}); }

const RuleRegistration registration{{
    "xml/encoding", Severity::Error,
    "The file is not UTF-8 text",
    "Reports bytes that are not valid UTF-8, or an XML declaration naming an encoding other than UTF-8.",
    "MaterialX documents are UTF-8; other encodings are read differently by different tools, or not at all.",
    R"xml(<?xml version="1.0" encoding="ISO-8859-1"?>)xml",
    "Save the file as UTF-8 and declare encoding=\"UTF-8\" or nothing.",
    check}};

}  // namespace
}  // namespace mxkit::lint
