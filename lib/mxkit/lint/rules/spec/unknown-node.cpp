// spec/unknown-node: a node whose category no nodedef defines.
#include "mxkit/lint/rules/spec/spec_nodes.h"

namespace mxkit::lint {
namespace {

using namespace spec;

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    forEachNode(*context.document, [&](const Element& node, const Element&) {
        if (!context.definitions->nodeDefsFor(node.category).empty()) return;
        // Inside a namespace, the category qualified by it is tried first (semantics/resolution.h).
        std::string_view ns = context.definitions->namespaceAt(node);
        if (!ns.empty() && node.category.find(':') == std::string::npos &&
            !context.definitions->nodeDefsFor(std::string(ns) + ":" + node.category).empty())
            return;
        findings.add(node, "no nodedef defines a node '" + node.category + "' (in the document or its libraries)");
    });
}

const RuleRegistration registration{{
    "spec/unknown-node", Severity::Error,
    "A node's category has no nodedef",
    "Reports a node instance whose category (element name) no nodedef of the document or of the loaded "
    "libraries defines. MaterialX's validator accepts such a node; mxlint does not, because no renderer can.",
    "No implementation can be found for the node, so every renderer drops it or fails; it is usually a "
    "misspelt node name, or a node of a library that is not loaded (add it with --library).",
    R"xml(<multiplyy name="m" type="float"/>)xml",
    "Correct the node's category, or load the library that defines it (--library DIR, or 'libraries' in "
    ".mxlint.json).",
    check}};

}  // namespace
}  // namespace mxkit::lint
