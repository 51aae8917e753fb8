// spec/nodegraph-outputs: a functional nodegraph whose outputs differ from its nodedef's.
#include "mxkit/lint/rules/spec/spec_graph.h"
#include "mxkit/model/wording.h"

namespace mxkit::lint {
namespace {

using namespace spec;

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    for (const Element& graph : context.document->root.children) {
        if (!graph.isElement() || !graph.is("nodegraph")) continue;
        std::string_view name = graph.attribute("nodedef");
        const NodeDef* nodedef = context.definitions->nodeDefOfGraph(graph);
        if (!nodedef && name.empty()) continue;  // not a functional graph
        if (!nodedef) {
            findings.add(graph, "nodegraph '" + std::string(graph.name()) + "' implements nodedef '" + std::string(name) +
                                    "', which does not exist", &graph.findAttribute("nodedef")->location);
            continue;
        }
        std::vector<PortDef> declared = context.definitions->allOutputs(*nodedef);
        std::vector<const Element*> outputs = graph.childElements("output");
        for (const PortDef& d : declared) {
            const Element* o = findChildOf(graph, "output", d.name);
            if (!o)
                findings.add(graph, "nodegraph '" + std::string(graph.name()) + "' has no output '" + d.name + "' (" + d.type +
                                        ") that its nodedef " + nodedef->name + " declares");
            else if (o->type() != d.type)
                findings.add(*o, "output '" + d.name + "' is " + withArticle(o->type()) + " but nodedef " + nodedef->name +
                                     " declares it " + d.type);
        }
        for (const Element* o : outputs) {
            bool known = false;
            for (const PortDef& d : declared) known = known || d.name == o->name();
            if (!known)
                findings.add(*o, "output '" + std::string(o->name()) + "' is not an output of nodedef " + nodedef->name);
        }
    }
}

const RuleRegistration registration{{
    "spec/nodegraph-outputs", Severity::Error,
    "A functional nodegraph's outputs differ from its nodedef's",
    "Reports a nodegraph with a nodedef attribute (an implementation of that nodedef) when the nodedef does not "
    "exist, when one of the nodedef's outputs has no output of that name and type in the graph, or when the "
    "graph has an output the nodedef does not declare.",
    "Renderers connect a node's outputs to the implementing graph's by name and type; a missing or "
    "different one leaves the node's output undefined. MaterialX rejects a different number of outputs or a "
    "different output type (\"NodeGraph implementation has a different ...\").",
    R"xml(<nodedef name="ND_tint_color3" node="tint">
  <output name="out" type="color3"/>
</nodedef>
<nodegraph name="NG_tint_color3" nodedef="ND_tint_color3">
  <output name="out" type="float"/>
</nodegraph>)xml",
    "Give the nodegraph exactly the nodedef's outputs, with the same names and types.",
    check}};

}  // namespace
}  // namespace mxkit::lint
