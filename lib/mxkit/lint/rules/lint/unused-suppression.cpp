// lint/unused-suppression: a suppression comment that silences nothing. The linter reports it itself after
// applying suppressions (linter.cpp), so the rule has no check function of its own.
#include "mxkit/lint/rule.h"

namespace mxkit::lint {
namespace {

const RuleRegistration registration{{
    "lint/unused-suppression", Severity::Warning,
    "A suppression comment silences nothing",
    "Reports a <!-- mxlint: disable=RULE --> or <!-- mxlint: disable-file=RULE --> comment when no finding of "
    "that rule (or family) falls under it, and suppressions naming no rule at all. A suppression of a rule "
    "that is switched off for the file is not reported.",
    "A stale suppression hides the next real problem of that rule on the element, and one with a misspelt "
    "rule id silences nothing while looking as if it did.",
    R"xml(<!-- mxlint: disable=spec/duplicate-name -->
<nodedef name="ND_unique" node="unique">
  <output name="out" type="float"/>
</nodedef>)xml",
    "Remove the comment, or correct the rule id it names.",
    nullptr}};

}  // namespace
}  // namespace mxkit::lint
