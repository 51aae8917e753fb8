// spec/enum-value: a string input whose value is not one of its enum.
#include <algorithm>

#include "mxkit/lint/rules/spec/spec_nodes.h"
#include "mxkit/model/value.h"

namespace mxkit::lint {
namespace {

using namespace spec;

void checkValue(const Element& input, std::string_view enumText, std::string_view from, Findings& findings) {
    const Attribute* value = input.findAttribute("value");
    if (!value || enumText.empty() || input.type() != "string") return;
    std::vector<std::string> names = splitStringArray(enumText);
    if (std::find(names.begin(), names.end(), value->value) != names.end()) return;
    findings.add(input, "'" + value->value + "' is not one of the values " + std::string(from) + " allows: " +
                            std::string(enumText), &value->location);
}

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    const Definitions& definitions = *context.definitions;
    // A nodedef's own defaults.
    forEachElement(context.document->root, [&](const Element& e, const std::vector<const Element*>& ancestry) {
        if (e.is("input") && !ancestry.empty() && ancestry.back()->category == "nodedef")
            checkValue(e, e.attribute("enum"), "its enum", findings);
    });
    // Instances, against their nodedef's enum.
    forEachNode(*context.document, [&](const Element& node, const Element&) {
        NodeDefResolution r = definitions.resolveNodeDef(node);
        if (!r.nodedef) return;
        const std::vector<PortDef>& inputs = definitions.allInputs(*r.nodedef);
        for (const Element& input : node.children) {
            // Only string inputs have enums that checkValue checks; most inputs are not.
            if (!input.is("input") || input.type() != "string") continue;
            for (const PortDef& p : inputs)
                if (p.name == input.name() && p.element)
                    checkValue(input, p.element->attribute("enum"), r.nodedef->name, findings);
        }
    });
}

const RuleRegistration registration{{
    "spec/enum-value", Severity::Warning,
    "A string input's value is not one of its enum",
    "Reports a string input whose value is not in the enum list of its declaration: the nodedef input's own "
    "default, and a node instance's value against its nodedef input's enum.",
    "An enum lists the only values the node's implementations handle; any other string falls through to "
    "whatever each implementation does by default, differently per renderer.",
    R"xml(<image name="tex" type="color3">
  <input name="uaddressmode" type="string" value="repeat"/>
</image>)xml",
    "Use one of the listed values (for image address modes: constant, clamp, periodic, mirror).",
    check}};

}  // namespace
}  // namespace mxkit::lint
