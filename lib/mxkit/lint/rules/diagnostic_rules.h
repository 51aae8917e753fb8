#pragma once
// Rules whose findings another layer already produces as diagnostics (the reader's xml/* problems and
// leniency notes, the loader's xinclude/* problems): the rule re-reports the diagnostics with these codes,
// so that selection, severities, suppressions and baselines apply to them like to any other finding.

#include <initializer_list>
#include <string_view>

#include "mxkit/lint/context.h"

namespace mxkit::lint {

inline void reportDiagnostics(const LintContext& context, Findings& findings, std::initializer_list<std::string_view> codes) {
    auto wanted = [&](const Diagnostic& d) {
        for (std::string_view c : codes)
            if (d.code == c) return true;
        return false;
    };
    for (const Diagnostic& d : context.loaded->diagnostics)
        if (wanted(d)) findings.addAt(d.location, d.message, {}, d.related);
    if (context.document)
        for (const Diagnostic& d : context.document->leniencies)
            if (wanted(d)) findings.addAt(d.location, d.message, {}, d.related);
}

}  // namespace mxkit::lint
