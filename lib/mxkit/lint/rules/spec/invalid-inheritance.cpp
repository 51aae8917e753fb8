// spec/invalid-inheritance: inherit naming nothing, or an element of another category.
#include "mxkit/lint/context.h"
#include "mxkit/model/wording.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    forEachElement(context.document->root, [&](const Element& e, const std::vector<const Element*>& ancestry) {
        const Attribute* inherit = e.findAttribute("inherit");
        if (!inherit || !ancestry.empty()) return;  // top-level elements inherit from top-level elements
        const Element* base = context.definitions->element(inherit->value);
        if (!base)
            findings.add(e, "'" + std::string(e.name()) + "' inherits from '" + inherit->value + "', which does not exist",
                         &inherit->location);
        else if (base->category != e.category)
            findings.add(e, "'" + std::string(e.name()) + "' (" + withArticle(e.category) + ") inherits from '" + inherit->value +
                                "', " + withArticle(base->category), &inherit->location);
    });
}

const RuleRegistration registration{{
    "spec/invalid-inheritance", Severity::Error,
    "An inherit attribute names nothing, or an element of another kind",
    "Reports a top-level element (nodedef, typedef, targetdef, ...) whose inherit attribute names no element "
    "of the document or the libraries, or one of another category.",
    "The inherited inputs, members or targets are silently missing; MaterialX rejects it (\"Invalid element "
    "inheritance\").",
    R"xml(<nodedef name="ND_b" node="b" inherit="ND_nosuch"><output name="out" type="float"/></nodedef>)xml",
    "Correct the inherit attribute, or load the library that defines the base.",
    check}};

}  // namespace
}  // namespace mxkit::lint
