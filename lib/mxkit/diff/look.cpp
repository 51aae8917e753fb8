#include "mxkit/diff/look.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>

#include <fmt/core.h>

#include "mxkit/diff/content.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/kernel.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/eval/runtime.h"
#include "mxkit/model/value.h"

namespace mxkit::diff {
namespace {

constexpr int kGrid = 8;  // kGrid * kGrid sample points, one batch
static_assert(kGrid * kGrid <= eval::kBatchSize);

std::vector<eval::EvalPoint> samplePoints(std::uint32_t seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::vector<eval::EvalPoint> points;
    for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i) {
            eval::EvalPoint p;
            p.uv = {(i + 0.5f) / kGrid, (j + 0.5f) / kGrid};
            p.position = std::array<float, 3>{unit(random), unit(random), unit(random)};
            std::array<float, 3> n{unit(random), unit(random), unit(random) + 2.0f};  // z > 0: never zero length
            float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            p.normal = {n[0] / length, n[1] / length, n[2] / length};
            points.push_back(p);
        }
    return points;
}

// The range of a component of a ui attribute pair, else [0, 1].
std::pair<float, float> rangeOf(const Element& input, std::string_view type, std::size_t component, const TypeTable& types) {
    auto bound = [&](std::string_view soft, std::string_view hard, float fallback) {
        std::string_view text = input.hasAttribute(soft) ? input.attribute(soft) : input.attribute(hard);
        if (text.empty()) return fallback;
        ValueResult v = parseValue(type, text, &types);
        if (!v) return fallback;
        if (component < v.value->floats.size()) return v.value->floats[component];
        if (component < v.value->integers.size()) return float(v.value->integers[component]);
        return fallback;
    };
    float lo = bound("uisoftmin", "uimin", 0.0f), hi = bound("uisoftmax", "uimax", type == "integer" ? 10.0f : 1.0f);
    if (hi < lo) std::swap(lo, hi);
    return {lo, hi};
}

std::string_view implementationKind(const ImplementationDef* impl) {
    return !impl ? "none" : impl->kind == ImplementationDef::Kind::NodeGraph ? "nodegraph" : "implementation";
}

// What the cpu implementation of a nodedef is, as content: two versions with the same key compute alike.
std::string cpuImplementationKey(const LibrarySet& set, const NodeDef& nd) {
    const ImplementationDef* impl = set.implementationFor(nd.name, "cpu");
    if (!impl) return "none";
    return std::string(implementationKind(impl)) + contentKey(*impl->element, {"name", "nodedef"});
}

// Whether the default of some input differs between the two versions (as written, after normalising).
bool defaultsDiffer(const LibrarySet& os, const NodeDef& o, const LibrarySet& ns, const NodeDef& n) {
    std::map<std::string, std::string> oldDefaults;
    for (const PortDef& p : os.allInputs(o)) oldDefaults[p.name] = contentKey(*p.element, {"doc", "uiname", "uifolder"});
    for (const PortDef& p : ns.allInputs(n)) {
        auto it = oldDefaults.find(p.name);
        if (it != oldDefaults.end() && it->second != contentKey(*p.element, {"doc", "uiname", "uifolder"})) return true;
    }
    return false;
}

// The node categories a nodegraph's nodes use.
std::set<std::string> categoriesUsed(const Element& graph) {
    std::set<std::string> out;
    for (const Element& child : graph.children)
        if (child.isElement() && !child.is("input") && !child.is("output") && !child.is("token")) out.insert(child.category);
    return out;
}

// The evaluator's view of one version, refusing a native kernel for a nodedef whose inputs differ from those
// of the nodedef the kernel was written for (the embedded library's of that name): a kernel takes its inputs
// by position, and a 1.38 nodedef with fewer inputs would hand it ports it does not have.
class KernelSafeLookup : public eval::DefinitionLookup {
public:
    KernelSafeLookup(const Document& document, const LibraryVersion& version)
        : inner_(document, version.evaluation), kernels_(version.embedded) {}
    const Element* nodedefFor(const Element& node, std::string& why) const override { return inner_.nodedefFor(node, why); }
    const Element* nodedefIn(const Element& node, std::string_view ns, std::string& why) const override {
        return inner_.nodedefIn(node, ns, why);
    }
    const Element* findNodeDef(std::string_view name) const override { return inner_.findNodeDef(name); }
    eval::NodeDefPorts portsOf(const Element& nodedef) const override { return inner_.portsOf(nodedef); }
    const TypeTable* types() const override { return inner_.types(); }
    const Element* findGeomPropDef(std::string_view name) const override { return inner_.findGeomPropDef(name); }
    std::string_view namespaceOf(const Element& topLevel) const override { return inner_.namespaceOf(topLevel); }
    std::optional<eval::Implementation> implementationFor(const Element& nodedef, std::string_view target) const override {
        std::optional<eval::Implementation> impl = inner_.implementationFor(nodedef, target);
        if (!impl || impl->nodegraph) return impl;
        const NodeDef* written = kernels_.nodeDef(nodedef.name());
        if (!written || written->element == &nodedef) return impl;
        std::vector<std::string> expected, given;
        for (const PortDef& p : kernels_.allInputs(*written))
            if (p.element->is("input")) expected.push_back(p.name + ":" + p.type);
        for (const Element* input : inner_.inputsOf(nodedef)) given.push_back(std::string(input->name()) + ":" + std::string(input->type()));
        if (expected == given) return impl;
        refused_ = std::string(nodedef.name());
        return std::nullopt;
    }
    // The last nodedef refused, empty when none was.
    const std::string& refused() const { return refused_; }

private:
    eval::LibraryLookup inner_;
    const LibrarySet& kernels_;
    mutable std::string refused_;
};

struct Evaluated {
    std::vector<eval::ProgramOutput> outputs;
    std::vector<std::vector<float>> values;  // per output: components * points, component-major
    std::string problem;                     // why it could not be evaluated
};

Evaluated evaluate(const LibraryVersion& version, const NodeDef& nd, const std::string& type, const InputValues& values,
                   const std::vector<eval::EvalPoint>& points) {
    Evaluated out;
    std::optional<eval::Program> program = compileProbe(version, nd, type, values, out.problem);
    if (!program) return out;
    eval::Runtime runtime(*program);
    eval::GeometryBuffers buffers;
    int count = buffers.fill(points.data(), int(points.size()));
    eval::GeometryBatch batch = buffers.batch();
    runtime.run(batch, count);
    out.outputs = program->outputs;
    for (std::size_t o = 0; o < program->outputs.size(); ++o) {
        const float* data = runtime.output(o);
        std::vector<float> v;
        for (int c = 0; c < runtime.outputComponents(o); ++c)
            for (int i = 0; i < count; ++i) v.push_back(data[c * eval::kBatchSize + i]);
        out.values.push_back(std::move(v));
    }
    return out;
}

// The largest difference between two runs of one output; infinite when only one side is not a number.
double largestDifference(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
    double delta = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        bool na = std::isnan(a[i]), nb = std::isnan(b[i]);
        if (na || nb) {
            if (na != nb) return std::numeric_limits<double>::infinity();
            continue;
        }
        delta = std::max(delta, std::abs(double(a[i]) - double(b[i])));
    }
    return delta;
}

}  // namespace

