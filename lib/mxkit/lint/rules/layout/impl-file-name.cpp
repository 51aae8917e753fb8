// layout/impl-file-name: a file of implementations not named libname_<target>[_*]_impl.mtlx.
#include "layout_rules.h"

namespace mxkit::lint {
namespace fs = std::filesystem;
namespace {

void check(const LintContext& context, Findings& findings) {
    if (context.library.folder.empty()) return;
    std::string name = context.file.filename().string();
    const std::string& lib = context.library.name;
    for (const Element* e : context.raw->root.childElements("implementation")) {
        std::vector<std::string> targets = layout::targetsOf(*e);
        bool fits = false;
        if (targets.empty()) {
            fits = layout::startsWith(name, lib + "_") && layout::endsWith(name, "_impl.mtlx");
        } else {
            for (const std::string& t : targets)
                fits = fits || name == lib + "_" + t + "_impl.mtlx" ||
                       (layout::startsWith(name, lib + "_" + t + "_") && layout::endsWith(name, "_impl.mtlx"));
        }
        if (fits) continue;
        std::string expected = lib + "_" + (targets.empty() ? std::string("<target>") : targets.front()) + "_impl.mtlx";
        findings.add(*e, "implementations are in " + name + ", which is not named " + expected + " (or " +
                             expected.substr(0, expected.size() - 10) + "_*_impl.mtlx)");
        return;  // one finding per file
    }
}

const RuleRegistration registration{{
    "layout/impl-file-name", Severity::Warning,
    "A file of implementations is not named libname_<target>[_*]_impl.mtlx",
    "Reports a library file holding <implementation> elements whose name is not libname_<target>_impl.mtlx or "
    "libname_<target>_<anything>_impl.mtlx for the target of its implementations (libname_*_impl.mtlx for "
    "implementations without a target). Reported once per file, at its first implementation that does not fit.",
    "Packaging and review find a library's implementations for a target by that name; a file named otherwise "
    "is easily left out of a package or mistaken for definitions.",
    "mylib/genglsl/glsl_nodes.mtlx:  <implementation name=\"IM_foo_float_genglsl\" target=\"genglsl\" .../>",
    "Rename the file to libname_<target>_impl.mtlx (and update any XInclude of it).",
    check}};

}  // namespace
}  // namespace mxkit::lint
