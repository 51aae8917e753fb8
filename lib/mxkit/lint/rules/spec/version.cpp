// spec/version: a version attribute that is not a MaterialX version mxkit knows.
#include <cctype>

#include "mxkit/lint/context.h"

namespace mxkit::lint {
namespace {

// Versions MaterialX documents have been written in; older ones are upgraded on reading.
constexpr std::string_view kKnownVersions[] = {"1.34", "1.35", "1.36", "1.37", "1.38", "1.39"};

void check(const LintContext& context, Findings& findings) {
    const Element& root = context.raw ? context.raw->root : context.document->root;
    const Attribute* version = root.findAttribute("version");
    if (!version) return;  // spec/missing-version
    for (std::string_view known : kKnownVersions)
        if (version->value == known) return;
    // "1.39.2": a patch level of a known version is accepted, as MaterialX compares major and minor only.
    for (std::string_view known : kKnownVersions)
        if (version->value.size() > known.size() && version->value.compare(0, known.size(), known) == 0 &&
            version->value[known.size()] == '.')
            return;
    findings.add(root, "unknown MaterialX version '" + version->value + "' (this mxkit knows 1.34 to 1.39)",
                 &version->location);
}

const RuleRegistration registration{{
    "spec/version", Severity::Error,
    "The document's version is not a known MaterialX version",
    "Reports a version attribute on <materialx> that is not one of the MaterialX versions 1.34 to 1.39 "
    "(optionally with a patch level, \"1.39.1\").",
    "MaterialX rejects a future or malformed version in Document::validate (\"Unsupported document version\", "
    "\"Future document version\"); readers upgrade older documents by their version, so a wrong one is "
    "upgraded wrongly.",
    R"xml(<materialx version="1.40">)xml",
    "Write the version the document was authored for: version=\"1.39\".",
    check}};

}  // namespace
}  // namespace mxkit::lint
