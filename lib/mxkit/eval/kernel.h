#pragma once
// The contract between the evaluator's runtime and a node kernel.
//
// A kernel computes one node for a batch of points. Every port holds one value per lane, stored
// component-major ("structure of arrays"): component c of lane i is data[c * kBatchSize + i], so each kernel
// is a few tight loops over lanes that the compiler vectorises. Kernels know nothing of images, threads,
// files or documents: whatever a node needs beyond its ports (a loaded image, a colour matrix, an enum
// decoded from a string) is built once, at compile time, by the kernel's optional `prepare` function.
//
// Numeric types live in float registers: float (1 component), vector2 (2), color3/vector3 (3),
// color4/vector4 (4), matrix33 (9, row-major), matrix44 (16); integer and boolean are floats holding whole
// numbers (0/1 for booleans). String and filename inputs have no register: they are uniform by definition
// and reach the kernel as text (filenames already resolved).

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/model/diagnostic.h"

namespace mxkit::eval {

inline constexpr int kBatchSize = 64;

struct InPort {
    const float* data = nullptr;       // components * kBatchSize floats; null for string inputs
    int components = 0;                // 0 for string inputs
    const std::string* text = nullptr;  // the value of a string or filename input, else null

    float at(int component, int lane) const { return data[component * kBatchSize + lane]; }
    const float* component(int c) const { return data + c * kBatchSize; }
};

struct OutPort {
    float* data = nullptr;
    int components = 0;

    float* component(int c) const { return data + c * kBatchSize; }
};

// Where the evaluated object lies in the world (mxbake/mxeval --transform): a point p of object space is
// linear p + translation in world space, a direction (tangent, bitangent, a vector) linear v, a normal
// normalMatrix n (the inverse transpose, so normals stay perpendicular to the surface). The inverse maps
// world space back. Built and checked (finite, affine, invertible) by eval::makeSpaceTransform (transform.h).
struct SpaceTransform {
    float linear[3][3];          // [row][column]: world_r = sum_c linear[r][c] object_c + translation[r]
    float translation[3];
    float normalMatrix[3][3];    // inverse transpose of linear
    float inverseLinear[3][3];
    float inverseTranslation[3];
    float inverseNormalMatrix[3][3];  // transpose of linear
};

// The spaces a geometric node's `space` input names: "object" and "model" are the object's own space (MaterialX
// treats model as object), "world" the space the SpaceTransform places it in.
enum class GeometricSpace : std::uint8_t { Object, World };
// What a vector3 is, which decides how a transform moves it: a point by the whole transform, a vector by its
// linear part, a unit direction (tangent, bitangent) by the linear part and renormalised, a normal by the
// normal matrix and renormalised (as MaterialX's generated shaders transform them).
enum class VectorKind : std::uint8_t { Point, Vector, Direction, Normal };

// Per-lane geometric data of one batch: what geometric nodes (texcoord, position, normal, ...) read.
// Each array is component-major like a register; an array may be null when the context does not provide
// it (the kernel then uses the nodedef's documented default).
struct GeometryBatch {
    const float* texcoord = nullptr;   // vector2, index 0
    const float* position = nullptr;   // vector3, object space
    const float* normal = nullptr;     // vector3, object space, unit length
    const float* tangent = nullptr;    // vector3, object space
    const float* bitangent = nullptr;  // vector3, object space
    const float* geomcolor = nullptr;  // color4 (a color3 node reads the first three)
    // dP/du and dP/dv, vector3 in object space: how far the position moves per unit of u and of v, for the
    // shifted points of nodes that differentiate. Null: along the unit tangent and bitangent (the plane
    // (u, v, 0)); (2, 0, 0) and (0, 2, 0) on MaterialX's bake quad (2u - 1, 2v - 1, 0); a mesh's own
    // derivatives on a mesh.
    const float* dPdu = nullptr;
    const float* dPdv = nullptr;
    // Object to world for every lane; null: world space is object space.
    const SpaceTransform* toWorld = nullptr;
    float frame = 1.0f;
    float time = 0.0f;
    // The size of one texel (or pixel footprint) in uv units, for nodes that filter or differentiate
    // (blur, heighttonormal, image filtering). A baker sets it from its resolution.
    float texelSize[2] = {1.0f / 1024.0f, 1.0f / 1024.0f};
    // Whether the points are texels of a grid texelSize apart (a bake): texture lookups then filter over
    // the area between neighbouring points (MIP levels, anisotropy), as a GPU's derivatives make them do.
    // False for points on their own (mxeval): a lookup takes the full-resolution image at the point.
    bool footprint = false;
};

struct KernelCall {
    int count = 0;                    // lanes in use, 1..kBatchSize
    const InPort* inputs = nullptr;   // in the nodedef's input order
    int inputCount = 0;
    const OutPort* outputs = nullptr;  // in the nodedef's output order
    int outputCount = 0;
    const void* state = nullptr;      // what prepare() built, or null
    const GeometryBatch* geometry = nullptr;

