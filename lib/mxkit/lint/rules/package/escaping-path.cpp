// package/escaping-path: A package path or filename value is absolute or leaves the package
#include <fmt/core.h>

#include "mxkit/lint/context.h"
#include "mxkit/lint/package.h"

namespace mxkit::lint {
namespace {

bool absolute(const std::string& path) {
    return !path.empty() && (path[0] == '/' || path[0] == '\\' ||
                             (path.size() >= 2 && std::isalpha(static_cast<unsigned char>(path[0])) && path[1] == ':'));
}

void check(const LintContext& context, Findings& findings) {
    if (!context.package) return;
    const PackageContext& package = *context.package;
    if (escapesPackage(package.document))
        findings.addAt(package.documentLocation, fmt::format("the manifest's document '{}' is outside the package", package.document));
    for (const PackageEntry& entry : package.entries)
        if (escapesPackage(entry.path))
            findings.addAt(entry.location, fmt::format("the manifest lists '{}', which is outside the package", entry.path));
    for (const PackageReference& r : package.references) {
        if (!escapesPackage(r.value, r.base)) continue;
        const Attribute* attribute = r.element->findAttribute(r.attribute);
        findings.add(*r.element, fmt::format("'{}' is {}: a package must hold every file it references", r.value,
                                             absolute(r.value) ? "an absolute path" : "outside the package"),
                     attribute ? &attribute->location : nullptr);
    }
}

const RuleRegistration registration{{
    "package/escaping-path", Severity::Error,
    "A filename value or manifest path of a package is absolute or leaves the package",
    "Reports, in a package folder, a filename value of the packaged document (or an implementation's file=) that is absolute or, taken relative to the document, climbs out of the package with '..', and a manifest path (the document or a file) that does.",
    "A package must stand alone: moved to another machine, a reference outside it points at nothing, or at something else; a manifest path outside it would make a checker read, or an unpacker write, files that are not the package's.",
    R"xml(<image name="albedo" type="color3">
  <input name="file" type="filename" value="../textures/wood.png"/>
</image>)xml",
    "Package the document with mxflatten --package, which copies every referenced file into the package and rewrites the references relative to the document.",
    check}};

}  // namespace
}  // namespace mxkit::lint
