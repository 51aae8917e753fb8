#pragma once
// mxlint --fix: applies the safe fixes findings carry (Finding::renameTo, from the naming rules) to the
// files in place. A renamed definition's references are updated too: every nodedef=, nodegraph= and
// inherit= attribute naming it, in every .mtlx file of the library folder of the file that defines it (the
// file alone when it is in no library). Files are edited as text, so that nothing but the renamed values
// changes (attribute order, quoting, comments, whitespace), and written atomically. docs/lint.md.

#include <filesystem>
#include <string>
#include <vector>

#include "mxkit/lint/context.h"

namespace mxkit::lint {

struct FixResult {
    std::vector<std::string> renamed;   // "file:line:col: renamed nodedef ND_a to ND_b"
    std::vector<std::string> skipped;   // renames not made, with the reason
    std::vector<std::string> written;   // "wrote FILE (N change(s))"
    std::vector<Diagnostic> errors;     // files that could not be read or written
};

FixResult applyFixes(const std::vector<Finding>& findings);

// The edit itself, on one file's text: attribute values of `name` (on elements of those categories that
// `definedHere` maps) and of nodedef=, nodegraph= and inherit= equal to an old name become the new name.
// Returns the number of values changed.
struct Rename {
    std::string category;  // nodedef, implementation, nodegraph
    std::string from, to;
};
std::size_t renameInText(std::string& text, const std::vector<Rename>& definedHere, const std::vector<Rename>& all);

}  // namespace mxkit::lint
