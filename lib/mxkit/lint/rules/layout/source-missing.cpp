// layout/source-missing: an implementation's file= source that does not exist.
#include "layout_rules.h"
#include "mxkit/semantics/file_reference.h"

namespace mxkit::lint {
namespace fs = std::filesystem;
namespace {

void check(const LintContext& context, Findings& findings) {
    for (const Element* e : context.raw->root.childElements("implementation")) {
        const Attribute* file = e->findAttribute("file");
        if (!file || file->value.empty()) continue;
        if (locateReference(file->value, context.raw->path(), *context.searchPath).found()) continue;
        findings.add(*e, "implementation '" + std::string(e->name()) + "': source file '" + file->value +
                             "' is found neither beside " + context.file.filename().string() + " nor on the search path",
                     &file->location);
    }
}

const RuleRegistration registration{{
    "layout/source-missing", Severity::Error,
    "An implementation's source file does not exist",
    "Reports an <implementation> whose file attribute names a file that exists neither relative to the "
    "implementation's own file nor through the search path (--path, MATERIALX_SEARCH_PATH, library roots; "
    "docs/search-path.md).",
    "Code generation for the target fails on the first shader that uses the node, far from the library that "
    "is broken.",
    R"xml(<implementation name="IM_foo_float_genglsl" nodedef="ND_foo_float" file="mx_foo.glsl" function="mx_foo" target="genglsl"/>)xml",
    "Add the source file beside the implementation file, or correct the file attribute.",
    check}};

}  // namespace
}  // namespace mxkit::lint
