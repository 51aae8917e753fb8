#pragma once
// Which nodedefs a target is expected to implement.
//
// A <targetdef> may declare the output types it never implements, as a comma-separated list of type names:
//   <targetdef name="cpu" unimplementedtypes="BSDF, EDF, VDF, surfaceshader, ..., material" />
// mxkit's cpu target evaluates data, so it lists the closure, shader and material types
// (libraries/targets/targets_defs.mtlx); a studio's target can declare the same. A nodedef with an output of
// a listed type needs no implementation for that target: coverage/missing-implementation skips it, and
// tools/libgen's @implementations generates none for it. A target without the attribute takes the
// declaration of the nearest target it inherits from (<targetdef inherit>) that has one.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/library/library.h"
#include "mxkit/model/element.h"

namespace mxkit {

inline constexpr std::string_view kUnimplementedTypesAttribute = "unimplementedtypes";

// The types a target leaves unimplemented, walking its inherit chain; `targetDef` finds a <targetdef> by
// name (null when there is none). Empty when no targetdef on the chain declares any.
std::vector<std::string> unimplementedTypes(const std::function<const Element*(std::string_view)>& targetDef,
                                            std::string_view target);
// The same over a library set's targetdefs.
std::vector<std::string> unimplementedTypes(const LibrarySet& libraries, std::string_view target);

// Whether a nodedef with these outputs (inherited ones counted: LibrarySet::allOutputs) can be implemented
// for the target: none of them has a type the target leaves unimplemented. `unimplemented` is what
// unimplementedTypes() gave for the target.
bool implementable(const std::vector<PortDef>& outputs, const std::vector<std::string>& unimplemented);
// The same for the <output>s of a nodedef element itself (for a nodedef that inherits its outputs, pass
// LibrarySet::allOutputs to the form above).
bool implementable(const Element& nodedef, const std::vector<std::string>& unimplemented);

}  // namespace mxkit
