// package/xinclude: The packaged document still has an XInclude
#include <fmt/core.h>

#include "mxkit/lint/context.h"
#include "mxkit/lint/package.h"
#include "mxkit/resolve/loader.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    if (!context.package || !context.raw) return;
    const PackageContext& package = *context.package;
    std::string base = std::filesystem::path(packagePath(package.document)).parent_path().generic_string();
    forEachElement(context.raw->root, [&](const Element& element, const std::vector<const Element*>&) {
        if (!isIncludeElement(element, context.raw->xincludePrefix)) return;
        const Attribute* href = element.findAttribute("href");
        // A library package is a library folder: its definitions file includes the package's own files.
        if (package.isLibrary && href && package.tree && !escapesPackage(href->value, base) &&
            package.tree->isFile(packagePath(href->value, base)))
            return;
        findings.add(element, fmt::format("the packaged document still includes '{}'", href ? href->value : std::string()),
                     href ? &href->location : nullptr);
    });
}

const RuleRegistration registration{{
    "package/xinclude", Severity::Error,
    "The document of a package still has an XInclude",
    "Reports every <xi:include> left in the document of a material package; in a library package, an include of a file that is not in the package.",
    "A package holds one self-contained document: an include points outside it (or at a file the manifest does not vouch for), so the package no longer stands alone.",
    R"xml(<materialx version="1.39" xmlns:xi="http://www.w3.org/2001/XInclude">
  <xi:include href="studio_defs.mtlx"/>
</materialx>)xml",
    "Package with mxflatten --package, which inlines every include that is not a core library.",
    check}};

}  // namespace
}  // namespace mxkit::lint
