#pragma once
// Meshes for the mesh and mesh-bake tests and the mesh bench, built in code and written as OBJ, glTF (with
// an external .bin) and GLB, so no test fetches a file. No doctest here: bench/ includes it too.
//
// The uv layouts use only dyadic fractions (multiples of 1/64), which glTF's flipped v (1 - v) keeps exact,
// so the same mesh read from OBJ and from glTF is bit for bit the same.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mxkit/mesh/mesh.h"

namespace meshharness {

using mxkit::mesh::Mesh;
using mxkit::mesh::Vec2;
using mxkit::mesh::Vec3;

// The unit cube [-0.5, 0.5]^3 with flat faces: face f (+X, -X, +Y, -Y, +Z, -Z) in cell (f % 4, f / 4) of a
// 4 x 2 grid over the unit square, 1/32 in from the cell's edges; `offsetU` moves every uv (a second tile).
inline Mesh cube(float offsetU = 0.0f) {
    Mesh m;
    m.uvSets.assign(1, {});
    const Vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; ++f) {
        const Vec3 n = axes[f];
        // s and t span the face so that cross(s, t) = n.
        const Vec3 s = f < 2 ? Vec3{0, 0, -n[0]} : f < 4 ? Vec3{1, 0, 0} : Vec3{n[2], 0, 0};
        const Vec3 t = mxkit::mesh::Vec3{n[1] * s[2] - n[2] * s[1], n[2] * s[0] - n[0] * s[2], n[0] * s[1] - n[1] * s[0]};
        const float u0 = (f % 4) * 0.25f + 1.0f / 32, v0 = (f / 4) * 0.5f + 1.0f / 32;
        const float du = 0.25f - 2.0f / 32, dv = 0.5f - 2.0f / 32;
        const auto base = static_cast<std::uint32_t>(m.positions.size());
        for (int k = 0; k < 4; ++k) {
            const float a = (k == 1 || k == 2) ? 0.5f : -0.5f, b = k >= 2 ? 0.5f : -0.5f;
            m.positions.push_back({0.5f * n[0] + a * s[0] + b * t[0], 0.5f * n[1] + a * s[1] + b * t[1],
                                   0.5f * n[2] + a * s[2] + b * t[2]});
            m.normals.push_back(n);
            m.uvSets[0].push_back({offsetU + u0 + (a + 0.5f) * du, v0 + (b + 0.5f) * dv});
        }
        m.triangles.push_back({base, base + 1, base + 2});
        m.triangles.push_back({base, base + 2, base + 3});
    }
    return m;
}

// The point of meshharness::cube() at uv (u, v), worked out from its layout rather than by rasterising:
// false when (u, v) is outside every face's cell, else its position and face normal.
inline bool cubePointAt(double u, double v, Vec3& position, Vec3& normal) {
    const int face = static_cast<int>(u / 0.25) + 4 * static_cast<int>(v / 0.5);
    const double a = (u - (face % 4) * 0.25 - 1.0 / 32) / (0.25 - 2.0 / 32) - 0.5;
    const double b = (v - (face / 4) * 0.5 - 1.0 / 32) / (0.5 - 2.0 / 32) - 0.5;
    if (u < 0 || v < 0 || face >= 6 || std::abs(a) >= 0.5 || std::abs(b) >= 0.5) return false;
    const Vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const Vec3& n = axes[face];
    // The face's own (s, t) frame as cube() builds it.
    const Vec3 s = face < 2 ? Vec3{0, 0, -n[0]} : face < 4 ? Vec3{1, 0, 0} : Vec3{n[2], 0, 0};
    const Vec3 t{n[1] * s[2] - n[2] * s[1], n[2] * s[0] - n[0] * s[2], n[0] * s[1] - n[1] * s[0]};
    for (int c = 0; c < 3; ++c) position[c] = static_cast<float>(0.5 * n[c] + a * s[c] + b * t[c]);
    normal = n;
    return true;
}

