// layout/missing-defs: a library folder without its libname_defs.mtlx.
#include "layout_rules.h"

namespace mxkit::lint {
namespace fs = std::filesystem;
namespace {

// A file of definitions, as a library's files are: nodedefs, and nothing at the top level but definitions
// (no node, material or look). A material document that brings its own nodedef along is not one.
bool isDefinitionsDocument(const Document& document) {
    bool nodedef = false;
    for (const Element& e : document.root.children) {
        if (!e.isElement()) continue;
        if (e.is("nodedef")) {
            nodedef = true;
        } else if (!e.is("nodegraph") && !e.is("implementation") && !e.is("typedef") && !e.is("geompropdef") &&
                   !e.is("unitdef") && !e.is("unittypedef") && !e.is("targetdef") && !e.is("attributedef") &&
                   !isIncludeElement(e, document.xincludePrefix)) {
            return false;
        }
    }
    return nodedef;
}

bool isDefinitionsFile(const fs::path& file) {
    ReadResult read = readDocumentFromFile(file);
    return read.document && isDefinitionsDocument(*read.document);
}

void reportLibrary(const LintContext& context, Findings& findings) {
    if (layout::isFile(layout::definitionsFile(context))) return;
    // One finding per library, not one per file: it goes to the library's first .mtlx file (sorted paths),
    // whichever files are linted.
    std::vector<fs::path> files = layout::mtlxFiles(context.library.folder, true);
    if (files.empty() || files.front() != layout::canonicalPath(context.file)) return;
    // The folder by its name, not its path: a message must read the same however the file was spelled on
    // the command line, or a baseline would not match it (baseline.h).
    findings.add(context.raw->root, "library folder '" + context.library.folder.filename().string() + "' has no " + context.library.name +
                                        "_defs.mtlx (the file that holds, or XIncludes, the library's definitions)");
}

// A folder in no library that holds files of definitions named after it (folder/folder_*.mtlx, the seed's
// layout) is a library without any *_defs.mtlx. The name keeps folders of test documents and examples out:
// they hold definitions too, but are not named as a library's files. Only such a file looks at its
// siblings, so other documents cost nothing; the finding goes to the folder's first one.
bool namedAfterFolder(const fs::path& file) {
    return layout::startsWith(file.filename().string(), file.parent_path().filename().string() + "_");
}

void reportUnnamedLibrary(const LintContext& context, Findings& findings) {
    if (!context.raw || !isDefinitionsDocument(*context.raw)) return;
    fs::path self = layout::canonicalPath(context.file);
    if (!namedAfterFolder(self)) return;
    fs::path folder = self.parent_path();
    for (const fs::path& file : layout::mtlxFiles(folder, false)) {
        if (file == self) break;
        if (namedAfterFolder(file) && isDefinitionsFile(file)) return;
    }
    findings.add(context.raw->root, "folder '" + folder.filename().string() +
                                        "' holds node definitions (" + self.filename().string() +
                                        ") but no *_defs.mtlx: as a library it needs " + folder.filename().string() +
                                        "_defs.mtlx");
}

void check(const LintContext& context, Findings& findings) {
    if (context.library.folder.empty())
        reportUnnamedLibrary(context, findings);
    else
        reportLibrary(context, findings);
}

const RuleRegistration registration{{
    "layout/missing-defs", Severity::Warning,
    "A library folder has no libname_defs.mtlx",
    "Reports a library folder that has no <folder name>_defs.mtlx: a folder that holds some other *_defs.mtlx "
    "file, one of MaterialX's library folders, or a folder in no library that holds files of definitions "
    "named after it (libname/libname_*.mtlx holding nodedefs, and at the top level nothing but definitions: "
    "a material document with its own nodedef is not one). The finding goes to the root element of the "
    "folder's first .mtlx file in sorted order (for a folder of definitions, its first such file), so that a "
    "library gets one finding however many of its files are linted.",
    "The seed's layout names the definitions file after the library: packaging, XIncludes and readers look for "
    "libname/libname_defs.mtlx. A library without one (or with it under another name) can only be loaded by "
    "scanning its folder.",
    "mylib/\n  mylib_nodes.mtlx     <- nodedefs, and no mylib_defs.mtlx",
    "Put the nodedefs in (or XInclude them from) libname_defs.mtlx.",
    check}};

}  // namespace
}  // namespace mxkit::lint
