// spec/multioutput: connections to multi-output nodes that do not say which output, or say one of a
// single-output node.
#include "mxkit/lint/rules/spec/spec_graph.h"

namespace mxkit::lint {
namespace {

using namespace spec;

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    NodeIndex& nodes = context.shared<NodeIndex>();
    forEachPort(*context.document, [&](const Port& port) {
        const Element& e = *port.element;
        std::string_view nodename = e.attribute("nodename");
        if (nodename.empty()) return;
        const Element* node = nodes.find(*port.graph, nodename);
        if (!node) return;
        bool multi = node->type() == "multioutput";
        if (multi && !e.hasAttribute("output")) {
            findings.add(e, "'" + std::string(nodename) + "' is a multi-output node: the connection must name one of its "
                            "outputs with output=\"...\"", &e.findAttribute("nodename")->location);
        } else if (!multi && e.hasAttribute("output")) {
            for (const PortDef& o : nodeOutputs(context, *node))
                if (o.name == e.attribute("output")) {
                    findings.add(e, "output=\"" + std::string(e.attribute("output")) + "\" names an output of '" +
                                    std::string(nodename) + "', whose type is " + std::string(node->type()) +
                                    ", not multioutput", &e.findAttribute("output")->location);
                    break;
                }
        }
    });
}

const RuleRegistration registration{{
    "spec/multioutput", Severity::Error,
    "A connection to a multi-output node does not name the output",
    "Reports a connection (nodename) to a node of type multioutput without an output attribute, and one "
    "with an output attribute to a node whose type is not multioutput.",
    "A multi-output node has no single value to connect; MaterialX requires output= for it and, the other "
    "way round, rejects output= on a node not typed multioutput (\"Multi-output type expected in port "
    "connection\").",
    R"xml(<separate3 name="split" type="multioutput">
  <input name="in" type="color3" value="1, 0, 0"/>
</separate3>
<multiply name="m" type="float">
  <input name="in1" type="float" nodename="split"/>
</multiply>)xml",
    "Add output=\"outr\" (the output wanted) to the connection, or, for a single-output node, remove output= "
    "or type the node multioutput.",
    check}};

}  // namespace
}  // namespace mxkit::lint
