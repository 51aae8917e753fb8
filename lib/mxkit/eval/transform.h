#pragma once
// The object's placement in the world for evaluation (mxbake --transform, mxeval --transform): one 4x4 matrix
// given as 16 numbers in MaterialX's matrix44 order, row by row, with points as row vectors (p' = p M): the
// translation is numbers 13 to 15 and the last column is 0, 0, 0, 1. That is the same list of numbers as a
// glTF node's column-major `matrix`, so either can be pasted. Geometric nodes asking for world space then see
// the transformed position, tangent and bitangent, and the normal by the inverse transpose (kernel.h).

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "mxkit/eval/kernel.h"

namespace mxkit::eval {

struct SpaceTransformResult {
    std::optional<SpaceTransform> transform;
    std::array<double, 16> matrix{};  // the numbers as given
    std::string error;  // why the matrix is no placement, when transform is empty
};

// Refused: a number that is not finite, a last column other than (0, 0, 0, 1) (a projection places nothing),
// and a linear part that is singular or nearly so (its determinant below 1e-9 of the product of its rows'
// lengths), which would have no inverse transpose for normals.
SpaceTransformResult makeSpaceTransform(const std::array<double, 16>& matrix);

// 16 numbers separated by commas, white space or both (a MaterialX matrix44 value string is one).
SpaceTransformResult parseSpaceTransform(std::string_view text);

// The space a geometric or transform node's `space`/`fromspace`/`tospace` value names: "object", "model" (the
// object's own space, as MaterialX reads it) and "" are object space, "world" world space; anything else none.
std::optional<GeometricSpace> geometricSpace(std::string_view name);

// A geometric node's prepare(): decodes its `space` input once (an unknown name is a warning, and object
// space); the kernel reads the answer with geometricSpaceOf.
std::shared_ptr<const void> prepareGeometricSpace(const PrepareContext& context);
GeometricSpace geometricSpaceOf(const KernelCall& call);

// Rewrites `values` (vector3 lanes: world-space normals, as a shader's normal input takes them) as coordinates
// in each lane's tangent frame, the world-space tangent, bitangent and normal the geometric nodes give: the c
// with T cx + B cy + N cz = n, which a normalmap node (normalize(T x + B y + N z)) decodes back to n. For an
// orthonormal frame that is (n.T, n.B, n.N).
void tangentSpaceLanes(const GeometryBatch& geometry, float* values, int count);

// A file holding that text (at most 64 KiB); the error names the file.
SpaceTransformResult readSpaceTransform(const std::filesystem::path& path);

}  // namespace mxkit::eval
