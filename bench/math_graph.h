#pragma once
// The benchmarks' 40-node float math graph on the texture coordinate, as a MaterialX document and as the
// same arithmetic written by hand (shared by eval_math_graph.cpp and bake_math_graph.cpp).
#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/core.h>

namespace mathgraph {

// The graph, node by node: category, first input (a node or "u"/"v"), second input (a node or a number).
struct Op {
    const char* category;
    const char* in1;
    const char* in2;
};
inline const Op kOps[] = {
    {"multiply", "u", "3.1"},  {"sin", "n0", ""},         {"add", "v", "0.25"},      {"multiply", "n1", "n2"},
    {"clamp", "n3", ""},       {"subtract", "n4", "0.5"}, {"absval", "n5", ""},      {"multiply", "n6", "2.0"},
    {"cos", "n7", ""},         {"add", "n8", "n4"},       {"max", "n9", "0.1"},      {"divide", "n10", "n3"},
    {"min", "n11", "4.0"},     {"sqrt", "n12", ""},       {"multiply", "n13", "u"},  {"add", "n14", "v"},
    {"sin", "n15", ""},        {"multiply", "n16", "n16"}, {"subtract", "n17", "n13"}, {"absval", "n18", ""},
    {"add", "n19", "0.5"},     {"multiply", "n20", "n9"},  {"clamp", "n21", ""},      {"cos", "n22", ""},
    {"multiply", "n23", "1.7"}, {"add", "n24", "n22"},    {"max", "n25", "n5"},      {"min", "n26", "n20"},
    {"multiply", "n27", "n27"}, {"add", "n28", "u"},      {"sin", "n29", ""},        {"subtract", "n30", "v"},
    {"multiply", "n31", "0.75"}, {"add", "n32", "n29"},   {"absval", "n33", ""},     {"sqrt", "n34", ""},
    {"multiply", "n35", "n24"}, {"add", "n36", "n12"},    {"clamp", "n37", ""},      {"multiply", "n38", "n35"},
};
constexpr int kNodes = sizeof(kOps) / sizeof(kOps[0]);

// The same graph written by hand.
inline float handWritten(float u, float v) {
    float n0 = u * 3.1f, n1 = std::sin(n0), n2 = v + 0.25f, n3 = n1 * n2;
    float n4 = std::min(std::max(n3, 0.0f), 1.0f), n5 = n4 - 0.5f, n6 = std::fabs(n5), n7 = n6 * 2.0f;
    float n8 = std::cos(n7), n9 = n8 + n4, n10 = std::max(n9, 0.1f), n11 = n10 / n3;
    float n12 = std::min(n11, 4.0f), n13 = std::sqrt(n12), n14 = n13 * u, n15 = n14 + v;
    float n16 = std::sin(n15), n17 = n16 * n16, n18 = n17 - n13, n19 = std::fabs(n18);
    float n20 = n19 + 0.5f, n21 = n20 * n9, n22 = std::min(std::max(n21, 0.0f), 1.0f), n23 = std::cos(n22);
    float n24 = n23 * 1.7f, n25 = n24 + n22, n26 = std::max(n25, n5), n27 = std::min(n26, n20);
    float n28 = n27 * n27, n29 = n28 + u, n30 = std::sin(n29), n31 = n30 - v;
    float n32 = n31 * 0.75f, n33 = n32 + n29, n34 = std::fabs(n33), n35 = std::sqrt(n34);
    float n36 = n35 * n24, n37 = n36 + n12, n38 = std::min(std::max(n37, 0.0f), 1.0f), n39 = n38 * n35;
    return n39;
}

inline std::string graphDocument() {
    std::string doc = "<?xml version=\"1.0\"?>\n<materialx version=\"1.39\">\n  <nodegraph name=\"g\">\n"
                      "    <texcoord name=\"uv\" type=\"vector2\" />\n"
                      "    <separate2 name=\"coords\" type=\"multioutput\"><input name=\"in\" type=\"vector2\" nodename=\"uv\" /></separate2>\n";
    auto port = [](const char* name, const char* ref) -> std::string {
        std::string r(ref);
        if (r == "u" || r == "v")
            return fmt::format("<input name=\"{}\" type=\"float\" nodename=\"coords\" output=\"out{}\" />", name, r == "u" ? "x" : "y");
        if (r[0] == 'n') return fmt::format("<input name=\"{}\" type=\"float\" nodename=\"{}\" />", name, r);
        return fmt::format("<input name=\"{}\" type=\"float\" value=\"{}\" />", name, r);
    };
    for (int i = 0; i < kNodes; ++i) {
        const Op& op = kOps[i];
        const std::string category(op.category);
        const bool unary = category == "sin" || category == "cos" || category == "absval" || category == "sqrt" || category == "clamp";
        doc += fmt::format("    <{} name=\"n{}\" type=\"float\">{}{}</{}>\n", op.category, i, port(unary ? "in" : "in1", op.in1),
                           *op.in2 ? port(std::string(op.category) == "clamp" ? "low" : "in2", op.in2) : "", op.category);
    }
    doc += fmt::format("    <output name=\"out\" type=\"float\" nodename=\"n{}\" />\n  </nodegraph>\n</materialx>\n", kNodes - 1);
    return doc;
}

}  // namespace mathgraph
