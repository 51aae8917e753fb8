#include "mxkit/lsp/code_actions.h"

#include <fmt/core.h>

#include "mxkit/lint/fix.h"
#include "mxkit/lsp/diagnostics.h"
#include "mxkit/lsp/locations.h"

namespace mxkit::lsp {
namespace {

bool before(const Position& a, const Position& b) { return a.line < b.line || (a.line == b.line && a.character < b.character); }

bool overlaps(const Range& a, const Range& b) { return !before(a.end, b.start) && !before(b.end, a.start); }

std::string titleOf(const lint::Finding& finding) {
    if (!finding.renameTo.empty()) return fmt::format("Rename {} to {}", finding.element, finding.renameTo);
    return "Upgrade the document to MaterialX 1.39";
}

}  // namespace

bool touches(const lint::Finding& finding, const TextLines& lines, const Range& range) {
    return fixable(finding) && overlaps(rangeOf(lines, finding.diagnostic.location), range);
}

namespace {

// The edit replacing the differing middle of before[from, to) and after[from', to') (the same text around).
nlohmann::json middleEdit(std::string_view before, std::string_view after, std::size_t offset, const TextLines& lines) {
    std::size_t head = 0;
    while (head < before.size() && head < after.size() && before[head] == after[head]) ++head;
    std::size_t tail = 0;
    while (tail < before.size() - head && tail < after.size() - head &&
           before[before.size() - 1 - tail] == after[after.size() - 1 - tail])
        ++tail;
    // Never split a UTF-8 sequence: the edit's ends are positions in UTF-16, which fall between code points.
    while (head > 0 && head < before.size() && (static_cast<unsigned char>(before[head]) & 0xC0) == 0x80) --head;
    while (tail > 0 && (static_cast<unsigned char>(before[before.size() - tail]) & 0xC0) == 0x80) --tail;
    Range range{lines.positionOf(offset + head), lines.positionOf(offset + before.size() - tail)};
    return {{"range", toJson(range)}, {"newText", std::string(after.substr(head, after.size() - tail - head))}};
}

}  // namespace

nlohmann::json textEdits(const std::string& before, const std::string& after) {
    TextLines lines(before);
    nlohmann::json edits = nlohmann::json::array();
    std::vector<std::string_view> a = lint::linesOf(before), b = lint::linesOf(after);
    if (a.size() != b.size()) {
        // Lines added or removed (an upgrade rewrites the document): one edit over the part that differs.
        if (before != after) edits.push_back(middleEdit(before, after, 0, lines));
        return edits;
    }
    // The same lines with values changed in them (renames): an edit per changed line, so that the editor
    // keeps everything else (its cursor, folds, marks) where it was.
    std::size_t offset = 0;
    for (std::size_t i = 0; i < a.size(); offset += a[i].size(), ++i)
        if (a[i] != b[i]) edits.push_back(middleEdit(a[i], b[i], offset, lines));
    return edits;
}

nlohmann::json codeActions(const std::vector<lint::Finding>& findings, const TextLines& lines, const Range& range,
                           const FixScope& scope, const nlohmann::json& diagnostics) {
    nlohmann::json actions = nlohmann::json::array();
    for (const lint::Finding& finding : findings) {
        if (!touches(finding, lines, range)) continue;
        lint::FixOptions options;
        options.write = false;
        options.texts = scope.openTexts;
        for (const auto& [path, text] : scope.openTexts) options.documents.push_back(path);
        options.documents.insert(options.documents.end(), scope.documents.begin(), scope.documents.end());
        options.unseen = scope.unseen;
        lint::FixResult fixed = lint::applyFixes({finding}, options);
        if (!fixed.errors.empty() || fixed.changes.empty()) continue;
        nlohmann::json changes = nlohmann::json::object();
        for (const lint::FixResult::Change& change : fixed.changes)
            changes[uriOf(change.file)] = textEdits(change.before, change.after);
        nlohmann::json action{{"title", titleOf(finding)}, {"kind", "quickfix"}, {"isPreferred", true},
                              {"edit", {{"changes", std::move(changes)}}}};
        // The client's diagnostics this fixes: those of the finding's rule at its range.
        nlohmann::json fixes = nlohmann::json::array();
        Range at = rangeOf(lines, finding.diagnostic.location);
        for (const nlohmann::json& d : diagnostics)
            if (d.value("code", "") == finding.diagnostic.code && d.contains("range") &&
                d["range"] == toJson(at))
                fixes.push_back(d);
        if (!fixes.empty()) action["diagnostics"] = std::move(fixes);
        actions.push_back(std::move(action));
    }
    return actions;
}

}  // namespace mxkit::lsp
