// spec/duplicate-name: siblings that share a name.
#include <array>
#include <unordered_map>

#include "mxkit/lint/context.h"

namespace mxkit::lint {
namespace {

void checkChildren(const Element& parent, Findings& findings) {
    // Most elements have a handful of named children (a node's inputs): an earlier one of the same name is
    // found by looking back over them, and a map (one allocation per name) is only for a large scope, where
    // looking back would be quadratic.
    constexpr std::size_t kLookBack = 16;
    std::array<std::pair<std::string_view, const Element*>, kLookBack> named;
    std::size_t count = 0;
    std::unordered_map<std::string_view, const Element*> byName;
    for (const Element& child : parent.children) {
        if (!child.isElement()) continue;
        if (!child.children.empty()) checkChildren(child, findings);
        std::string_view name = child.name();
        if (name.empty()) continue;
        const Element* first = nullptr;
        if (count < kLookBack) {
            for (std::size_t i = 0; i < count && !first; ++i)
                if (named[i].first == name) first = named[i].second;
            if (!first) {
                named[count++] = {name, &child};
                if (count == kLookBack) byName.insert(named.begin(), named.end());
            }
        } else {
            auto [it, inserted] = byName.emplace(name, &child);
            if (!inserted) first = it->second;
        }
        if (!first) continue;
        findings.add(child, "another element in the same scope is already named '" + std::string(name) + "'", nullptr,
                     {{"the first '" + std::string(name) + "' is here", first->location}});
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