std::optional<eval::Program> compileProbe(const LibraryVersion& version, const NodeDef& nd, const std::string& type,
                                          const InputValues& values, std::string& problem) {
    Document doc;
    doc.file = std::make_shared<std::string>(version.label + "#" + nd.name);
    doc.root = makeElement("materialx");
    doc.root.setAttribute("version", "1.39");
    Element node = makeElement(nd.node, "probe");
    node.setAttribute("type", type);
    node.setAttribute("nodedef", nd.name);
    for (const auto& [name, value] : values) {
        const PortDef* input = version.evaluation.findInput(nd, name);
        if (!input) continue;
        Element in = makeElement("input", name);
        in.setAttribute("type", input->type);
        in.setAttribute("value", value);
        node.addChild(std::move(in));
    }
    doc.root.addChild(std::move(node));

    KernelSafeLookup lookup(doc, version);
    eval::CompileResult compiled = eval::compile(doc, "probe", "", lookup);
    if (compiled.program) return std::move(compiled.program);
    if (!lookup.refused().empty()) {
        problem = "the native kernel of " + lookup.refused() + " takes other inputs than its nodedef there declares";
        return std::nullopt;
    }
    for (const Diagnostic& d : compiled.diagnostics)
        if (d.severity == Severity::Error) {
            problem = d.message;
            return std::nullopt;
        }
    problem = "it does not compile";
    return std::nullopt;
}

std::vector<InputValues> sampleInputValues(const LibrarySet& set, const NodeDef& nodedef, const LookOptions& options) {
    std::vector<InputValues> sets(1);  // set 0: the defaults
    std::mt19937 random(options.seed);
    for (int s = 0; s < options.randomInputSets; ++s) {
        InputValues values;
        for (const PortDef& p : set.allInputs(nodedef)) {
            const Element& input = *p.element;
            if (!input.is("input") || input.hasAttribute("defaultgeomprop") || input.hasAttribute("enum")) continue;
            std::size_t components = 0;
            if (p.type == "float" || p.type == "integer" || p.type == "boolean") components = 1;
            else if (p.type == "color3" || p.type == "vector3") components = 3;
            else if (p.type == "color4" || p.type == "vector4") components = 4;
            else if (p.type == "vector2") components = 2;
            if (components == 0) continue;  // strings, filenames, matrices, custom types keep their defaults
            std::string text;
            for (std::size_t c = 0; c < components; ++c) {
                auto [lo, hi] = rangeOf(input, p.type, c, set.types());
                std::string part;
                if (p.type == "boolean") part = std::uniform_int_distribution<int>(0, 1)(random) ? "true" : "false";
                else if (p.type == "integer") part = std::to_string(std::uniform_int_distribution<int>(int(std::ceil(lo)), int(std::floor(hi)))(random));
                else part = fmt::format("{:.6g}", std::uniform_real_distribution<float>(lo, hi)(random));
                text += (c ? "," : "") + part;
            }
            values.emplace_back(p.name, text);
        }
        sets.push_back(std::move(values));
    }
    return sets;
}

