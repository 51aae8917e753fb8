// layout/not-included: a libname_*.mtlx beside libname_defs.mtlx that the defs file does not XInclude.
#include "layout_rules.h"

namespace mxkit::lint {
namespace fs = std::filesystem;
namespace {

void check(const LintContext& context, Findings& findings) {
    fs::path relative = layout::relativeToLibrary(context);
    if (relative.empty() || relative.has_parent_path()) return;  // only files directly in the library folder
    std::string name = relative.filename().string();
    std::string defs = context.library.name + "_defs.mtlx";
    if (name == defs || !layout::startsWith(name, context.library.name + "_")) return;
    fs::path defsFile = layout::definitionsFile(context);
    if (!layout::isFile(defsFile)) return;  // layout/missing-defs
    fs::path self = layout::canonicalPath(context.file);
    if (layout::includeClosure(defsFile, *context.searchPath, context.libraries).count(self)) return;
    // A file that XIncludes the defs file uses the library (materials, tests): including it back would be
    // a cycle.
    if (layout::includeClosure(self, *context.searchPath, context.libraries).count(layout::canonicalPath(defsFile))) return;
    findings.add(context.raw->root, name + " is not XIncluded by " + defs + " (directly or through the files it includes)");
}

const RuleRegistration registration{{
    "layout/not-included", Severity::Warning,
    "A libname_*.mtlx file is not XIncluded by libname_defs.mtlx",
    "Reports a file libname/libname_*.mtlx (directly in the library folder) that libname_defs.mtlx does not "
    "XInclude, directly or transitively. The official libraries never XInclude their *_ng.mtlx files (MaterialX "
    "loads library folders by scanning them), so linting them reports those files: that is this finding, not a "
    "mistake of the linter. A file that itself XIncludes libname_defs.mtlx (materials or tests built on the "
    "library) is not reported: it uses the library rather than belonging to its definitions.",
    "A reader that loads a library through its defs file (an XInclude of libname_defs.mtlx, a packaging job) "
    "misses the file's definitions: nodes that work when the folder is scanned are unknown elsewhere.",
    "mylib/mylib_defs.mtlx   <- does not XInclude mylib_ng.mtlx\nmylib/mylib_ng.mtlx",
    "Add <xi:include href=\"libname_x.mtlx\"/> to libname_defs.mtlx, or move the file out of the library's "
    "naming (a file of materials or tests belongs in a subfolder).",
    check}};

}  // namespace
}  // namespace mxkit::lint
