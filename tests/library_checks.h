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

// Every nodegraph that names a nodedef implements it faithfully: the nodedef exists, the graph's outputs
// are the nodedef's (names and types), every interfacename names a nodedef input of the same type, every
// node inside resolves to a nodedef, and every nodename connection names a sibling delivering that type.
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

        for (const Element* node : ng->childElements()) {
            if (node->category == "output" || node->category == "input") continue;
            std::string nodeName(node->name());
            CAPTURE(nodeName);
            NodeDefResolution r = set.resolveNodeDef(*node);
            CHECK_MESSAGE(r.nodedef, r.message);
            for (const Element* in : node->childElements("input")) {
                std::string inputName(in->name());
                CAPTURE(inputName);
                if (in->hasAttribute("interfacename")) {
                    const PortDef* port = set.findInput(*nd, in->attribute("interfacename"));
                    REQUIRE_MESSAGE(port, "interfacename names an input of the nodedef");
                    CHECK(port->type == in->type());
                }
                if (in->hasAttribute("nodename")) {
                    const Element* source = ng->findChild(in->attribute("nodename"));
                    REQUIRE_MESSAGE(source, "nodename names a node of the same graph");
                    CHECK(deliveredType(set, *source, in->attribute("output")) == in->type());
                }
            }
        }
        for (const Element* out : ng->childElements("output")) {
            const Element* source = ng->findChild(out->attribute("nodename"));
            REQUIRE(source);
            CHECK(deliveredType(set, *source, out->attribute("output")) == out->type());
        }
    }
}

// Every variant of every supplemental node has a nodegraph named by the seed's convention, and nothing
// else claims to implement it.
inline void checkSupplementalCoverage(const LibrarySet& set) {
    std::size_t variants = 0;
    for (const std::string& node : supplementalNodes()) {
        std::vector<const NodeDef*> defs = set.nodeDefsFor(node);
        CAPTURE(node);
        CHECK(!defs.empty());
        for (const NodeDef* nd : defs) {
            ++variants;
            CAPTURE(nd->name);
            const ImplementationDef* impl = set.implementationFor(nd->name, "");
            REQUIRE(impl);
            CHECK(impl->kind == ImplementationDef::Kind::NodeGraph);
            CHECK(impl->name == "NG_" + nd->name.substr(3));
            CHECK(set.implementationsOf(nd->name).size() == 1);
        }
    }
    // The official stdlib has 61 variants of these twelve nodes.
    CHECK(variants == 61);
    CHECK(set.implementationsOf("ND_extract_color3").empty());
}

// No definition is given twice and nothing failed to load.
inline void checkCleanLoad(const LibrarySet& set) {
    for (const DuplicateDefinition& d : set.duplicates())
        FAIL_CHECK(d.name << " is defined at " << d.winner.str() << " and again at " << d.loser.str());
    for (const Diagnostic& d : set.diagnostics())
        CHECK_MESSAGE(d.severity == Severity::Note, formatDiagnostic(d));
}

}  // namespace mxkit::test
