// package/manifest: A package's manifest.json is malformed, lacks a field, or names a missing document
#include "mxkit/lint/context.h"
#include "mxkit/lint/package.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    if (!context.package) return;
    for (const Diagnostic& d : context.package->manifestProblems) findings.addAt(d.location, d.message);
}

const RuleRegistration registration{{
    "package/manifest", Severity::Error,
    "A package's manifest.json is malformed, lacks a field, or names a document that is not there",
    "Checks the manifest.json of a package folder (written by mxflatten --package): that it is valid JSON (the position where parsing stopped is given), an object with a \"document\" and a \"files\" array, each file with \"path\", \"size\", \"sha256\" (64 lower-case hexadecimal digits) and \"source\", no unknown keys, no path listed twice, and that the document it names is in the package.",
    "The manifest is what a receiver checks a package against; a manifest that cannot be read, or that misses a field, checks nothing.",
    R"json({"document": "wood.mtlx", "files": [{"path": "wood.mtlx", "size": 812}]})json",
    "Regenerate the package with mxflatten --package --force rather than editing the manifest by hand (here: \"sha256\" and \"source\" are missing).",
    check}};

}  // namespace
}  // namespace mxkit::lint
