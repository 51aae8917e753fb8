// spec/invalid-connection: nodename, nodegraph, output or interfacename naming nothing.
#include "mxkit/lint/rules/spec/spec_graph.h"

namespace mxkit::lint {
namespace {

using namespace spec;

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    NodeIndex& nodes = context.shared<NodeIndex>();
    forEachPort(*context.document, [&](const Port& port) {
        const Element& e = *port.element;
        std::string_view nodename = e.attribute("nodename"), nodegraph = e.attribute("nodegraph");
        std::string_view output = e.attribute("output"), interfacename = e.attribute("interfacename");
        auto at = [&](const char* attribute) { return &e.findAttribute(attribute)->location; };
        if (!nodename.empty()) {
            const Element* node = nodes.find(*port.graph, nodename);
            if (!node && !findNodeGraph(context, nodename)) {
                findings.add(e, "nodename '" + std::string(nodename) + "' names no node in " +
                                    (port.graph->category == "materialx" ? std::string("the document")
                                                                         : "'" + std::string(port.graph->name()) + "'"),
                             at("nodename"));
                return;
            }
            if (node && !output.empty()) {
                std::vector<PortDef> outputs = nodeOutputs(context, *node);
                bool found = outputs.empty();  // an unresolved nodedef is reported by spec/node-signature
                for (const PortDef& o : outputs) found = found || o.name == output;
                if (!found)
                    findings.add(e, "output '" + std::string(output) + "' is not an output of node '" + std::string(nodename) + "'",
                                 at("output"));
            }
        } else if (!nodegraph.empty()) {
            const Element* graph = findNodeGraph(context, nodegraph);
            if (!graph) {
                findings.add(e, "nodegraph '" + std::string(nodegraph) + "' names no nodegraph", at("nodegraph"));
                return;
            }
            if (!output.empty() && !findChildOf(*graph, "output", output))
                findings.add(e, "output '" + std::string(output) + "' is not an output of nodegraph '" + std::string(nodegraph) + "'",
                             at("output"));
        } else if (!output.empty() && port.owner != port.graph) {
            // An output of the enclosing graph, else of the document.
            if (!findChildOf(*port.graph, "output", output) && !findChildOf(context.document->root, "output", output))
                findings.add(e, "output '" + std::string(output) + "' names no output of the enclosing graph or the document",
                             at("output"));
        }
        if (!interfacename.empty() && port.owner != port.graph) {
            Interface i = interfaceOf(context, *port.graph);
            if (interfaceInputType(context, i, interfacename).empty()) {
                findings.add(e, "interfacename '" + std::string(interfacename) + "' names no input of " +
                                    (i.nodedef ? "nodedef '" + i.nodedef->name + "'"
                                              : i.graph->category == "materialx" ? std::string("the document")
                                                                                 : "nodegraph '" + std::string(i.graph->name()) + "'"),
                             at("interfacename"));
            }
        }
    });
}

const RuleRegistration registration{{
    "spec/invalid-connection", Severity::Error,
    "A connection names nothing",
    "Reports an input or output whose nodename names no node of its graph, whose nodegraph names no "
    "nodegraph, whose output names no output of the node, nodegraph or graph it refers to, or whose "
    "interfacename names no input of the enclosing nodegraph (or of its nodedef, for a functional graph).",
    "MaterialX rejects the document (\"Invalid port connection\", \"No output found for port connection\", "
    "\"Interface name not found in referenced declaration\"); the connection is silently dropped by tools "
    "that read it anyway.",
    R"xml(<nodegraph name="NG_a">
  <multiply name="scale" type="float">
    <input name="in1" type="float" nodename="nosuchnode"/>
  </multiply>
</nodegraph>)xml",
    "Correct the name, or add the node, output or interface input it should reach.",
    check}};

}  // namespace
}  // namespace mxkit::lint
