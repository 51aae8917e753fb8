// spec/unknown-input: a node input its nodedef does not declare.
#include <algorithm>

#include "mxkit/lint/rules/spec/spec_nodes.h"

namespace mxkit::lint {
namespace {

using namespace spec;

bool declares(const Definitions& definitions, const NodeDef& nodedef, std::string_view input) {
    const std::vector<PortDef>& inputs = definitions.allInputs(nodedef);
    return std::any_of(inputs.begin(), inputs.end(), [&](const PortDef& p) { return p.name == input; });
}

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    const Definitions& definitions = *context.definitions;
    forEachNode(*context.document, [&](const Element& node, const Element&) {
        const std::vector<const NodeDef*>& candidates = definitions.nodeDefsFor(node.category);
        if (candidates.empty()) return;  // spec/unknown-node
        NodeDefResolution resolved = definitions.resolveNodeDef(node);
        for (const Element& input : node.children) {
            // Tokens of a node instance are its own, for filename substitution: they need no declaration.
            if (!input.isElement() || !input.is("input")) continue;
            std::string_view name = input.name();
            if (resolved.nodedef) {
                if (!declares(definitions, *resolved.nodedef, name))
                    findings.add(input, "'" + std::string(name) + "' is not an input of " + resolved.nodedef->name);
            } else if (std::none_of(candidates.begin(), candidates.end(),
                                    [&](const NodeDef* n) { return declares(definitions, *n, name); })) {
                findings.add(input, "'" + std::string(name) + "' is not an input of any nodedef of '" + node.category + "'");
            }
        }
    });
}

const RuleRegistration registration{{
    "spec/unknown-input", Severity::Error,
    "A node sets an input its nodedef does not declare",
    "Reports an input of a node instance that its nodedef does not declare, inherited inputs "
    "included. When no nodedef matches the node, an input that no nodedef of the category declares.",
    "The value or connection has no effect in any renderer, and MaterialX rejects the node (\"Node "
    "interface error\"); it is usually a misspelt input name or one renamed between MaterialX versions.",
    R"xml(<multiply name="m" type="float">
  <input name="input1" type="float" value="2"/>
</multiply>)xml",
    "Use the nodedef's input name (here in1), or remove the input.",
    check}};

}  // namespace
}  // namespace mxkit::lint
