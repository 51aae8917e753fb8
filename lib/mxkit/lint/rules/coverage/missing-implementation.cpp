// coverage/missing-implementation: a nodedef that cannot be generated for a --target.
#include <algorithm>

#include "coverage_rules.h"
#include "mxkit/library/target_types.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) {
    if (context.targets.empty() || context.legacy) return;
    std::vector<std::string> targets = context.targets;
    std::sort(targets.begin(), targets.end());
    targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
    for (const std::string& target : targets) {
        coverage::CoverageCheck coverage(*context.definitions, target);
        std::vector<std::string> accepted = context.libraries->matchingTargets(target);
        // The document's own targetdefs first, as for every other definition.
        std::vector<std::string> unimplemented = unimplementedTypes(
            [&](std::string_view name) -> const Element* {
                const Element* e = context.definitions->element(name);
                return e && e->is("targetdef") ? e : nullptr;
            },
            target);
        for (const Element* e : context.raw->root.childElements("nodedef")) {
            const NodeDef* nodedef = context.definitions->nodeDef(coverage::qualified(context, e->name()));
            if (!nodedef) continue;
            // A nodedef restricted to other targets is not meant for this one.
            if (!nodedef->target.empty() && std::find(accepted.begin(), accepted.end(), nodedef->target) == accepted.end()) continue;
            // An output of a type the target declares it never implements (the cpu target: closures, shaders).
            if (!implementable(context.definitions->allOutputs(*nodedef), unimplemented)) continue;
            std::string missing;
            if (coverage.covered(*nodedef, &missing)) continue;
            findings.add(*e, missing == nodedef->name
                                 ? "nodedef '" + nodedef->name + "' has no implementation or nodegraph for target " + target
                                 : "nodedef '" + nodedef->name + "' is implemented by a nodegraph that uses '" + missing +
                                       "', which has no implementation for target " + target);
        }
    }
}

const RuleRegistration registration{{
    "coverage/missing-implementation", Severity::Warning,
    "A nodedef has no implementation for a --target",
    "For each target given with --target (or the configuration's targets), reports the linted file's nodedefs "
    "that have neither an implementation for the target (or a target it inherits from, through <targetdef "
    "inherit>, or for all targets) nor a nodegraph whose nodes all have one, recursively. Skipped: nodedefs "
    "restricted to other targets, and nodedefs with an output of a type the target declares it does not "
    "implement, in its targetdef's unimplementedtypes attribute (or the nearest inherited targetdef's): "
    "mxkit's cpu target lists the closure, shader and material types, so only data nodedefs need a cpu "
    "implementation. Without --target nothing is checked.",
    "A shader that uses the node cannot be generated for that target: the gap shows up in a renderer, not when "
    "the library is published.",
    R"xml(<nodedef name="ND_foo_float" node="foo"> <output name="out" type="float"/> </nodedef>   <!-- mxlint --target genglsl -->)xml",
    "Add an implementation for the target in libname/<target>/, or a nodegraph built from nodes that have one. "
    "When the target can never implement nodes of that output type, declare it on the target: <targetdef "
    "name=\"mytarget\" unimplementedtypes=\"BSDF, surfaceshader\"/>.",
    check}};

}  // namespace
}  // namespace mxkit::lint
