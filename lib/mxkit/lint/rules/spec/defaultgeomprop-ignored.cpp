// spec/defaultgeomprop-ignored: a defaultgeomprop where no tool applies it.
#include "mxkit/lint/rules/spec/spec_geomprop.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    spec::forEachDefaultGeomProp(context, [&](const Element& e, const Element& parent, const Attribute& geomprop) {
        if (spec::takesDefaultGeomProp(e, parent)) return;  // spec/defaultgeomprop
        // MaterialX checks the attribute on inputs only; elsewhere it is an attribute it does not know.
        std::string message =
            e.is("input") ? "defaultgeomprop on input '" + std::string(e.name()) + "' of <" + parent.category + "> '" +
                                std::string(parent.name()) + "' has no effect (MaterialX's validator rejects it)"
                          : "defaultgeomprop on <" + e.category + "> '" + std::string(e.name()) + "' has no effect";
        findings.add(e, message + ": only the inputs of a nodedef or nodegraph take one", &geomprop.location);
    });
}

const RuleRegistration registration{{
    "spec/defaultgeomprop-ignored", Severity::Warning,
    "A defaultgeomprop where it has no effect",
    "Reports a defaultgeomprop attribute on anything but an input of a nodedef or nodegraph: on a node "
    "instance's input, on a node, on an output. mxkit's tools ignore it there. MaterialX's validator rejects "
    "it on an input that is not a nodedef's (\"Invalid defaultgeomprop on non-definition input\"), so such "
    "a document fails Document::validate; on other elements it is an attribute MaterialX does not know.",
    "defaultgeomprop names the geometric stream that feeds an unconnected input of a definition. On a node "
    "instance the input is bound by its own value or connection, or falls back to the nodedef's default "
    "(its defaultgeomprop included): the attribute changes nothing, and whoever wrote it probably expected "
    "it to.",
    R"xml(<image name="img" type="color3">
  <input name="texcoord" type="vector2" defaultgeomprop="UV0"/>
</image>)xml",
    "Remove the attribute (the nodedef's default applies), or connect the input to a geometric node such as "
    "<texcoord> or <geompropvalue>.",
    check}};

}  // namespace
}  // namespace mxkit::lint
