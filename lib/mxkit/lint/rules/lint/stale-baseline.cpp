// lint/stale-baseline: a baseline entry that hides nothing any more. mxlint reports it itself after applying
// the baseline (baseline.h's applyBaseline), so the rule has no check function of its own.
#include "mxkit/lint/rule.h"

namespace mxkit::lint {
namespace {

const RuleRegistration registration{{
    "lint/stale-baseline", Severity::Warning,
    "A baseline entry matches no finding any more",
    "With --baseline FILE, reports each entry of FILE for a file linted in this run that no finding matched: "
    "the problem it recorded was fixed, or the element it names was renamed or removed. Entries for files "
    "not linted in the run (pre-commit lints only the staged files) are not reported. The finding points "
    "at the entry in the baseline file.",
    "A stale entry would hide the next finding with the same file, rule, element and message, so that a "
    "problem fixed once and brought back later passes unnoticed.",
    "",
    "Run mxlint --write-baseline FILE on the same paths: it records the current findings and drops the stale "
    "entries, keeping those of files it did not lint.",
    nullptr}};

}  // namespace
}  // namespace mxkit::lint
