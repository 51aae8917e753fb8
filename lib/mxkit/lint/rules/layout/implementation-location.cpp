// layout/implementation-location: an implementation outside libname/<target>/.
#include "layout_rules.h"

namespace mxkit::lint {
namespace fs = std::filesystem;
namespace {

void check(const LintContext& context, Findings& findings) {
    fs::path relative = layout::relativeToLibrary(context);
    if (relative.empty()) return;
    std::string folder = relative.has_parent_path() ? relative.begin()->string() : std::string();
    for (const Element* e : context.raw->root.childElements("implementation")) {
        std::vector<std::string> targets = layout::targetsOf(*e);
        if (targets.empty()) continue;  // an implementation for every target has no folder of its own
        if (std::find(targets.begin(), targets.end(), folder) != targets.end()) continue;
        findings.add(*e, "implementation '" + std::string(e->name()) + "' for target " + targets.front() + " is in " +
                             (folder.empty() ? context.library.name + "/" : context.library.name + "/" + folder + "/") +
                             ", not in " + context.library.name + "/" + targets.front() + "/");
    }
}

const RuleRegistration registration{{
    "layout/implementation-location", Severity::Warning,
    "An implementation is not in its target's folder of the library",
    "Reports an <implementation> with a target whose file is not below libname/<target>/ (for an implementation "
    "of several targets, the folder of one of them). Implementations without a target are not checked.",
    "The seed's layout keeps each target's implementations and sources together in libname/<target>/: "
    "packaging for one target takes that folder, and a shader generator finds the sources beside the "
    "implementations.",
    "mylib/mylib_defs.mtlx:  <implementation name=\"IM_foo_float_genglsl\" nodedef=\"ND_foo_float\" target=\"genglsl\"/>",
    "Move the implementation into libname/<target>/libname_<target>_impl.mtlx.",
    check}};

}  // namespace
}  // namespace mxkit::lint
