// spec/multiple-default-versions: more than one isdefaultversion nodedef for a node and type.
#include <algorithm>
#include <set>

#include "mxkit/lint/context.h"

namespace mxkit::lint {
namespace {

// What a node instance is matched on besides its version: the output type and the inputs with their types.
std::pair<std::string, std::set<std::pair<std::string, std::string>>> signature(const Definitions& definitions,
                                                                                const NodeDef& nodedef) {
    std::vector<PortDef> outputs = definitions.allOutputs(nodedef);
    std::set<std::pair<std::string, std::string>> inputs;
    for (const PortDef& p : definitions.allInputs(nodedef)) inputs.emplace(p.name, p.type);
    return {outputs.size() == 1 ? outputs[0].type : "multioutput", inputs};
}

void check(const LintContext& context, Findings& findings) {
    const Definitions& definitions = *context.definitions;
    for (const Element& e : context.document->root.children) {
        if (!e.isElement() || !e.is("nodedef") || e.attribute("isdefaultversion") != "true") continue;
        const NodeDef* self = definitions.nodeDef(e.name());
        if (!self) continue;
        auto selfSignature = signature(definitions, *self);
        const std::string& selfType = selfSignature.first;
        for (const NodeDef* other : definitions.nodeDefsFor(self->node)) {
            if (other == self) break;  // only earlier ones: each pair is reported once, at the later
            if (!other->isDefaultVersion) continue;
            if (signature(definitions, *other) != selfSignature) continue;
            findings.add(e, "both " + other->name + " and " + self->name + " are the default version of node '" + self->node +
                                "' (" + selfType + ")", nullptr, {{"the other default version", other->element->location}});
            break;
        }
    }
}

const RuleRegistration registration{{
    "spec/multiple-default-versions", Severity::Error,
    "A node has more than one default version",
    "Reports a nodedef with isdefaultversion=\"true\" when an earlier nodedef of the same node, output type "
    "and inputs (names and types) is also the default version.",
    "A node instance without a version attribute takes the default version; with two, which one it gets "
    "depends on load order.",
    R"xml(<nodedef name="ND_foo_v1" node="foo" version="1.0" isdefaultversion="true"><output name="out" type="float"/></nodedef>
<nodedef name="ND_foo_v2" node="foo" version="2.0" isdefaultversion="true"><output name="out" type="float"/></nodedef>)xml",
    "Keep isdefaultversion=\"true\" on one version only.",
    check}};

}  // namespace
}  // namespace mxkit::lint