    const InPort& in(int i) const { return inputs[i]; }
    const OutPort& out(int i = 0) const { return outputs[i]; }
};

using KernelFunction = void (*)(const KernelCall& call);

// What prepare() sees of a node at compile time: the node's constant inputs and where to report problems.
struct PrepareContext {
    struct Input {
        std::string name;
        std::string type;
        bool constant = false;            // known at compile time
        std::vector<float> value;         // the constant value, for numeric inputs
        std::string text;                 // the constant value, for string and filename inputs
        std::string colorspace;           // the colour space in force for the input (its own colorspace
                                          // attribute, else its node's, graph's or document's); may be empty
        SourceLocation location;          // where a filename value was written (the user's input, when it
                                          // reaches a library graph through its interface); may be unknown
    };
    std::vector<Input> inputs;           // in the nodedef's input order
    std::vector<std::string> outputTypes;
    std::string workingColorspace;       // semantics/inheritance.h workingColorSpace of the document
    SourceLocation location;             // of the node, for messages
    Diagnostics* diagnostics = nullptr;  // warnings go here (an unreadable image, ...)

    const Input* find(std::string_view name) const {
        for (const Input& i : inputs)
            if (i.name == name) return &i;
        return nullptr;
    }
};

using PrepareFunction = std::shared_ptr<const void> (*)(const PrepareContext& context);

struct KernelDefinition {
    const char* function;   // the `function` attribute of the node's <implementation target="cpu">
    KernelFunction run;
    PrepareFunction prepare = nullptr;
    // True for kernels that read call.geometry (texcoord, position, frame, ...): they vary per point even
    // when every input is constant, so the compiler never folds them.
    bool readsGeometry = false;
    // The index of an input the kernel differentiates (heighttonormal's height, an image's texcoord), or
    // -1. The compiler then appends three more ports after the nodedef's inputs: that input's value one
    // texel further in u (GeometryBatch::texelSize), one texel further in v, computed from the shifted
    // geometry, and at the unshifted point (the input itself, unless the node is itself upstream of a
    // differentiating node and so evaluated shifted).
    int differentiatedInput = -1;
    // The index of the input the kernel's one output copies (dot, constant), or -1. A string or filename
    // output has no register for the kernel to write: the compiler gives the node that input's text.
    int passedInput = -1;
};

// `in` (vector3 lanes, component-major) in the other space: `toWorld` true maps object to world, false world
// to object, moving each lane as `kind` says. With `transform` null (one space) the values are copied, a
// direction or normal renormalised. `out` may be `in`.
void transformLanes(const SpaceTransform* transform, bool toWorld, VectorKind kind, const float* in, float* out, int count);

// A geometric vector array of the batch (position, normal, tangent, bitangent: object space) in `space`, into
// `out` (3 components). The array must not be null.
void geometricLanes(const GeometryBatch& geometry, const float* array, VectorKind kind, GeometricSpace space,
                    const OutPort& out, int count);

// Every kernel mxkit knows, from libraries/*/cpu/*.cpp (each file registers its group with a static
// KernelRegistration). Lookup by function name.
const KernelDefinition* findKernel(std::string_view function);
std::vector<const KernelDefinition*> allKernels();

struct KernelRegistration {
    KernelRegistration(const KernelDefinition* definitions, std::size_t count);
};

}  // namespace mxkit::eval
