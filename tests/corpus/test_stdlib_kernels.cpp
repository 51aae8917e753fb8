// Every nodedef of the official stdlib in the node groups that have CPU kernels (math, channel, conditional,
// organization, application) has a kernel, and that kernel runs on the nodedef's own port layout and default
// values, writing every component of every output. (Values are checked by the unit tests, by hand; this
// test catches a variant whose port sizes a kernel does not expect.)
#include <doctest/doctest.h>

#include <set>
#include <string>

#include "../unit/kernel_harness.h"
#include "corpus.h"
#include "mxkit/io/reader.h"

using namespace mxkit;

namespace {

// Components of a numeric type; 0 for strings and filenames; -1 for types without a register (shaders).
int componentsOf(std::string_view type) {
    if (type == "float" || type == "integer" || type == "boolean") return 1;
    if (type == "vector2") return 2;
    if (type == "color3" || type == "vector3") return 3;
    if (type == "color4" || type == "vector4") return 4;
    if (type == "matrix33") return 9;
    if (type == "matrix44") return 16;
    if (type == "string" || type == "filename") return 0;
    return -1;
}

std::vector<float> parseValue(std::string_view text, int components) {
    std::vector<float> v;
    if (text == "true") return {1.0f};
    if (text == "false") return {0.0f};
    std::string s(text);
    for (char& c : s)
        if (c == ',') c = ' ';
    std::size_t pos = 0;
    while (pos < s.size()) {
        std::size_t used = 0;
        try {
            v.push_back(std::stof(s.substr(pos), &used));
        } catch (...) {
            break;
        }
        pos += used;
    }
    if (static_cast<int>(v.size()) != components) v.assign(static_cast<std::size_t>(components), 0.0f);
    return v;
}

// The kernel a nodedef's <implementation target="cpu"> names: mx_<node>.
std::string kernelFor(const Element& nodedef) {
    return "mx_" + std::string(nodedef.attribute("node"));
}

}  // namespace

TEST_CASE("every stdlib math/channel/conditional/organization/application nodedef has a working kernel") {
    ReadResult read = readDocumentFromFile(corpusRoot() / "materialx/libraries/stdlib/stdlib_defs.mtlx");
    REQUIRE(read.document);
    const std::set<std::string> groups = {"math", "channel", "conditional", "organization", "application"};
    // Nodegraphs in the official library (stdlib_ng.mtlx), or image sampling: no kernel of their own.
    const std::set<std::string> withoutKernel = {"separate2", "separate3", "separate4", "safepower", "place2d",
                                                 "hextilednormalmap"};
    int ran = 0;
    for (const Element* nodedef : read.document->root.childElements("nodedef")) {
        if (!groups.count(std::string(nodedef->attribute("nodegroup")))) continue;
        if (withoutKernel.count(std::string(nodedef->attribute("node")))) continue;
        CAPTURE(std::string(nodedef->name()));
        std::vector<kernel_test::Input> inputs;
        std::vector<int> outputs;
        bool numeric = true;
        for (const Element* port : nodedef->childElements()) {
            const int n = componentsOf(port->type());
            if (port->category == "input") {
                if (n < 0) numeric = false;
                else if (n == 0) inputs.push_back(kernel_test::Input::string(std::string(port->attribute("value"))));
                else inputs.emplace_back(std::vector<std::vector<float>>{parseValue(port->attribute("value"), n)});
            } else if (port->category == "output") {
                if (n <= 0) numeric = false;
                outputs.push_back(n);
            }
        }
        if (!numeric) continue;  // dot of strings and shaders: nothing in registers
        const std::string function = kernelFor(*nodedef);
        REQUIRE_MESSAGE(mxkit::eval::findKernel(function), "no kernel " << function);
        kernel_test::Result r = kernel_test::run(function.c_str(), inputs, outputs, 2);
        for (std::size_t o = 0; o < outputs.size(); ++o)
            for (int lane = 0; lane < 2; ++lane)
                for (float v : r.lane(lane, static_cast<int>(o))) CHECK(v != -12345.0f);  // the harness's fill
        ++ran;
    }
    CHECK(ran > 400);
    MESSAGE("ran " << ran << " stdlib nodedefs through their kernels");
}
