// spec/graph-cycle: nodes of a graph that feed themselves.
#include <map>

#include "mxkit/lint/rules/spec/spec_graph.h"

namespace mxkit::lint {
namespace {

using namespace spec;

// Depth-first search over every node of the graph (not only those reachable from an output), so a cycle
// that feeds nothing is found too. Each cycle is reported once, at the node where the search closed it.
struct CycleFinder {
    const Element& graph;
    NodeIndex& nodes;
    Findings& findings;
    std::map<const Element*, int> state;  // 0 new, 1 on the stack, 2 done
    std::vector<const Element*> stack;

    void visit(const Element& node) {
        state[&node] = 1;
        stack.push_back(&node);
        for (const Element* input : node.childElements("input")) {
            std::string_view upstream = input->attribute("nodename");
            if (upstream.empty()) continue;
            const Element* next = nodes.find(graph, upstream);
            if (!next) continue;
            int s = state[next];
            if (s == 0) {
                visit(*next);
            } else if (s == 1) {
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

void checkGraph(const Element& graph, NodeIndex& nodes, Findings& findings) {
    CycleFinder finder{graph, nodes, findings, {}, {}};
    for (const Element& child : graph.children)
        if (isNode(child) && finder.state[&child] == 0) finder.visit(child);
}

void check(const LintContext& context, Findings& findings) {
    NodeIndex& nodes = context.shared<NodeIndex>();
    checkGraph(context.document->root, nodes, findings);
    forEachElement(context.document->root, [&](const Element& e, const std::vector<const Element*>&) {
        if (e.is("nodegraph")) checkGraph(e, nodes, findings);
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
