// naming/implementation: an implementation name that breaks the IM_ convention.
#include "naming_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) { naming::checkNames(context, findings, DefinitionKind::Implementation); }

const RuleRegistration registration{{
    "naming/implementation", Severity::Warning,
    "An implementation's name does not follow the IM_ naming convention",
    "Reports an implementation whose name neither follows IM_<node>[_<inputtype>]_<outputtype>[_<target>][_<version>] "
    "for its nodedef's node and types and its own target, nor is its nodedef's name with ND_ replaced by IM_ "
    "(optionally followed by _<target>), as the official libraries name them. Implementations whose nodedef is "
    "not found are left to coverage/orphan-implementation.",
    "A wrong or doubled prefix (IMP_, IMPL_) or a stale node part (an implementation kept under the name of a "
    "node that was renamed) hides which nodedef it implements.",
    R"xml(<implementation name="IMPL_add_float_genglsl" nodedef="ND_add_float" target="genglsl"/>)xml",
    "Rename it to its nodedef's name with IM_ for ND_ and the target appended (mxlint --fix does it).",
    check}};

}  // namespace
}  // namespace mxkit::lint
