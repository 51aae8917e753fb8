// spec/node-signature: a node that no nodedef of its category matches.
#include <algorithm>

#include "mxkit/lint/rules/spec/spec_nodes.h"

namespace mxkit::lint {
namespace {

using namespace spec;

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    const Definitions& definitions = *context.definitions;
    forEachNode(*context.document, [&](const Element& node, const Element&) {
        const std::vector<const NodeDef*>& candidates = definitions.nodeDefsFor(node.category);
        if (candidates.empty()) return;  // spec/unknown-node
        NodeDefResolution resolved = definitions.resolveNodeDef(node);
        if (resolved.nodedef) {
            // Type of the node against its nodedef's outputs.
            std::vector<PortDef> outputs = definitions.allOutputs(*resolved.nodedef);
            std::string expected = outputs.size() == 1 ? outputs[0].type : std::string("multioutput");
            if (!outputs.empty() && node.type() != expected)
                findings.add(node, "node '" + std::string(node.name()) + "' is typed " + std::string(node.type()) + " but its nodedef " +
                                       resolved.nodedef->name + " outputs " + expected);
            // A nodedef found by signature has the inputs' types already; one named by nodedef= must have
            // them too (MaterialX: "Node interface error"). An undeclared input is spec/unknown-input's.
            if (resolved.via == NodeDefResolution::Via::Explicit) {
                const std::vector<PortDef>& declared = definitions.allInputs(*resolved.nodedef);
                for (const Element& input : node.children) {
                    if (!input.isElement() || !input.is("input") || input.type().empty()) continue;
                    auto d = std::find_if(declared.begin(), declared.end(), [&](const PortDef& p) { return p.name == input.name(); });
                    if (d != declared.end() && d->type != input.type())
                        findings.add(input, "input '" + std::string(input.name()) + "' is a " + std::string(input.type()) +
                                                " but nodedef " + resolved.nodedef->name + " declares it " + d->type);
                }
            }
            return;
        }
        if (node.hasAttribute("nodedef")) {
            findings.add(node, "nodedef '" + std::string(node.attribute("nodedef")) + "' does not exist",
                         &node.findAttribute("nodedef")->location);
            return;
        }
        // An input no nodedef of the category declares is spec/unknown-input's finding.
        for (const Element* input : node.childElements("input")) {
            bool declared = std::any_of(candidates.begin(), candidates.end(), [&](const NodeDef* n) {
                const std::vector<PortDef>& inputs = definitions.allInputs(*n);
                return std::any_of(inputs.begin(), inputs.end(), [&](const PortDef& p) { return p.name == input->name(); });
            });
            if (!declared) return;
        }
        findings.add(node, "no nodedef of '" + node.category + "' matches node '" + std::string(node.name()) + "' (type " +
                               std::string(node.type().empty() ? "missing" : node.type()) + "): " + resolved.message);
    });
}

const RuleRegistration registration{{
    "spec/node-signature", Severity::Error,
    "No nodedef of the node's category matches its type and inputs",
    "Reports a node instance for whose category nodedefs exist but none matches: none has the node's output "
    "type (\"multioutput\" for several outputs), none declares its inputs with the types it gives them, or "
    "the nodedef named by its nodedef attribute does not exist, outputs another type or declares one of "
    "the node's inputs with another type.",
    "The node resolves to no definition, so no renderer can evaluate it. MaterialX rejects it (\"Node "
    "interface doesn't support this output type\", \"Node type does not match output port type\", \"Node "
    "interface error\").",
    R"xml(<multiply name="m" type="string">
  <input name="in1" type="float" value="2"/>
</multiply>)xml",
    "Give the node the type of one of its nodedefs, and its inputs the types that nodedef declares.",
    check}};

}  // namespace
}  // namespace mxkit::lint
