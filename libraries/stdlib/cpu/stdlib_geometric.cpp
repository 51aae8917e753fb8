// Native CPU kernels for the stdlib "geometric" nodegroup: position, normal, tangent, bitangent, texcoord,
// geomcolor and geompropvalue. All of them read call.geometry (readsGeometry), so the compiler never folds
// them.
//
// What mxkit's geometric context is (docs/evaluator-color-and-adjustment.md, "Geometric context"):
// - Object space, and world space when the batch carries a transform (GeometryBatch::toWorld, mxbake/mxeval
//   --transform); without one the two are the same. The `space` input of position, normal, tangent and
//   bitangent picks one ("model" is object space, as in MaterialX); prepare() decodes it once.
// - One texture-coordinate set (index 0), one tangent frame and one colour set. texcoord and geomcolor with
//   another index give zero, the nodedefs' output default; tangent and bitangent ignore `index`.
// - An array the context does not provide (a null pointer) means the UV bake of a unit plane with no mesh:
//   position (u, v, 0), normal (0, 0, 1), tangent (1, 0, 0), bitangent (0, 1, 0), with (u, v) the batch's
//   texture coordinates, or (0, 0) when there are none either. A missing geomcolor is zero.
// - No named geometric properties: geompropvalue returns its `default` input.
//
// Not here: geompropvalueuniform (string and filename outputs have no register; the compiler resolves it to
// its `default` text) and bump (it needs screen-space derivatives of its height input).

#include <algorithm>
#include <cstddef>

#include "mxkit/eval/kernel.h"
#include "mxkit/eval/transform.h"

namespace mxkit::eval {
namespace {

void fill(float* out, int count, float value) { std::fill_n(out, count, value); }

// Copies `components` components of a geometry array into the output.
void copyArray(const float* array, const OutPort& out, int components, int count) {
    for (int c = 0; c < components; ++c) std::copy_n(array + c * kBatchSize, count, out.component(c));
}

// A vector3 geometry array in the node's space, or a constant vector when the context has none (the unit
// plane, which no transform moves: there is no object to place).
void vectorOrConstant(const KernelCall& call, const float* array, VectorKind kind, float x, float y, float z) {
    const OutPort& out = call.out();
    if (array) {
        geometricLanes(*call.geometry, array, kind, geometricSpaceOf(call), out, call.count);
        return;
    }
    fill(out.component(0), call.count, x);
    fill(out.component(1), call.count, y);
    fill(out.component(2), call.count, z);
}

// Inputs: space.
void mx_position(const KernelCall& call) {
    const GeometryBatch& g = *call.geometry;
    const OutPort& out = call.out();
    if (g.position) {
        geometricLanes(g, g.position, VectorKind::Point, geometricSpaceOf(call), out, call.count);
    } else if (g.texcoord) {
        copyArray(g.texcoord, out, 2, call.count);
        fill(out.component(2), call.count, 0.0f);
    } else {
        for (int c = 0; c < 3; ++c) fill(out.component(c), call.count, 0.0f);
    }
}

// Inputs: space.
void mx_normal(const KernelCall& call) { vectorOrConstant(call, call.geometry->normal, VectorKind::Normal, 0.0f, 0.0f, 1.0f); }

// Inputs: space, index.
void mx_tangent(const KernelCall& call) {
    vectorOrConstant(call, call.geometry->tangent, VectorKind::Direction, 1.0f, 0.0f, 0.0f);
}

// Inputs: space, index.
void mx_bitangent(const KernelCall& call) {
    vectorOrConstant(call, call.geometry->bitangent, VectorKind::Direction, 0.0f, 1.0f, 0.0f);
}

// Inputs: index. vector2 (u, v) or vector3 (u, v, 0) from set 0; zero for any other set or without one.
void mx_texcoord(const KernelCall& call) {
    const float* index = call.in(0).component(0);
    const float* uv = call.geometry->texcoord;
    const OutPort& out = call.out();
    for (int c = 0; c < out.components; ++c) {
        float* o = out.component(c);
        const float* src = c < 2 && uv ? uv + c * kBatchSize : nullptr;
        if (!src) {
            fill(o, call.count, 0.0f);
            continue;
        }
        for (int i = 0; i < call.count; ++i) o[i] = index[i] == 0.0f ? src[i] : 0.0f;
    }
}

// Inputs: index. The first 1, 3 or 4 channels of colour set 0; zero for any other set or without one.
void mx_geomcolor(const KernelCall& call) {
    const float* index = call.in(0).component(0);
    const float* color = call.geometry->geomcolor;
    const OutPort& out = call.out();
    for (int c = 0; c < out.components; ++c) {
        float* o = out.component(c);
        if (!color) {
            fill(o, call.count, 0.0f);
            continue;
        }
        const float* src = color + c * kBatchSize;
        for (int i = 0; i < call.count; ++i) o[i] = index[i] == 0.0f ? src[i] : 0.0f;
    }
}

// Inputs: geomprop (string), default. The context defines no named properties, so every property is
// missing and the node returns `default`, as the specification says for a property not on the geometry.
void mx_geompropvalue(const KernelCall& call) {
    const InPort& fallback = call.in(1);
    const OutPort& out = call.out();
    for (int c = 0; c < out.components; ++c) std::copy_n(fallback.component(c), call.count, out.component(c));
}

const KernelDefinition kGeometricKernels[] = {
    {"mx_position", mx_position, prepareGeometricSpace, true},
    {"mx_normal", mx_normal, prepareGeometricSpace, true},
    {"mx_tangent", mx_tangent, prepareGeometricSpace, true},
    {"mx_bitangent", mx_bitangent, prepareGeometricSpace, true},
    {"mx_texcoord", mx_texcoord, nullptr, true},
    {"mx_geomcolor", mx_geomcolor, nullptr, true},
    {"mx_geompropvalue", mx_geompropvalue, nullptr, true},
};

const KernelRegistration kRegisterGeometric(kGeometricKernels, std::size(kGeometricKernels));

}  // namespace
}  // namespace mxkit::eval
