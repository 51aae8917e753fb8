// spec/inheritance-cycle: nodedefs or typedefs that inherit from themselves, directly or not.
#include <set>

#include "mxkit/lint/context.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    const Definitions& definitions = *context.definitions;
    for (const Element& e : context.document->root.children) {
        if (!e.isElement() || (!e.is("nodedef") && !e.is("typedef")) || !e.hasAttribute("inherit")) continue;
        std::string chain(e.name());
        std::set<std::string_view> seen{e.name()};
        const Element* at = &e;
        while (at && at->hasAttribute("inherit")) {
            std::string_view base = at->attribute("inherit");
            chain += " -> " + std::string(base);
            if (base == e.name()) {
                findings.add(e, "'" + std::string(e.name()) + "' inherits from itself: " + chain,
                             &e.findAttribute("inherit")->location);
                break;
            }
            if (!seen.insert(base).second) break;  // a cycle further up, reported at its own elements
            at = definitions.element(base);
            if (at && at->category != e.category) break;  // spec/invalid-inheritance
        }
    }
}

const RuleRegistration registration{{
    "spec/inheritance-cycle", Severity::Error,
    "A nodedef or typedef inherits from itself",
    "Reports a nodedef or typedef whose inherit chain leads back to itself (A inherits B inherits A), in "
    "the document or through the libraries' definitions.",
    "Inherited inputs and members cannot be collected from a cycle; MaterialX rejects it (\"Cycle in element "
    "inheritance chain\") and tools that follow the chain naively never stop.",
    R"xml(<nodedef name="ND_a" node="a" inherit="ND_b"><output name="out" type="float"/></nodedef>
<nodedef name="ND_b" node="a" inherit="ND_a"><output name="out" type="float"/></nodedef>)xml",
    "Remove the inherit attribute that closes the cycle.",
    check}};

}  // namespace
}  // namespace mxkit::lint
