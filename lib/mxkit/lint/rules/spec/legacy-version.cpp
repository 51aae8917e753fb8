// spec/legacy-version: a document written for a MaterialX older than 1.39.
#include "mxkit/lint/rules/diagnostic_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    reportDiagnostics(context, findings, {"spec/legacy-version"});  // what the upgrade had to keep as written
    if (context.upgradedFrom.empty() && !context.legacy) return;
    const Element& root = context.raw ? context.raw->root : context.document->root;
    const Attribute* version = root.findAttribute("version");
    if (!context.upgradedFrom.empty()) {
        findings.add(root, "the document is MaterialX " + context.upgradedFrom +
                               ": it is upgraded to 1.39 on reading, as MaterialX does, and checked as upgraded; "
                               "`mxlint --fix` rewrites it as 1.39",
                     version ? &version->location : nullptr);
        return;
    }
    findings.add(root, "the document is MaterialX " + std::string(root.attribute("version")) +
                           ", which MaterialX has no upgrade from (its upgrades start at 1.22, 1.23 ... 1.26 and "
                           "1.34 ... 1.38): its nodes, connections, types and values are not checked against the "
                           "1.39 definitions",
                 version ? &version->location : nullptr);
}

const RuleRegistration registration{{
    "spec/legacy-version", Severity::Warning,
    "The document is written for a MaterialX older than 1.39",
    "Reports a document whose version is older than 1.39. Like MaterialX, mxkit upgrades such a document "
    "when it reads it, one version step after the other (docs/upgrade.md): parameters become inputs, "
    "material elements become material nodes, swizzle and channels become extract, convert and combine "
    "nodes, renamed nodes and inputs take their 1.39 names. Every rule then checks the upgraded document, "
    "and findings point into the file as written. A version no upgrade starts from (before 1.22, or 1.27 to "
    "1.33) is not upgraded, and the rules that need the 1.39 definitions skip it.",
    "Every tool that reads the file has to upgrade it first, and a tool that does not reads it differently.",
    R"xml(<materialx version="1.38">)xml",
    "Run `mxlint --fix FILE` to rewrite the document as 1.39 (`--diff` shows the new text first).",
    check}};

}  // namespace
}  // namespace mxkit::lint
