#pragma once
// A lint rule: a stable id, a default severity, the text that explains it, and one check function.
//
// Each rule lives in its own file, lib/mxkit/lint/rules/<family>/<name>.cpp, and registers itself:
//
//     namespace mxkit::lint {
//     namespace {
//     void check(const LintContext& context, Findings& findings) { ... findings.add(element, "message"); }
//     const RuleRegistration registration{{
//         "spec/duplicate-name", Severity::Error,
//         "Sibling elements share a name",                  // summary: one line
//         "What it does ...", "Why ...", "<example .../>", "How to fix ...",
//         check}};
//     }  // namespace
//     }  // namespace mxkit::lint
//
// docs/lint.md tells how to add one; docs/rules/ is generated from these texts (mxlint --list-rules
// --format markdown).

#include <string>
#include <string_view>
#include <vector>

#include "mxkit/model/diagnostic.h"

namespace mxkit::lint {

struct LintContext;
class Findings;

using CheckFunction = void (*)(const LintContext& context, Findings& findings);

struct Rule {
    std::string_view id;        // "family/name", stable: configuration files and baselines name it
    Severity severity;          // the default; .mxlint.json's "severity" overrides it
    std::string_view summary;   // one line, for --list-rules and SARIF's shortDescription
    std::string_view what;      // what it reports
    std::string_view why;       // why that is a problem
    std::string_view example;   // a fragment that triggers it
    std::string_view fix;       // how to make it go away
    // Null for the rules the linter itself reports (lint/unused-suppression) and for the rules whose
    // findings other layers produce (see fromDiagnostics in rules/diagnostic_rules.h).
    CheckFunction check = nullptr;

    std::string_view family() const { return id.substr(0, id.find('/')); }
};

// A static object per rule file; it keeps its own copy of the rule, which the registry points to.
struct RuleRegistration {
    explicit RuleRegistration(const Rule& rule);
    RuleRegistration(const RuleRegistration&) = delete;
    RuleRegistration& operator=(const RuleRegistration&) = delete;
    Rule rule;
};

// Every registered rule, sorted by id.
const std::vector<const Rule*>& allRules();
const Rule* findRule(std::string_view id);
// True when `pattern` (an id, a family such as "naming", or "all") covers the rule id.
bool ruleMatches(std::string_view pattern, std::string_view ruleId);
// True when some registered rule matches the pattern (for rejecting typos in --select and configs).
bool patternKnown(std::string_view pattern);

// The --explain text: id, severity, summary, what / why / example / fix.
std::string explainRule(const Rule& rule);
// One Markdown page for docs/rules/<family>.md: every rule of the family.
std::string rulesMarkdown(std::string_view family);
std::vector<std::string> ruleFamilies();
// docs/rules/README.md: every family and rule, linking to the family pages.
std::string rulesIndexMarkdown();

// "error", "warning", "info" (Severity::Note), as configuration files and JSON reports spell them.
const char* severityWord(Severity severity);

}  // namespace mxkit::lint
