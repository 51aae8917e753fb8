// naming/nodedef: a nodedef name that breaks the ND_<node>[_<inputtype>]_<outputtype> convention.
#include "naming_rules.h"

namespace mxkit::lint {
namespace {

void check(const LintContext& context, Findings& findings) { naming::checkNames(context, findings, DefinitionKind::NodeDef); }

const RuleRegistration registration{{
    "naming/nodedef", Severity::Warning,
    "A nodedef's name does not follow the ND_ naming convention",
    "Reports a nodedef whose name is not ND_<node>[_<inputtype>]_<outputtype>[_<target>][_<version>] for its node, "
    "types, target and version, read with the latitude the official libraries establish (qualifier capitals "
    "after a type such as ND_add_color3FA, types in any case, an input type alone such as ND_dotproduct_vector3, "
    "a node's only definition without its type). Names in libraries/naming_exceptions.txt are accepted. The "
    "message gives the conventional name.",
    "Tools and people find definitions by name: a wrong prefix, a node part that is not the node or a type "
    "token that is no type of the definition (a copy-and-paste slip) makes the library harder to search and "
    "invites clashes with the names MaterialX would give.",
    R"xml(<nodedef name="ND_logical_and" node="and"> <output name="out" type="boolean"/> </nodedef>)xml",
    "Rename it to the conventional name (mxlint --fix renames it and updates every nodedef=/inherit= reference "
    "in the library folder).",
    check}};

}  // namespace
}  // namespace mxkit::lint