// A latitude-longitude sphere of radius 0.5: `segments` around, `rings` from pole to pole, u = j / segments,
// v = 1 - i / rings; one triangle per quad at the poles. Normals are the exact sphere normals.
inline Mesh sphere(int segments = 16, int rings = 8) {
    Mesh m;
    m.uvSets.assign(1, {});
    const double pi = 3.14159265358979323846;
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j <= segments; ++j) {
            const double theta = pi * i / rings, phi = 2 * pi * j / segments;
            const Vec3 n{static_cast<float>(std::sin(theta) * std::cos(phi)), static_cast<float>(std::cos(theta)),
                         static_cast<float>(-std::sin(theta) * std::sin(phi))};
            m.positions.push_back({0.5f * n[0], 0.5f * n[1], 0.5f * n[2]});
            m.normals.push_back(n);
            m.uvSets[0].push_back({static_cast<float>(j) / segments, 1.0f - static_cast<float>(i) / rings});
        }
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * (segments + 1) + j); };
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            if (i != 0) m.triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
            if (i != rings - 1) m.triangles.push_back({at(i, j + 1), at(i + 1, j), at(i + 1, j + 1)});
        }
    return m;
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// OBJ with v, vt, vn and faces v/vt/vn (numbers printed exactly, as hexadecimal-free %.9g).
inline void writeObj(const Mesh& m, const std::filesystem::path& path) {
    std::ostringstream out;
    out.precision(9);
    for (const Vec3& p : m.positions) out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    for (const Vec2& t : m.uvSets[0]) out << "vt " << t[0] << ' ' << t[1] << '\n';
    for (const Vec3& n : m.normals) out << "vn " << n[0] << ' ' << n[1] << ' ' << n[2] << '\n';
    for (const auto& tri : m.triangles) {
        out << 'f';
        for (std::uint32_t i : tri) out << ' ' << i + 1 << '/' << i + 1 << '/' << i + 1;
        out << '\n';
    }
    writeText(path, out.str());
}

// The binary buffer and JSON of a glTF holding `m` (POSITION, NORMAL, TEXCOORD_0 with v flipped, uint32
// indices); `bufferUri` empty for a GLB's own chunk.
inline void gltfParts(const Mesh& m, const std::string& bufferUri, std::string& json, std::string& bin) {
    auto append = [&](const void* data, std::size_t bytes) { bin.append(static_cast<const char*>(data), bytes); };
    const std::size_t n = m.positions.size();
    for (const Vec3& p : m.positions) append(p.data(), 12);
    for (const Vec3& v : m.normals) append(v.data(), 12);
    for (const Vec2& t : m.uvSets[0]) {
        const float f[2] = {t[0], 1.0f - t[1]};
        append(f, 8);
    }
    for (const auto& tri : m.triangles) append(tri.data(), 12);
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (const Vec3& p : m.positions)
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    std::ostringstream j;
    j.precision(9);
    j << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},"indices":3}]}],)"
      << R"("buffers":[{"byteLength":)" << bin.size();
    if (!bufferUri.empty()) j << R"(,"uri":")" << bufferUri << '"';
    j << "}],\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":" << 24 * n << ",\"byteStride\":12},"
      << "{\"buffer\":0,\"byteOffset\":" << 24 * n << ",\"byteLength\":" << 8 * n << "},"
      << "{\"buffer\":0,\"byteOffset\":" << 32 * n << ",\"byteLength\":" << 12 * m.triangles.size() << "}],"
      << "\"accessors\":[{\"bufferView\":0,\"byteOffset\":0,\"componentType\":5126,\"count\":" << n
      << ",\"type\":\"VEC3\",\"min\":[" << lo[0] << ',' << lo[1] << ',' << lo[2] << "],\"max\":[" << hi[0] << ','
      << hi[1] << ',' << hi[2] << "]},"
      << "{\"bufferView\":0,\"byteOffset\":" << 12 * n << ",\"componentType\":5126,\"count\":" << n
      << ",\"type\":\"VEC3\"},"
      << "{\"bufferView\":1,\"componentType\":5126,\"count\":" << n << ",\"type\":\"VEC2\"},"
      << "{\"bufferView\":2,\"componentType\":5125,\"count\":" << 3 * m.triangles.size()
      << ",\"type\":\"SCALAR\"}]}";
    json = j.str();
}

// NAME.gltf beside NAME.bin.
inline void writeGltf(const Mesh& m, const std::filesystem::path& path) {
    std::filesystem::path bin = path;
    bin.replace_extension(".bin");
    std::string json, data;
    gltfParts(m, bin.filename().string(), json, data);
    writeText(path, json);
    writeText(bin, data);
}

inline void writeGlb(const Mesh& m, const std::filesystem::path& path) {
    std::string json, bin;
    gltfParts(m, "", json, bin);
    while (json.size() % 4) json += ' ';
    while (bin.size() % 4) bin += '\0';
    std::string out;
    auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    u32(0x46546C67);  // "glTF"
    u32(2);
    u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
    u32(static_cast<std::uint32_t>(json.size()));
    u32(0x4E4F534A);  // "JSON"
    out += json;
    u32(static_cast<std::uint32_t>(bin.size()));
    u32(0x004E4942);  // "BIN\0"
    out += bin;
    writeText(path, out);
}

}  // namespace meshharness
