#pragma once
// Look changes: a nodedef whose implementation or defaults differ between two versions is evaluated in
// both, at the same sample points with the same input values, and the largest difference per output is
// reported.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "mxkit/diff/change.h"
#include "mxkit/diff/interface.h"
#include "mxkit/diff/version.h"
#include "mxkit/eval/program.h"
#include "mxkit/model/diagnostic.h"

namespace mxkit::diff {

struct LookOptions {
    std::uint32_t seed = 1;   // for the random input values and sample points
    int randomInputSets = 7;  // sets of random input values besides the defaults (a boolean is then both ways with odds 63 in 64)
    double tolerance = 1e-6;  // differences up to this are rounding, not a change
};

using InputValues = std::vector<std::pair<std::string, std::string>>;  // input name, value as written

// The values the nodedef's inputs take in one evaluation: the defaults (set 0), then random values
// within each input's ui range (uisoftmin/uisoftmax, else uimin/uimax, else 0..1); inputs with a
// defaultgeomprop, strings, filenames and matrices keep their defaults.
std::vector<InputValues> sampleInputValues(const LibrarySet& set, const NodeDef& nodedef, const LookOptions& options);

// The nodedef as one node of type `type` with these input values, compiled for the cpu in `version` (its
// own definitions in front of the embedded libraries); nothing, with `problem` saying why, when it cannot be.
std::optional<eval::Program> compileProbe(const LibraryVersion& version, const NodeDef& nodedef, const std::string& type,
                                          const InputValues& values, std::string& problem);

struct LookDiff {
    std::vector<Change> changes;  // look-changed, one per output that differs
    // Per look-changed element ("ND_x/out"), the input values that gave its largest difference (--images
    // bakes with them).
    std::map<std::string, InputValues> largestAt;
    Diagnostics notes;            // nodedefs that could not be evaluated, and why
    std::size_t evaluated = 0;    // nodedefs evaluated on both sides
};

// The sample points are an 8 x 8 uv grid (texel centres), each with a seeded random position in [-1,1]^3
// and a random unit normal. Which matched nodedefs to evaluate: those whose cpu implementation (its element, or the nodegraph's
// content) or input defaults differ, and those whose nodegraphs use such a node; then evaluates each.
LookDiff compareLooks(const LibraryVersion& oldVersion, const LibraryVersion& newVersion, const InterfaceDiff& interface,
                      const LookOptions& options = {});

}  // namespace mxkit::diff
