// spec/duplicate-name: siblings that share a name.
#include <map>

#include "mxkit/lint/context.h"

namespace mxkit::lint {
namespace {

void checkChildren(const Element& parent, Findings& findings) {
    std::map<std::string_view, const Element*> seen;
    for (const Element& child : parent.children) {
        if (!child.isElement()) continue;
        checkChildren(child, findings);
        std::string_view name = child.name();
        if (name.empty()) continue;
        auto [it, inserted] = seen.emplace(name, &child);
        if (inserted) continue;
        findings.add(child, "another element in the same scope is already named '" + std::string(name) + "'", nullptr,
                     {{"the first '" + std::string(name) + "' is here", it->second->location}});
    }
}

// The file as written: elements that reach it through XIncludes are checked by spec/duplicate-definition.
void check(const LintContext& context, Findings& findings) {
    if (context.raw) checkChildren(context.raw->root, findings);
}

const RuleRegistration registration{{
    "spec/duplicate-name", Severity::Error,
    "Sibling elements share a name",
    "Reports an element whose name is already used by an earlier sibling (child of the same parent).",
    "Names identify elements: MaterialX refuses to read a document with duplicate sibling names (\"Child name "
    "is not unique\"), and connections by name would be ambiguous.",
    R"xml(<nodegraph name="NG_a">
  <add name="n1" type="float"/>
  <multiply name="n1" type="float"/>
</nodegraph>)xml",
    "Rename one of the elements and update the connections that should reach it.",
    check}};

}  // namespace
}  // namespace mxkit::lint
