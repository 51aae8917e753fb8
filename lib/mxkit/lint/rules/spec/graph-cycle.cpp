// spec/graph-cycle: nodes of a graph that feed themselves.
#include <map>
#include <set>

#include "mxkit/lint/rules/spec/spec_graph.h"

namespace mxkit::lint {
namespace {

using namespace spec;

// Depth-first search over every node of the graph (not only those reachable from an output), so a cycle
// that feeds nothing is found too. Each cycle is reported once, at the node where the search closed it (at
// its first input to do so, when several of its inputs close the same cycle).
struct CycleFinder {
    const Element& graph;
    const Element& root;
    NodeIndex& nodes;
    Findings& findings;
    std::map<const Element*, int> state;  // 0 new, 1 on the stack, 2 done
    std::vector<const Element*> stack;

    void visit(const Element& node) {
        state[&node] = 1;
        stack.push_back(&node);
        std::set<const Element*> closed;  // the nodes on the stack this node's inputs have led back to
        for (const Element& port : node.children) {
            if (!port.isElement() || !port.is("input")) continue;
            const Element* input = &port;
            // Only a connection to a node of the same graph can close a cycle in it.
            Connection c = connectionOf(port, graph, root, nodes);
            if (c.kind != Connection::Kind::Node) continue;
            const Element* next = c.node;
            int s = state[next];
            if (s == 0) {
                visit(*next);
            } else if (s == 1 && closed.insert(next).second) {
                std::string chain;
                bool on = false;
                for (const Element* e : stack) {
                    on = on || e == next;
                    if (on) chain += std::string(e->name()) + " -> ";
                }
                chain += std::string(next->name());
                findings.add(*input, "cycle in " + (graph.is("materialx") ? std::string("the document's graph")
                                                                                   : "nodegraph '" + std::string(graph.name()) + "'") +
                                         ": " + chain);
            }
        }
        stack.pop_back();
        state[&node] = 2;
    }
};

void checkGraph(const Element& graph, const Element& root, NodeIndex& nodes, Findings& findings) {
    CycleFinder finder{graph, root, nodes, findings, {}, {}};
    for (const Element& child : graph.children)
        if (isNode(child) && finder.state[&child] == 0) finder.visit(child);
}

void check(const LintContext& context, Findings& findings) {
    NodeIndex& nodes = context.shared<NodeIndex>();
    const Element& root = context.document->root;
    checkGraph(root, root, nodes, findings);
    forEachElement(context.document->root, [&](const Element& e, const std::vector<const Element*>&) {
        if (e.is("nodegraph")) checkGraph(e, root, nodes, findings);
    });
}

const RuleRegistration registration{{
    "spec/graph-cycle", Severity::Error,
    "Nodes of a graph feed themselves",
    "Reports a cycle of connections (nodename) among the nodes of a nodegraph or of the document's top "
    "level, wherever it is in the graph: also one that no output reaches.",
    "A MaterialX graph is acyclic: a cycle has no value to evaluate, MaterialX rejects it (\"Cycle in "
    "upstream path\") and shader generation fails or never ends.",
    R"xml(<nodegraph name="NG_loop">
  <add name="a" type="float"><input name="in1" type="float" nodename="b"/></add>
  <add name="b" type="float"><input name="in1" type="float" nodename="a"/></add>
</nodegraph>)xml",
    "Break the cycle: one of the connections should come from another node or an interface input.",
    check}};

}  // namespace
}  // namespace mxkit::lint
