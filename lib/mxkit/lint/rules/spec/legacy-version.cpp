// spec/legacy-version: a document older than MaterialX 1.39, checked only in part.
#include "mxkit/lint/context.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    if (!context.legacy) return;
    const Element& root = context.raw ? context.raw->root : context.document->root;
    findings.add(root, "the document is MaterialX " + std::string(root.attribute("version")) +
                           ": MaterialX upgrades it to 1.39 on reading, and mxlint checks its nodes, connections, types "
                           "and values against the 1.39 definitions only once it is written as 1.39",
                 &root.findAttribute("version")->location);
}

const RuleRegistration registration{{
    "spec/legacy-version", Severity::Note,
    "The document is older than MaterialX 1.39 and is checked only in part",
    "Reports a document whose version is older than 1.39. MaterialX upgrades such documents when it reads "
    "them (nodes, inputs and colour spaces were renamed between versions); mxkit does not, so the rules that "
    "check a document against the 1.39 definitions (unknown nodes and inputs, node signatures, connections, "
    "types, units, colour spaces, enums, defaultgeomprop) skip it. Names, duplicate names, values and "
    "definitions are still checked.",
    "Part of the document goes unchecked, and tools that do not upgrade documents read it differently.",
    R"xml(<materialx version="1.38">)xml",
    "Upgrade the document to 1.39 (MaterialX's Document::upgradeVersion, or re-save it with a 1.39 tool) and "
    "set version=\"1.39\".",
    check}};

}  // namespace
}  // namespace mxkit::lint
