// xml/unreadable: the file could not be read at all.
#include "mxkit/lint/rules/diagnostic_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    reportDiagnostics(context, findings, {"io/unreadable", "io/too-large"});
}

const RuleRegistration registration{{
    "xml/unreadable", Severity::Error,
    "The file cannot be read",
    "Reports a file that exists but cannot be read: permissions, a read error, or a size over the reader's "
    "limit (1 GiB). mxlint checks that every path it is given can be opened before linting (exit code 2), so "
    "this is seen for files that change while mxlint runs and for oversized files.",
    "Nothing in the file can be checked.",
    "",
    "Make the file readable, or split an oversized document.",
    check}};

}  // namespace
}  // namespace mxkit::lint
