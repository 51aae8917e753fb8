// spec/missing-version: <materialx> without a version attribute.
#include "mxkit/lint/context.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    const Element& root = context.raw ? context.raw->root : context.document->root;
    if (!root.hasAttribute("version")) findings.add(root, "the <materialx> element has no version attribute");
}

const RuleRegistration registration{{
    "spec/missing-version", Severity::Warning,
    "The document does not say its MaterialX version",
    "Reports a <materialx> root element without a version attribute.",
    "Readers decide how to upgrade a document by its version; without one, each tool guesses, and a "
    "document written for 1.39 may be read with the rules of an older version.",
    R"xml(<materialx>)xml",
    "Add the version the document was written for: <materialx version=\"1.39\">.",
    check}};

}  // namespace
}  // namespace mxkit::lint
