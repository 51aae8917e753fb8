// layout/missing-defs: a library folder without its libname_defs.mtlx.
#include "layout_rules.h"

namespace mxkit::lint {
namespace fs = std::filesystem;
namespace {

void check(const LintContext& context, Findings& findings) {
    if (context.library.folder.empty()) return;
    std::error_code ec;
    if (fs::exists(layout::definitionsFile(context), ec)) return;
    // One finding per library, not one per file: it goes to the library's first .mtlx file (sorted paths),
    // whichever files are linted.
    std::vector<fs::path> files;
    for (auto it = fs::recursive_directory_iterator(context.library.folder, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->path().extension() == ".mtlx" && it->is_regular_file(ec)) files.push_back(layout::canonicalPath(it->path()));
    std::sort(files.begin(), files.end());
    if (files.empty() || files.front() != layout::canonicalPath(context.file)) return;
    findings.add(context.raw->root, "library folder '" + context.library.folder.string() + "' has no " + context.library.name +
                                        "_defs.mtlx (the file that holds, or XIncludes, the library's definitions)");
}

const RuleRegistration registration{{
    "layout/missing-defs", Severity::Warning,
    "A library folder has no libname_defs.mtlx",
    "Reports a library folder (the folder of a file that holds a *_defs.mtlx file, or one of MaterialX's library "
    "folders) that has no <folder name>_defs.mtlx. The finding goes to the root element of the folder's first "
    ".mtlx file in sorted order, so that a library gets one finding however many of its files are linted.",
    "The seed's layout names the definitions file after the library: packaging, XIncludes and readers look for "
    "libname/libname_defs.mtlx. A library without one (or with it under another name) can only be loaded by "
    "scanning its folder.",
    "mylib/\n  mylib_nodes.mtlx     <- no mylib_defs.mtlx\n  other_defs.mtlx",
    "Put the nodedefs in (or XInclude them from) libname_defs.mtlx.",
    check}};

}  // namespace
}  // namespace mxkit::lint
