#pragma once
// mxlint --fix: applies the safe fixes findings carry (Finding::renameTo, from the naming rules) to the
// files in place. A renamed definition's references are updated too: every nodedef=, nodegraph= and
// inherit= attribute naming it, in every .mtlx file of the library folder of the file that defines it and
// in every document of FixOptions::documents (mxlint passes the files it lints and those under the project
// root). When one of those cannot be read, or a folder under the root cannot be searched, the renames are
// refused, naming what could not be seen: a reference there would be left dangling. Files are edited as
// text, so that nothing but the renamed values changes (attribute order, quoting, comments, whitespace),
// and written atomically. docs/lint.md.

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/lint/context.h"

namespace mxkit::lint {

struct FixResult {
    std::vector<std::string> renamed;   // "file:line:col: renamed nodedef ND_a to ND_b"
    std::vector<std::string> upgraded;  // "FILE: upgraded from MaterialX 1.38 to 1.39"
    std::vector<std::string> skipped;   // renames not made, with the reason
    std::vector<std::string> written;   // "wrote FILE (N change(s))"
    std::vector<Diagnostic> errors;     // files that could not be read or written
    // Every file the fixes change, with its text before and after (also when nothing is written).
    struct Change {
        std::filesystem::path file;
        std::string before, after;
    };
    std::vector<Change> changes;
};

struct FixOptions {
    bool write = true;  // false: work out the changes only (mxlint --diff)
    // Where references to a renamed definition may be, besides its library folder; empty: the library
    // folder only (the file alone outside a library).
    std::vector<std::filesystem::path> documents;
    std::vector<std::filesystem::path> unseen;  // folders that could not be searched for documents
    // Files whose text is not the one on disk (an editor's unsaved buffers, mxlint --lsp), by canonical
    // path: the fixes read and change these texts instead.
    std::map<std::filesystem::path, std::string> texts;
};

// Besides the renames, a file with a spec/legacy-version finding is rewritten as the 1.39 document it
// upgrades to (io/upgrade.h): the model written back, so its comments and the order of the elements
// that survive the upgrade are kept, though its layout becomes the writer's.
FixResult applyFixes(const std::vector<Finding>& findings, const FixOptions& options = {});

// The lines of a text, each with its '\n' (the last one without, when the text does not end in one).
std::vector<std::string_view> linesOf(std::string_view text);

// A unified diff (3 lines of context) from `before` to `after`, with `label` in its ---/+++ lines; empty
// when the texts are the same.
std::string unifiedDiff(const std::string& before, const std::string& after, const std::string& label);

// The edit itself, on one file's text: attribute values of `name` (on elements of those categories that
// `definedHere` maps) and of nodedef=, nodegraph= and inherit= equal to an old name become the new name.
// Returns the number of values changed.
struct Rename {
    std::string category;  // nodedef, implementation, nodegraph
    std::string from, to;
};
std::size_t renameInText(std::string& text, const std::vector<Rename>& definedHere, const std::vector<Rename>& all);

}  // namespace mxkit::lint
