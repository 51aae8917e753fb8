// spec/version: a version attribute that is not a MaterialX version mxkit knows.
#include <cctype>

#include "mxkit/lint/context.h"

namespace mxkit::lint {
namespace {

// "1.MINOR" or "1.MINOR.PATCH" with MINOR at most 39: every MaterialX version up to the one mxkit reads
// (older documents are upgraded on reading, from 1.22 on).
bool knownVersion(std::string_view v) {
    if (v.substr(0, 2) != "1.") return false;
    v.remove_prefix(2);
    std::size_t digits = 0;
    int minor = 0;
    while (digits < v.size() && std::isdigit(static_cast<unsigned char>(v[digits]))) minor = minor * 10 + (v[digits++] - '0');
    if (digits == 0 || digits > 2 || minor > 39) return false;
    v.remove_prefix(digits);
    if (v.empty()) return true;
    if (v[0] != '.' || v.size() == 1) return false;
    for (char c : v.substr(1))
        if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    return true;
}

void check(const LintContext& context, Findings& findings) {
    const Element& root = context.raw ? context.raw->root : context.document->root;
    const Attribute* version = root.findAttribute("version");
    if (!version || knownVersion(version->value)) return;  // no version: spec/missing-version
    findings.add(root, "'" + version->value + "' is not a MaterialX version this mxkit reads (1.x up to 1.39)",
                 &version->location);
}

const RuleRegistration registration{{
    "spec/version", Severity::Error,
    "The document's version is not a known MaterialX version",
    "Reports a version attribute on <materialx> that is not a MaterialX version up to 1.39 (\"1.MINOR\", "
    "optionally with a patch level, \"1.39.1\"): a future version or a malformed one.",
    "MaterialX rejects a future or malformed version in Document::validate (\"Unsupported document version\", "
    "\"Future document version\"); readers upgrade older documents by their version, so a wrong one is "
    "upgraded wrongly.",
    R"xml(<materialx version="1.40">)xml",
    "Write the version the document was authored for: version=\"1.39\".",
    check}};

}  // namespace
}  // namespace mxkit::lint
