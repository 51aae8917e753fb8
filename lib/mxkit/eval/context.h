#pragma once
// The geometric context points are evaluated in, and evaluation of a compiled program at points.
//
// With no mesh (a UV bake, or mxeval without --position), a point lies on a unit plane: position (u, v, 0),
// normal +Z, tangent +X, bitangent +Y, in object space; world space is object space unless a transform
// places the object (mxbake/mxeval --transform, transform.h).

#include <array>
#include <optional>
#include <vector>

#include "mxkit/eval/program.h"

namespace mxkit::eval {

struct EvalPoint {
    std::array<float, 2> uv{0.5f, 0.5f};
    std::optional<std::array<float, 3>> position;  // default: (u, v, 0)
    std::array<float, 3> normal{0.0f, 0.0f, 1.0f};
    std::array<float, 3> tangent{1.0f, 0.0f, 0.0f};
    std::array<float, 3> bitangent{0.0f, 1.0f, 0.0f};
    std::array<float, 4> geomcolor{1.0f, 1.0f, 1.0f, 1.0f};
    float frame = 1.0f;
    float time = 0.0f;
    // The image the point is a texel centre of, width x height: derivative and filtering nodes
    // (heighttonormal, bump, blur) step one texel, as a renderer's derivatives do. 1024 is mxbake's default.
    std::array<int, 2> resolution{1024, 1024};
    // Whether the point stands for a texel of that image (a bake): texture lookups then filter over one
    // texel of it, as the bake's do (GeometryBatch::footprint). False: a lookup takes the image at the point.
    bool footprint = false;
    // dP/du and dP/dv in object space (GeometryBatch::dPdu): (1, 0, 0) and (0, 1, 0) on the plane (u, v, 0),
    // twice that on the bake quad (bake::bakePositionPerUv), a mesh's own at a mesh's point.
    std::array<float, 3> dPdu{1.0f, 0.0f, 0.0f};
    std::array<float, 3> dPdv{0.0f, 1.0f, 0.0f};
    // Where the object lies in the world (GeometryBatch::toWorld); null: world space is object space. Not
    // owned: it must outlive the evaluation.
    const SpaceTransform* toWorld = nullptr;
};

// The size of one texel in uv units in a width x height image: what GeometryBatch::texelSize holds.
std::array<float, 2> texelSizeOf(int width, int height);

// The values of every program output at one point: one vector of components per output.
std::vector<std::vector<float>> evaluateAt(const Program& program, const EvalPoint& point);

// Geometry for a batch of points sharing frame, time, resolution and transform; arrays component-major, sized for kBatchSize.
struct GeometryBuffers {
    std::vector<float> texcoord, position, normal, tangent, bitangent, geomcolor, dPdu, dPdv;
    GeometryBatch batch() const;
    float frame = 1.0f, time = 0.0f;
    std::array<float, 2> texelSize = texelSizeOf(1024, 1024);
    bool footprint = false;
    const SpaceTransform* toWorld = nullptr;
    // Lays out up to kBatchSize points; returns how many were taken.
    int fill(const EvalPoint* points, int count);
};

}  // namespace mxkit::eval
