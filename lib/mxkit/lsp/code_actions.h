#pragma once
// textDocument/codeAction: a quick fix for each fixable finding the requested range touches, made by
// mxlint --fix's machinery (lint/fix.h) on the editor's texts and given back as a WorkspaceEdit instead of
// written: a misnamed definition renamed with every reference to it, in the open documents and in the
// documents under the project root; a legacy document rewritten as 1.39.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mxkit/lint/context.h"
#include "mxkit/lsp/positions.h"

namespace mxkit::lsp {

struct FixScope {
    // The open documents' texts, by canonical path: the fixes read and edit these, not the files on disk.
    std::map<std::filesystem::path, std::string> openTexts;
    // Besides the open documents, where a rename's references may be (FixOptions::documents), and the
    // folders that could not be searched for them.
    std::vector<std::filesystem::path> documents;
    std::vector<std::filesystem::path> unseen;
};

// Whether a finding has a quick fix and its range touches `range`.
bool touches(const lint::Finding& finding, const TextLines& lines, const Range& range);

// The CodeActions for the findings of one document (`lines` its text) that overlap `range`.
nlohmann::json codeActions(const std::vector<lint::Finding>& findings, const TextLines& lines, const Range& range,
                           const FixScope& scope, const nlohmann::json& diagnostics);

// The TextEdits that turn `before` into `after`: with the same number of lines, the differing middle of
// each changed line; else one edit over the differing middle of the texts.
nlohmann::json textEdits(const std::string& before, const std::string& after);

}  // namespace mxkit::lsp
