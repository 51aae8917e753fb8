#pragma once
// Evaluating through mxkit's public C++ API (docs/api.md), as mxeval evaluates (docs/mxeval.md): the value
// of one element at one point.

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/libraries.h"

namespace mxkit {

// One point to evaluate at, and what to evaluate: `element` names a node ("n1", "graph1/n1"), a nodegraph
// output ("graph1/out") or a top-level output; `output` one output of a multi-output node.
struct EvalSettings {
    using Geometry = mxkit::Geometry;
    std::string output;
    std::array<float, 2> uv{0.5f, 0.5f};
    std::optional<std::array<float, 3>> position;  // default: on `geometry` at uv
    Geometry geometry = Geometry::Plane;            // the surface the point lies on (mxeval --geometry)
    std::array<float, 3> normal{0.0f, 0.0f, 1.0f};
    float frame = 1.0f;
    float time = 0.0f;
    std::array<int, 2> resolution{1024, 1024};  // the bake the point is a texel of (derivatives, blur)
    bool footprint = false;  // texture lookups filter over that texel, as the bake's do (else: at the point)
    std::vector<std::string> overrides;         // "NODE.INPUT=VALUE", as mxeval --set
    // Where the object lies in the world for world-space nodes (mxeval --transform): 16 numbers in MaterialX's
    // matrix44 order (docs/mxeval.md); none: world space is object space.
    std::optional<std::array<double, 16>> transform;
};
// What `evaluate` refuses before reading anything (an override that is not NODE.INPUT=VALUE, a resolution
// that is not positive, a transform that places nothing), as mxeval refuses it: the error (code "eval/settings"), or nothing.
MXKIT_API std::optional<Diagnostic> checkEvalSettings(const EvalSettings& settings);

struct OutputValue {
    std::string name;
    std::string type;
    std::vector<float> components;  // booleans and integers as 0/1 and whole numbers
    std::string text;               // in the document's value syntax ("0.5, 0.25, 1")
};
struct Evaluation {
    bool ok = false;
    Diagnostics diagnostics;
    std::vector<OutputValue> outputs;
    std::size_t instructions = 0, registers = 0;  // the size of the compiled program
    bool constant = false;                        // the program reads no geometry
};
MXKIT_API Evaluation evaluate(const std::filesystem::path& file, std::string_view element, const EvalSettings& settings,
                              const Libraries& libraries);

}  // namespace mxkit
