// naming/nodegraph: a nodegraph that implements a nodedef and whose name breaks the NG_ convention.
#include "naming_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) { naming::checkNames(context, findings, DefinitionKind::NodeGraph); }

const RuleRegistration registration{{
    "naming/nodegraph", Severity::Warning,
    "A nodegraph implementing a nodedef does not follow the NG_ naming convention",
    "Reports a nodegraph with a nodedef attribute whose name neither follows "
    "NG_<node>[_<inputtype>]_<outputtype>[_<target>][_<version>] nor is its nodedef's name with ND_ replaced by "
    "NG_ (optionally followed by _<target>). Nodegraphs without a nodedef (compound graphs in documents) may be "
    "named anything.",
    "The name is how a reader pairs a functional graph with its nodedef; NG_NG_ or a node part that is not the "
    "node breaks that pairing.",
    R"xml(<nodegraph name="NG_NG_add_float" nodedef="ND_add_float"> ... </nodegraph>)xml",
    "Rename it to its nodedef's name with NG_ for ND_ (mxlint --fix renames it and updates the nodegraph= "
    "references of implementations).",
    check}};

}  // namespace
}  // namespace mxkit::lint
