#pragma once
// Consistency checks of a loaded library set, shared by the unit tests (our embedded libraries, when their
// nodedefs are present) and the corpus tests (the official nodedefs with our nodegraphs).
#include <doctest/doctest.h>

#include <set>
#include <string>
#include <vector>

#include "mxkit/library/library.h"

namespace mxkit::test {

// The seed's supplemental nodes that mxkit implements as nodegraphs (extract is a native node now).
inline const std::vector<std::string>& supplementalNodes() {
    static const std::vector<std::string> nodes = {
        "tiledimage", "triplanarprojection", "ramp4",    "place2d",   "safepower", "contrast",
        "range",      "hsvadjust",           "saturate", "separate2", "separate3", "separate4"};
    return nodes;
}

// The type a connection inside a graph delivers: the named output of a multi-output node, else the node's
// own type (as resolved through its nodedef).
inline std::string deliveredType(const LibrarySet& set, const Element& source, std::string_view outputName) {
    if (outputName.empty()) return std::string(source.type());
    NodeDefResolution r = set.resolveNodeDef(source);
    if (!r.nodedef) return {};
    for (const PortDef& out : set.allOutputs(*r.nodedef))
        if (out.name == outputName) return out.type;
    return {};
}

// Checks the nodes of one container (a nodegraph, or a document's top level): every node resolves to a
// nodedef; every interfacename names an input of the implemented nodedef (or of the graph itself) with the
// same type; every nodename names a node of the same container, and nodegraph= a graph of the document,
// delivering the input's type. `document` is the top level connections may reach (null inside libraries).
inline void checkNodes(const LibrarySet& set, const Element& container, const NodeDef* implemented,
                       const Element* document) {
    for (const Element* node : container.childElements()) {
        const std::string& category = node->category;
        if (category == "output" || category == "input" || category == "nodegraph" || category == "nodedef" ||
            category == "implementation" || category == "typedef")
            continue;
        std::string nodeName(node->name());
        CAPTURE(nodeName);
        NodeDefResolution r = set.resolveNodeDef(*node);
        CHECK_MESSAGE(r.nodedef, r.message);
        for (const Element* in : node->childElements("input")) {
            std::string inputName(in->name());
            CAPTURE(inputName);
            if (in->hasAttribute("interfacename")) {
                std::string_view iface = in->attribute("interfacename");
                std::string ifaceType;
                if (implemented) {
                    const PortDef* port = set.findInput(*implemented, iface);
                    REQUIRE_MESSAGE(port, "interfacename names an input of the nodedef");
                    ifaceType = port->type;
                } else {
                    const Element* port = container.findChild(iface);
                    REQUIRE_MESSAGE(port, "interfacename names an input of the graph");
                    ifaceType = std::string(port->type());
                }
                CHECK(ifaceType == in->type());
            }
            if (in->hasAttribute("nodename")) {
                const Element* source = container.findChild(in->attribute("nodename"));
                REQUIRE_MESSAGE(source, "nodename names a node beside this one");
                CHECK(deliveredType(set, *source, in->attribute("output")) == in->type());
            }
            if (in->hasAttribute("nodegraph")) {
                REQUIRE(document);
                const Element* graph = document->findChild(in->attribute("nodegraph"));
                REQUIRE_MESSAGE(graph, "nodegraph names a graph of the document");
                const Element* out = graph->findChild(in->attribute("output"));
                REQUIRE_MESSAGE(out, "output names an output of that graph");
                CHECK(out->type() == in->type());
            }
        }
    }
    for (const Element* out : container.childElements("output")) {
        if (!out->hasAttribute("nodename")) continue;
        const Element* source = container.findChild(out->attribute("nodename"));
        REQUIRE(source);
        CHECK(deliveredType(set, *source, out->attribute("output")) == out->type());
    }
}

// Every nodegraph that names a nodedef implements it faithfully: the nodedef exists, the graph's outputs
// are the nodedef's (names and types), and its nodes pass checkNodes.
inline void checkImplementingNodeGraphs(const LibrarySet& set) {
    for (const Element* ng : set.elements("nodegraph")) {
        if (!ng->hasAttribute("nodedef")) continue;
        std::string ngName(ng->name());
        CAPTURE(ngName);
        const NodeDef* nd = set.nodeDef(ng->attribute("nodedef"));
        REQUIRE_MESSAGE(nd, "the nodedef it implements exists");

        std::set<std::pair<std::string, std::string>> declared, provided;
        for (const PortDef& out : set.allOutputs(*nd)) declared.insert({out.name, out.type});
        for (const Element* out : ng->childElements("output"))
            provided.insert({std::string(out->name()), std::string(out->type())});
        CHECK(declared == provided);
        checkNodes(set, *ng, nd, nullptr);
    }
}

// A document's own graphs and top-level nodes, against the library set.
inline void checkDocumentNodes(const LibrarySet& set, const Element& root) {
    checkNodes(set, root, nullptr, &root);
    for (const Element* ng : root.childElements("nodegraph")) {
        CAPTURE(ng->name());
        const NodeDef* nd = ng->hasAttribute("nodedef") ? set.nodeDef(ng->attribute("nodedef")) : nullptr;
        checkNodes(set, *ng, nd, &root);
    }
}

// Every variant of every supplemental node has exactly one nodegraph, named by the seed's convention, for
// all targets, and every input of the nodedef reaches it.
inline void checkSupplementalCoverage(const LibrarySet& set) {
    std::size_t variants = 0;
    for (const std::string& node : supplementalNodes()) {
        std::vector<const NodeDef*> defs = set.nodeDefsFor(node);
        CAPTURE(node);
        CHECK(!defs.empty());
        for (const NodeDef* nd : defs) {
            ++variants;
            CAPTURE(nd->name);
            // An instance setting every input with the nodedef's types resolves to exactly this variant
            // (the FA variants differ from the others only in their parameters' types).
            Element probe = makeElement(node, "probe");
            probe.setAttribute("type", set.outputType(*nd));
            for (const PortDef& in : set.allInputs(*nd)) {
                Element input = makeElement("input", in.name);
                input.setAttribute("type", in.type);
                probe.addChild(std::move(input));
            }
            NodeDefResolution resolved = set.resolveNodeDef(probe);
            REQUIRE_MESSAGE(resolved.nodedef, resolved.message);
            CHECK(resolved.nodedef == nd);

            // Native implementations for some targets (a CPU kernel, say) may exist beside it; the graph
            // is the one that serves every other target.
            const ImplementationDef* impl = nullptr;
            for (const ImplementationDef* candidate : set.implementationsOf(nd->name)) {
                if (candidate->kind != ImplementationDef::Kind::NodeGraph) continue;
                CHECK_MESSAGE(impl == nullptr, "a second nodegraph " << candidate->name);
                impl = candidate;
            }
            REQUIRE_MESSAGE(impl, "a nodegraph implements it");
            CHECK(impl->name == "NG_" + nd->name.substr(3));
            CHECK(impl->target.empty());
            // Every input of the current interface reaches the graph (frame inputs, upaxis, blend,
            // operationorder, lumacoeffs were added or changed since the seed).
            std::set<std::string> used;
            for (const Element* node : impl->element->childElements())
                for (const Element* in : node->childElements("input"))
                    if (in->hasAttribute("interfacename")) used.insert(std::string(in->attribute("interfacename")));
            for (const PortDef& in : set.allInputs(*nd)) CHECK_MESSAGE(used.count(in.name), in.name << " is unused");
        }
    }
    // The official stdlib has 61 variants of these twelve nodes.
    CHECK(variants == 61);
    // extract is native now: no graph of ours (or anyone's) implements it.
    for (const ImplementationDef* impl : set.implementationsOf("ND_extract_color3"))
        CHECK(impl->kind != ImplementationDef::Kind::NodeGraph);
}

// No definition is given twice and nothing failed to load.
inline void checkCleanLoad(const LibrarySet& set) {
    for (const DuplicateDefinition& d : set.duplicates())
        FAIL_CHECK(d.name << " is defined at " << d.winner.str() << " and again at " << d.loser.str());
    for (const Diagnostic& d : set.diagnostics())
        CHECK_MESSAGE(d.severity == Severity::Note, formatDiagnostic(d));
}

}  // namespace mxkit::test
