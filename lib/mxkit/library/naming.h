#pragma once
// The naming convention of the MaterialX Supplement for definitions, as mxkit reads it (docs/libraries.md,
// "Naming baseline"):
//
//   nodedef         ND_<node>[_<inputtype>]_<outputtype>[_<target>][_<version>]
//   implementation  IM_<node>[_<inputtype>]_<outputtype>[_<target>][_<version>]
//   nodegraph       NG_<node>[_<inputtype>]_<outputtype>[_<target>][_<version>]
//
// Precisely, a name follows the convention when it is one of conventionalNames(): the prefix, the node name,
// then a type part, then optionally "_<target>" (when a target is given), then optionally "_<version>" with
// the version's dots removed ("1.0.0" -> "_100", when a version is given). The type part is
//   - one output:      <outputtype>, or <inputtype>_<outputtype> for any one of the input types;
//   - several outputs: <inputtype> for any one input type (the outputs are told apart by name, as in
//                      ND_separate3_color3); and when all outputs share one type T also T and <inputtype>_T;
//   - no outputs:      nothing (the name is prefix + node).
// Types are matched exactly as spelled (BSDF is not bsdf). Official names outside this are kept for
// compatibility and listed in libraries/naming_exceptions.txt.

#include <set>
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
};

// "ND_", "IM_" or "NG_".
std::string_view definitionPrefix(DefinitionKind kind);

// Every name the convention allows for this signature.
std::set<std::string> conventionalNames(DefinitionKind kind, const DefinitionSignature& signature);

bool followsNamingConvention(DefinitionKind kind, std::string_view name, const DefinitionSignature& signature);

}  // namespace mxkit
