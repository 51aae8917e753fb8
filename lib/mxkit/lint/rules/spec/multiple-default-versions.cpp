// spec/multiple-default-versions: more than one isdefaultversion nodedef for a node and type.
#include "mxkit/lint/context.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    const Definitions& definitions = *context.definitions;
    for (const Element& e : context.document->root.children) {
        if (!e.isElement() || e.category != "nodedef" || e.attribute("isdefaultversion") != "true") continue;
        const NodeDef* self = definitions.nodeDef(e.name());
        if (!self) continue;
        std::vector<PortDef> selfOutputs = definitions.allOutputs(*self);
        std::string selfType = selfOutputs.size() == 1 ? selfOutputs[0].type : "multioutput";
        for (const NodeDef* other : definitions.nodeDefsFor(self->node)) {
            if (other == self) break;  // only earlier ones: each pair is reported once, at the later
            if (!other->isDefaultVersion) continue;
            std::vector<PortDef> outputs = definitions.allOutputs(*other);
            std::string type = outputs.size() == 1 ? outputs[0].type : "multioutput";
            if (type != selfType) continue;
            findings.add(e, "both " + other->name + " and " + self->name + " are the default version of node '" + self->node +
                                "' (" + selfType + ")", nullptr, {{"the other default version", other->element->location}});
            break;
        }
    }
}

const RuleRegistration registration{{
    "spec/multiple-default-versions", Severity::Error,
    "A node has more than one default version",
    "Reports a nodedef with isdefaultversion=\"true\" when an earlier nodedef of the same node and output "
    "type is also the default version.",
    "A node instance without a version attribute takes the default version; with two, which one it gets "
    "depends on load order.",
    R"xml(<nodedef name="ND_foo_v1" node="foo" version="1.0" isdefaultversion="true"><output name="out" type="float"/></nodedef>
<nodedef name="ND_foo_v2" node="foo" version="2.0" isdefaultversion="true"><output name="out" type="float"/></nodedef>)xml",
    "Keep isdefaultversion=\"true\" on one version only.",
    check}};

}  // namespace
}  // namespace mxkit::lint
