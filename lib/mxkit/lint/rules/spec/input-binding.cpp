// spec/input-binding: a node input that binds nothing, or more than one thing.
#include "mxkit/lint/rules/spec/spec_nodes.h"

namespace mxkit::lint {
namespace {

using namespace spec;

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    forEachNode(*context.document, [&](const Element& node, const Element&) {
        for (const Element* input : node.childElements("input")) {
            int bindings = 0;
            for (const char* a : {"value", "nodename", "nodegraph", "interfacename"})
                if (input->hasAttribute(a)) ++bindings;
            if (input->hasAttribute("output") && !input->hasAttribute("nodename") && !input->hasAttribute("nodegraph")) ++bindings;
            if (bindings == 0)
                findings.add(*input, "input '" + std::string(input->name()) + "' binds no value and no connection");
            else if (bindings > 1)
                findings.add(*input, "input '" + std::string(input->name()) +
                                         "' binds more than one of value, nodename, nodegraph, interfacename and output");
        }
    });
}

const RuleRegistration registration{{
    "spec/input-binding", Severity::Error,
    "A node input binds nothing, or several things",
    "Reports an input of a node instance with none of value, nodename, nodegraph, interfacename or output, "
    "and one with more than one of them (output counts on its own only without nodename or nodegraph).",
    "An input without a binding says nothing (the nodedef's default applies anyway); one with two bindings "
    "is read differently by different tools. MaterialX rejects both (\"Node input binds no value or "
    "connection\", \"Node input has too many bindings\").",
    R"xml(<multiply name="m" type="float">
  <input name="in1" type="float" value="1" nodename="other"/>
</multiply>)xml",
    "Keep exactly one binding; remove an input that should take the nodedef's default.",
    check}};

}  // namespace
}  // namespace mxkit::lint
