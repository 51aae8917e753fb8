// spec/type-mismatch: a connection between ports of different types.
#include "mxkit/lint/rules/spec/spec_graph.h"
#include "mxkit/model/wording.h"

namespace mxkit::lint {
namespace {

using namespace spec;

// The type the connection delivers, or empty when it cannot be told (unresolved names are
// spec/invalid-connection's, multi-output nodes without output= are spec/multioutput's).
std::string connectedType(const LintContext& context, const Port& port, std::string& what) {
    Connection c = connectionOf(context, port);
    switch (c.kind) {
        case Connection::Kind::Node: {
            std::string nodename(c.node->name());
            if (c.outputName.empty()) {
                what = "node '" + nodename + "'";
                return c.node->type() == "multioutput" ? std::string() : std::string(c.node->type());
            }
            for (const PortDef& o : nodeOutputs(context, *c.node))
                if (o.name == c.outputName) {
                    what = "output '" + std::string(c.outputName) + "' of node '" + nodename + "'";
                    return o.type;
                }
            return {};
        }
        case Connection::Kind::GraphOutput:
            // Without output= MaterialX takes the graph's first output (Input::getConnectedOutput), however
            // many it has, and checks the type against it like any other.
            what = "output '" + std::string(c.output->name()) + "' of nodegraph '" + std::string(c.nodeGraph->name()) + "'";
            return std::string(c.output->type());
        case Connection::Kind::Interface: {
            if (port.owner == port.graph) return {};
            Interface i = interfaceOf(context, *port.graph);
            std::string type = interfaceInputType(context, i, c.interfaceName);
            if (type == "?") return {};
            what = "interface input '" + std::string(c.interfaceName) + "'";
            return type;
        }
        case Connection::Kind::DocumentOutput:
            what = "output '" + std::string(c.outputName) + "'";
            return std::string(c.output->type());
        case Connection::Kind::None:
        case Connection::Kind::Missing: return {};
    }
    return {};
}

void check(const LintContext& context, Findings& findings) {
    if (context.legacy) return;  // spec/legacy-version
    forEachPort(*context.document, [&](const Port& port) {
        std::string_view type = port.element->type();
        if (type.empty()) return;
        std::string what;
        std::string connected = connectedType(context, port, what);
        if (connected.empty() || connected == type) return;
        findings.add(*port.element, std::string(port.element->category) + " '" + std::string(port.element->name()) +
                                        "' is " + withArticle(type) + " but is connected to " + what + ", " + withArticle(connected));
    });
}

const RuleRegistration registration{{
    "spec/type-mismatch", Severity::Error,
    "A connection joins ports of different types",
    "Reports an input or output connected (nodename, nodegraph, interfacename, output) to "
    "something of another type: a node of another output type, a nodegraph or node output of another type "
    "(a nodegraph named without output= delivers its first output), "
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