LookDiff compareLooks(const LibraryVersion& oldVersion, const LibraryVersion& newVersion, const InterfaceDiff& interface,
                      const LookOptions& options) {
    LookDiff result;
    const LibrarySet& os = oldVersion.evaluation;
    const LibrarySet& ns = newVersion.evaluation;

    // Changed nodedefs, then the node categories whose graphs use a changed node, until nothing more changes.
    std::set<std::string> changed, changedNodes;
    for (const auto& [newName, oldName] : interface.matched) {
        const NodeDef* n = ns.nodeDef(newName);
        const NodeDef* o = os.nodeDef(oldName);
        if (!n || !o) continue;
        if (cpuImplementationKey(os, *o) != cpuImplementationKey(ns, *n) || defaultsDiffer(os, *o, ns, *n)) {
            changed.insert(newName);
            changedNodes.insert(n->node);
        }
    }
    for (bool grew = true; grew;) {
        grew = false;
        for (const auto& [newName, oldName] : interface.matched) {
            if (changed.count(newName)) continue;
            const NodeDef* n = ns.nodeDef(newName);
            const ImplementationDef* impl = n ? ns.implementationFor(newName, "cpu") : nullptr;
            if (!impl || impl->kind != ImplementationDef::Kind::NodeGraph) continue;
            std::set<std::string> used = categoriesUsed(*impl->element);
            if (std::any_of(used.begin(), used.end(), [&](const std::string& c) { return changedNodes.count(c) > 0; })) {
                changed.insert(newName);
                changedNodes.insert(n->node);
                grew = true;
            }
        }
    }

    const std::vector<eval::EvalPoint> points = samplePoints(options.seed);
    for (const std::string& newName : changed) {
        const NodeDef& n = *ns.nodeDef(newName);
        const NodeDef& o = *os.nodeDef(interface.matched.at(newName));
        std::string type = ns.outputType(n);
        if (type != os.outputType(o)) continue;  // an interface change already says so; values are not comparable
        bool evaluable = true;
        for (const PortDef& out : ns.allOutputs(n)) evaluable = evaluable && eval::registerComponents(out.type) > 0;
        if (!evaluable) continue;  // closures and strings have no values to compare
        std::map<std::string, double> deltas;
        std::map<std::string, InputValues> largestAt;
        bool failed = false;
        for (const auto& values : sampleInputValues(ns, n, options)) {
            // The same values on both sides: inputs OLD lacks or types differently are left to their default.
            InputValues shared;
            for (const auto& v : values) {
                const PortDef* op = os.findInput(o, v.first);
                if (op && op->type == ns.findInput(n, v.first)->type) shared.push_back(v);
            }
            Evaluated before = evaluate(oldVersion, o, type, shared, points);
            Evaluated after = evaluate(newVersion, n, type, shared, points);
            if (!before.problem.empty() || !after.problem.empty()) {
                Diagnostic d;
                d.severity = Severity::Note;
                d.code = "diff/not-evaluated";
                d.message = fmt::format("{} is not compared by evaluation: in {} {}", newName,
                                        before.problem.empty() ? newVersion.label : oldVersion.label,
                                        before.problem.empty() ? after.problem : before.problem);
                d.location = newVersion.shown(n.element->location);
                result.notes.push_back(std::move(d));
                failed = true;
                break;
            }
            for (std::size_t i = 0; i < after.outputs.size() && i < before.outputs.size(); ++i) {
                double& d = deltas[after.outputs[i].name];
                double here = largestDifference(before.values[i], after.values[i]);
                if (here > d || !largestAt.count(after.outputs[i].name)) largestAt[after.outputs[i].name] = shared;
                d = std::max(d, here);
            }
        }
        if (failed) continue;
        ++result.evaluated;
        for (const auto& [output, delta] : deltas) {
            if (!(delta > options.tolerance)) continue;
            const Element* port = nullptr;  // allOutputs gives a copy: keep the element, not a pointer into it
            for (const PortDef& p : ns.allOutputs(n))
                if (p.name == output) port = p.element;
            Change c;
            c.kind = "look-changed";
            c.impact = Impact::Look;
            c.nodedef = newName;
            c.element = newName + "/" + output;
            c.location = newVersion.shown((port ? port : n.element)->location);
            c.lookDelta = delta;
            c.message = fmt::format("output '{}' of {} evaluates differently in {} and {}", output, newName,
                                    oldVersion.label, newVersion.label);
            result.largestAt[c.element] = largestAt[output];
            result.changes.push_back(std::move(c));
        }
    }
    sortChanges(result.changes);
    return result;
}

}  // namespace mxkit::diff
