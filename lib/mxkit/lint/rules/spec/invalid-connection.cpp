// spec/invalid-connection: nodename, nodegraph, output or interfacename naming nothing.
#include "mxkit/lint/rules/spec/spec_graph.h"

namespace mxkit::lint {
namespace {

using namespace spec;

std::string graphName(const Element& graph) {
    return graph.is("materialx") ? std::string("the document") : "'" + std::string(graph.name()) + "'";
}

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    forEachPort(*context.document, [&](const Port& port) {
        const Element& e = *port.element;
        auto at = [&](const char* attribute) {
            const Attribute* a = e.findAttribute(attribute);
            return a ? &a->location : &e.location;
        };
        Connection c = connectionOf(context, port);
        if (c.kind == Connection::Kind::Missing) {
            std::string name(c.name);
            if (c.attribute == std::string_view("nodename")) {
                // A nodename naming a nodegraph is accepted, as MaterialX's validation accepts it.
                if (!findNodeGraph(context, c.name))
                    findings.add(e, "nodename '" + name + "' names no node in " + graphName(*port.graph), at("nodename"));
            } else if (c.attribute == std::string_view("nodegraph")) {
                findings.add(e, "nodegraph '" + name + "' names no nodegraph", at("nodegraph"));
            } else if (c.nodeGraph && name.empty()) {
                // nodegraph= without output= takes the graph's first output, and this graph has none.
                findings.add(e, "nodegraph '" + std::string(c.nodeGraph->name()) + "' has no output", at("nodegraph"));
            } else if (c.nodeGraph) {
                findings.add(e, "output '" + name + "' is not an output of nodegraph '" + std::string(c.nodeGraph->name()) + "'",
                             at("output"));
            } else {
                findings.add(e, "output '" + name + "' names no output of the document", at("output"));
            }
            return;
        }
        if (c.kind == Connection::Kind::Node && !c.outputName.empty()) {
            std::vector<PortDef> outputs = nodeOutputs(context, *c.node);
            bool found = outputs.empty();  // an unresolved nodedef is reported by spec/node-signature
            for (const PortDef& o : outputs) found = found || o.name == c.outputName;
            if (!found)
                findings.add(e, "output '" + std::string(c.outputName) + "' is not an output of node '" +
                                    std::string(c.node->name()) + "'",
                             at("output"));
        }
        // Reported even beside another connection attribute (that is spec/input-binding's finding).
        std::string_view interfacename = e.attribute("interfacename");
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
