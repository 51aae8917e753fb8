// xinclude/core-library: a custom library XIncludes one of the core libraries.
#include <string>

#include "mxkit/library/core_libraries.h"
#include "mxkit/lint/context.h"

namespace mxkit::lint {
namespace {

// The libraries of MaterialX's own distribution (library/core_libraries.h): a custom library should rely
// on applications loading them rather than include them.
bool isCore(std::string_view name) { return isOfficialLibraryName(name) && name != "targets"; }

// The core library an href points into: a path component named after one ("libraries/stdlib/x.mtlx"),
// or a file named after one ("stdlib_defs.mtlx").
std::string_view coreLibraryOf(std::string_view href) {
    while (!href.empty()) {
        std::size_t slash = href.find_first_of("/\\");
        std::string_view part = href.substr(0, slash);
        std::string_view stem = part.substr(0, part.find('_'));
        if (isCore(part)) return part;
        if (slash == std::string_view::npos && isCore(stem)) return stem;
        if (slash == std::string_view::npos) break;
        href.remove_prefix(slash + 1);
    }
    return {};
}

void check(const LintContext& context, Findings& findings) {
    if (!context.raw || context.library.folder.empty() || isCore(context.library.name)) return;
    for (const Element& child : context.raw->root.children) {
        if (!child.isElement() || !isIncludeElement(child, context.raw->xincludePrefix)) continue;
        std::string_view core = coreLibraryOf(child.attribute("href"));
        if (core.empty()) continue;
        findings.add(child, "the library '" + context.library.name + "' includes the core library '" +
                                std::string(core) + "' (" + std::string(child.attribute("href")) +
                                "); core libraries are loaded by the application, not included");
    }
}

const RuleRegistration registration{{
    "xinclude/core-library", Severity::Warning,
    "A custom library includes a core library",
    "Reports an <xi:include> of a file of a core library (stdlib, pbrlib, bxdf, cmlib, nprlib, lights) in a "
    "file of a custom library (a folder holding a *_defs.mtlx file that is not itself a core library).",
    "The MaterialX Supplemental Notes advise against it: the application already loads the core libraries, so "
    "the include loads a second copy whose definitions clash with (or silently shadow) the application's, and "
    "ties the custom library to one location of the core libraries.",
    R"xml(<materialx version="1.39">
  <xi:include href="../stdlib/stdlib_defs.mtlx"/>
</materialx>)xml",
    "Remove the include; load the core libraries beside the custom one (mxlint does so by default).",
    check}};

}  // namespace
}  // namespace mxkit::lint
