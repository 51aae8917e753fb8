#pragma once
// The naming convention of the MaterialX Supplement for definitions, as mxkit reads it (docs/libraries.md,
// "Naming baseline"):
//
//   nodedef         ND_<node>[_<inputtype>]_<outputtype>[_<target>][_<version>]
//   implementation  IM_<node>[_<inputtype>]_<outputtype>[_<target>][_<version>]
//   nodegraph       NG_<node>[_<inputtype>]_<outputtype>[_<target>][_<version>]
//
// read with the latitude the official libraries establish and documents depend on:
//   - a type token may carry qualifier capitals and digits that tell variants apart (ND_add_color3FA,
//     ND_ifgreater_floatI, ND_rotate3d_vector3M4); types match case-insensitively (ND_mix_bsdf for BSDF);
//   - the type part may name an input type alone (ND_dotproduct_vector3, whose output is a float), the
//     common output type of a multi-output node, or, for a node's only definition, be left out
//     (ND_surfacematerial);
//   - the version may be written with its dots dropped or turned into underscores (_100, _1_0_0), or by its
//     leading components (_1_0 for 1.0.0).
// What stays outside it: a wrong or doubled prefix (IMP_, NG_NG_), a node part that is not the node
// (ND_logical_and for node "and"), a type token that is no type of the definition (ND_add_boolean4), a
// target or version in the wrong place. Official names outside it are kept for compatibility and listed in
// libraries/naming_exceptions.txt.

#include <string>
#include <string_view>
#include <vector>

namespace mxkit {

enum class DefinitionKind { NodeDef, Implementation, NodeGraph };

struct DefinitionSignature {
    std::string node;
    std::vector<std::string> outputTypes;  // in order; several for a multi-output node
    std::vector<std::string> inputTypes;   // any order, duplicates allowed
    std::string target;                    // empty when none
    std::string version;                   // empty when none
    bool onlyDefinition = false;           // the node's only nodedef: the type part may be left out
};

// "ND_", "IM_" or "NG_".
std::string_view definitionPrefix(DefinitionKind kind);

bool followsNamingConvention(DefinitionKind kind, std::string_view name, const DefinitionSignature& signature);

// The name the convention gives by default: prefix, node, output type (the first input type for a
// multi-output node with mixed output types), target, version without dots.
std::string conventionalName(DefinitionKind kind, const DefinitionSignature& signature);

}  // namespace mxkit
