#pragma once
// The few small-vector operations the mesh code needs, on std::array<float, N>.

#include <cmath>

#include "mxkit/mesh/mesh.h"

namespace mxkit::mesh {

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scale(const Vec3& a, float s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline float dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline float length(const Vec3& a) { return std::sqrt(dot(a, a)); }
// a / |a|, or `fallback` when a has no usable direction.
inline Vec3 normalizeOr(const Vec3& a, const Vec3& fallback) {
    const float l = length(a);
    return l > 1e-20f && std::isfinite(l) ? scale(a, 1.0f / l) : fallback;
}
// Any unit vector orthogonal to unit n, for frames that have no other cue.
inline Vec3 anyOrthogonal(const Vec3& n) {
    const Vec3 axis = std::abs(n[0]) < 0.9f ? Vec3{1.0f, 0.0f, 0.0f} : Vec3{0.0f, 1.0f, 0.0f};
    return normalizeOr(cross(cross(n, axis), n), Vec3{1.0f, 0.0f, 0.0f});
}

}  // namespace mxkit::mesh
