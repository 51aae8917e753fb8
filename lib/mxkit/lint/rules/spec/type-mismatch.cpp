// spec/type-mismatch: a connection between ports of different types.
#include "mxkit/lint/rules/spec/spec_graph.h"
#include "mxkit/model/wording.h"

namespace mxkit::lint {
namespace {

using namespace spec;

// The type the connection delivers, or empty when it cannot be told (unresolved names are
// spec/invalid-connection's, multi-output nodes without output= are spec/multioutput's).
std::string connectedType(const LintContext& context, NodeIndex& nodes, const Port& port, std::string& what) {
    const Element& e = *port.element;
    std::string_view nodename = e.attribute("nodename"), nodegraph = e.attribute("nodegraph");
    std::string_view output = e.attribute("output"), interfacename = e.attribute("interfacename");
    if (!nodename.empty()) {
        const Element* node = nodes.find(*port.graph, nodename);
        if (!node) return {};
        if (output.empty()) {
            what = "node '" + std::string(nodename) + "'";
            return node->type() == "multioutput" ? std::string() : std::string(node->type());
        }
        for (const PortDef& o : nodeOutputs(context, *node))
            if (o.name == output) {
                what = "output '" + std::string(output) + "' of node '" + std::string(nodename) + "'";
                return o.type;
            }
        return {};
    }
    if (!nodegraph.empty()) {
        const Element* graph = findNodeGraph(context, nodegraph);
        if (!graph) return {};
        std::vector<const Element*> outputs = graph->childElements("output");
        const Element* o = output.empty() ? (outputs.size() == 1 ? outputs[0] : nullptr) : findChildOf(*graph, "output", output);
        if (!o) return {};
        what = "output '" + std::string(o->name()) + "' of nodegraph '" + std::string(nodegraph) + "'";
        return std::string(o->type());
    }
    if (!interfacename.empty() && port.owner != port.graph) {
        Interface i = interfaceOf(context, *port.graph);
        std::string type = interfaceInputType(context, i, interfacename);
        if (type == "?") return {};
        what = "interface input '" + std::string(interfacename) + "'";
        return type;
    }
    if (!output.empty() && port.owner != port.graph) {
        const Element* o = findChildOf(*port.graph, "output", output);
        if (!o) o = findChildOf(context.document->root, "output", output);
        if (!o) return {};
        what = "output '" + std::string(output) + "'";
        return std::string(o->type());
    }
    return {};
}

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    NodeIndex& nodes = context.shared<NodeIndex>();
    forEachPort(*context.document, [&](const Port& port) {
        std::string_view type = port.element->type();
        if (type.empty()) return;
        std::string what;
        std::string connected = connectedType(context, nodes, port, what);
        if (connected.empty() || connected == type) return;
        findings.add(*port.element, std::string(port.element->category) + " '" + std::string(port.element->name()) +
                                        "' is " + withArticle(type) + " but is connected to " + what + ", " + withArticle(connected));
    });
}

const RuleRegistration registration{{
    "spec/type-mismatch", Severity::Error,
    "A connection joins ports of different types",
    "Reports an input or output connected (nodename, nodegraph with output, interfacename, output) to "
    "something of another type: a node of another output type, a nodegraph or node output of another type, "
    "an interface input of another type.",
    "MaterialX has no implicit conversions: it rejects the document (\"Mismatched types in port "
    "connection\", \"Interface name refers to value element of a different type\"), and shader generation "
    "fails on it.",
    R"xml(<image name="tex" type="color3"/>
<multiply name="m" type="float">
  <input name="in1" type="float" nodename="tex"/>
</multiply>)xml",
    "Connect a port of the right type, or put a conversion node (convert, extract, combine) between the two.",
    check}};

}  // namespace
}  // namespace mxkit::lint
