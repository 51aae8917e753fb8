#include "mxkit/diff/kinds.h"

namespace mxkit::diff {

const std::vector<ChangeKind>& allChangeKinds() {
    static const std::vector<ChangeKind> kinds = {
        {"nodedef-removed", "A nodedef of OLD is not in NEW.", "Breaking: its nodes no longer resolve."},
        {"nodedef-added", "A nodedef of NEW is not in OLD.", "Compatible."},
        {"nodedef-renamed",
         "A nodedef of OLD is in NEW under another name: same node, inputs, outputs and implementations.",
         "Breaking: nodes naming it by nodedef= no longer resolve."},
        {"input-removed", "An input of a nodedef is gone.", "Breaking: nodes setting it no longer resolve."},
        {"input-added", "A nodedef gains an input.", "Breaking when it has no default value, else compatible."},
        {"input-renamed", "An input is in NEW under another name, with the same type, default and position.",
         "Breaking: nodes setting the old name no longer resolve."},
        {"input-type-changed", "An input's type changes.", "Breaking."},
        {"input-default-changed", "An input's default value (or defaultgeomprop) changes.",
         "Look: nodes leaving it unset render differently."},
        {"input-enum-changed", "An input's enum choices change.",
         "Compatible when choices are only appended, else look."},
        {"output-removed", "An output of a nodedef is gone.", "Breaking."},
        {"output-added", "A nodedef gains an output.",
         "Breaking when its nodes change type (one output to multioutput), else compatible."},
        {"output-type-changed", "An output's type changes.", "Breaking: its nodes change type."},
        {"version-changed", "A nodedef's version changes.",
         "Breaking, unless an unversioned nodedef gains a version as the default version."},
        {"default-version-moved", "Another nodedef of the node is the default version.",
         "Look: unversioned nodes resolve to another nodedef."},
        {"inherit-changed", "The nodedef a nodedef inherits from changes.", "Look."},
        {"nodegroup-changed", "A nodedef's nodegroup changes.", "Compatible."},
        {"implementation-removed", "A nodedef loses its implementation for a target.",
         "Breaking: documents using it no longer render on that target."},
        {"implementation-added", "A nodedef gains an implementation for a target.", "Compatible."},
        {"typedef-changed", "A typedef is removed, added or changes its members.",
         "Breaking when removed or changed, compatible when added."},
        {"look-changed", "Evaluating the nodedef in OLD and NEW at the same sample points gives different values.",
         "Look; breaking in the exit code when above --max-look-delta."},
    };
    return kinds;
}

}  // namespace mxkit::diff
