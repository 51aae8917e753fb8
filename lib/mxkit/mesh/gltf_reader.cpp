// glTF 2.0 (.gltf with embedded or external buffers, and .glb) through tinygltf. This is the one file that
// compiles tinygltf's implementation; its image decoding (stb_image) is left out, since baking needs no
// textures from the mesh file, and images are skipped by a loader that accepts them unread.
//
// Every triangle primitive of every mesh reachable from the default scene is taken, with its node's world
// transform applied (normals by the inverse transpose). glTF's uv has v growing downwards; MaterialX's
// texcoord has it growing upwards, so v is flipped (v' = 1 - v), as every exporter does to an OBJ.

#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_USE_CPP14
#include <tiny_gltf.h>

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <set>

#include "mxkit/mesh/readers.h"

namespace mxkit::mesh::detail {

namespace {

using Matrix = std::array<double, 16>;  // column-major, as glTF stores it

constexpr Matrix kIdentity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

Matrix multiply(const Matrix& a, const Matrix& b) {
    Matrix r{};
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) {
            double s = 0.0;
            for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[c * 4 + k];
            r[c * 4 + row] = s;
        }
    return r;
}

Matrix localMatrix(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        Matrix m;
        std::copy(node.matrix.begin(), node.matrix.end(), m.begin());
        return m;
    }
    Matrix t = kIdentity, r = kIdentity, s = kIdentity;
    if (node.translation.size() == 3)
        for (int i = 0; i < 3; ++i) t[12 + i] = node.translation[i];
    if (node.rotation.size() == 4) {
        const double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
        r = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),     0,
             2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),     0,
             2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y), 0,
             0,                       0,                       0,                       1};
    }
    if (node.scale.size() == 3)
        for (int i = 0; i < 3; ++i) s[i * 5] = node.scale[i];
    return multiply(t, multiply(r, s));
}

// The inverse transpose of the upper 3x3 (for normals), column-major 3x3 as a 9-array.
std::array<double, 9> normalMatrix(const Matrix& m) {
    const double a = m[0], b = m[4], c = m[8], d = m[1], e = m[5], f = m[9], g = m[2], h = m[6], i = m[10];
    const double A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
    const double D = -(b * i - c * h), E = a * i - c * g, F = -(a * h - b * g);
    const double G = b * f - c * e, H = -(a * f - c * d), I = a * e - b * d;
    const double det = a * A + b * B + c * C;
    const double k = det != 0.0 ? 1.0 / det : 0.0;
    // inverse = adj / det with adj[row][col] = cofactor[col][row]; its transpose is cofactor / det.
    return {A * k, D * k, G * k, B * k, E * k, H * k, C * k, F * k, I * k};
}

struct Reader {
    const tinygltf::Model& model;
    const MeshLimits& limits;
    Mesh& mesh;
    std::size_t uvSetCount = 0;
    bool haveNormals = true, haveTangents = true, haveColors = false;
    std::set<int> visited{};  // the nodes walked (node())
    bool first = true;

    // Where accessor `acc`'s elements of `elementBytes` bytes lie in its buffer, every bound checked by
    // subtraction (a count or offset from the file cannot wrap a sum); an error when they do not fit, or when
    // the accessor holds more elements than any mesh mxkit reads may.
    std::optional<std::string> span(const tinygltf::Accessor& acc, int index, std::size_t elementBytes,
                                    const unsigned char*& first, std::size_t& stride) const {
        if (acc.count > kMaxVertices * 3) return fmt::format("accessor {} holds {} elements, more than mxkit reads", index, acc.count);
        if (acc.bufferView < 0 || static_cast<std::size_t>(acc.bufferView) >= model.bufferViews.size())
            return fmt::format("accessor {} names buffer view {}, which does not exist", index, acc.bufferView);
        const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(acc.bufferView)];
        if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
            return fmt::format("buffer view {} names buffer {}, which does not exist", acc.bufferView, view.buffer);
        const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
        stride = view.byteStride ? view.byteStride : elementBytes;
        if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset ||
            acc.byteOffset > view.byteLength || stride < elementBytes)
            return fmt::format("accessor {} reads beyond its buffer", index);
        const std::size_t room = view.byteLength - acc.byteOffset;  // bytes from the first element to the view's end
        if (acc.count > 0 && (elementBytes > room || acc.count - 1 > (room - elementBytes) / stride))
            return fmt::format("accessor {} reads beyond its buffer", index);
        first = data.data() + view.byteOffset + acc.byteOffset;
        return std::nullopt;
    }

    // The accessor's elements as `components` floats each (normalised integers mapped to 0..1).
    std::optional<std::string> floats(int index, int components, std::vector<float>& out) const {
        if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
            return fmt::format("accessor {} does not exist", index);
        const tinygltf::Accessor& acc = model.accessors[static_cast<std::size_t>(index)];
        if (acc.sparse.isSparse) return fmt::format("accessor {} is sparse, which is not supported", index);
        if (tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(acc.type)) != components)
            return fmt::format("accessor {} has {} components, expected {}", index,
                               tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(acc.type)), components);
        if (acc.count > kMaxVertices * 3) return fmt::format("accessor {} holds {} elements, more than mxkit reads", index, acc.count);
        out.assign(acc.count * static_cast<std::size_t>(components), 0.0f);
        if (acc.bufferView < 0) return std::nullopt;  // all zeros, as the format says
        const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(acc.componentType));
        if (size <= 0) return fmt::format("accessor {} has an unknown component type", index);
        const std::size_t elementBytes = static_cast<std::size_t>(size) * static_cast<std::size_t>(components);
        const unsigned char* first = nullptr;
        std::size_t stride = 0;
        if (auto problem = span(acc, index, elementBytes, first, stride)) return problem;
        for (std::size_t e = 0; e < acc.count; ++e) {
            const unsigned char* p = first + e * stride;
            for (int c = 0; c < components; ++c) {
                const unsigned char* q = p + static_cast<std::size_t>(c) * static_cast<std::size_t>(size);
                float v = 0.0f;
                switch (acc.componentType) {
                case TINYGLTF_COMPONENT_TYPE_FLOAT: std::memcpy(&v, q, 4); break;
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: v = *q / (acc.normalized ? 255.0f : 1.0f); break;
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                    std::uint16_t s;
                    std::memcpy(&s, q, 2);
                    v = s / (acc.normalized ? 65535.0f : 1.0f);
                    break;
                }
                default: return fmt::format("accessor {} has a component type mxkit does not read", index);
                }
                out[e * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] = v;
            }
        }
        return std::nullopt;
    }

    std::optional<std::string> indices(int index, std::size_t vertexCount, std::vector<std::uint32_t>& out) const {
        if (index < 0) {
            out.resize(vertexCount);
            for (std::size_t i = 0; i < vertexCount; ++i) out[i] = static_cast<std::uint32_t>(i);
            return std::nullopt;
        }
        if (static_cast<std::size_t>(index) >= model.accessors.size())
            return fmt::format("accessor {} does not exist", index);
        const tinygltf::Accessor& acc = model.accessors[static_cast<std::size_t>(index)];
        if (acc.type != TINYGLTF_TYPE_SCALAR || acc.bufferView < 0 || acc.sparse.isSparse)
            return fmt::format("index accessor {} is not a plain scalar accessor", index);
        const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(acc.componentType));
        if (size != 1 && size != 2 && size != 4) return fmt::format("index accessor {} has a bad type", index);
        const unsigned char* first = nullptr;
        std::size_t stride = 0;
        if (auto problem = span(acc, index, static_cast<std::size_t>(size), first, stride)) return problem;
        out.resize(acc.count);
        for (std::size_t e = 0; e < acc.count; ++e) {
            const unsigned char* q = first + e * stride;
            std::uint32_t v = 0;
            if (size == 1) v = *q;
            if (size == 2) {
                std::uint16_t s;
                std::memcpy(&s, q, 2);
                v = s;
            }
            if (size == 4) std::memcpy(&v, q, 4);
            out[e] = v;
        }
        return std::nullopt;
    }

    std::optional<std::string> primitive(const tinygltf::Primitive& prim, const Matrix& world, int meshIndex) {
        if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1)
            return std::nullopt;  // points and lines have no surface to bake
        auto attribute = [&](const std::string& name) {
            auto it = prim.attributes.find(name);
            return it == prim.attributes.end() ? -1 : it->second;
        };
        const int pos = attribute("POSITION");
        if (pos < 0) return fmt::format("mesh {} has a primitive without POSITION", meshIndex);
        std::vector<float> p, n, t, c;
        if (auto e = floats(pos, 3, p)) return e;
        const std::size_t count = p.size() / 3;
        std::size_t sets = 0;
        while (attribute("TEXCOORD_" + std::to_string(sets)) >= 0) ++sets;
        // Sets are matched across primitives by index; a primitive with fewer limits them all.
        uvSetCount = first ? sets : std::min(uvSetCount, sets);
        if (sets == 0) return std::string("the mesh has no texture coordinates (uv) to bake onto");
        haveNormals = haveNormals && attribute("NORMAL") >= 0;
        haveTangents = haveTangents && attribute("TANGENT") >= 0;
        const bool colors = attribute("COLOR_0") >= 0;
        if (haveNormals)
            if (auto e = floats(attribute("NORMAL"), 3, n)) return e;
        if (haveTangents)
            if (auto e = floats(attribute("TANGENT"), 4, t)) return e;
        std::vector<float> c4;
        if (colors) {
            const tinygltf::Accessor& acc = model.accessors.at(static_cast<std::size_t>(attribute("COLOR_0")));
            const int k = acc.type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
            if (auto e = floats(attribute("COLOR_0"), k, c)) return e;
            c4.assign(count * 4, 1.0f);
            for (std::size_t v = 0; v < count && v * k < c.size(); ++v)
                for (int j = 0; j < k; ++j) c4[v * 4 + j] = c[v * k + j];
        }
        if (!first && colors != haveColors) {
            // Primitives disagree: white where a primitive has none.
            if (!haveColors) mesh.colors.assign(mesh.positions.size(), Vec4{1, 1, 1, 1});
            if (!colors) c4.assign(count * 4, 1.0f);
        }
        haveColors = haveColors || colors;
        first = false;

        std::vector<std::uint32_t> idx;
        if (auto e = indices(prim.indices, count, idx)) return e;
        if (mesh.triangles.size() + idx.size() / 3 > limits.maxTriangles)
            return fmt::format("the mesh has more triangles than the limit of {}", limits.maxTriangles);
        if (mesh.positions.size() + count > limits.maxVertices)
            return fmt::format("the mesh has more vertices than the limit of {}", limits.maxVertices);

        const std::uint32_t base = static_cast<std::uint32_t>(mesh.positions.size());
        const std::array<double, 9> nm = normalMatrix(world);
        for (std::size_t v = 0; v < count; ++v) {
            const double x = p[3 * v], y = p[3 * v + 1], z = p[3 * v + 2];
            Vec3 wp;
            for (int r = 0; r < 3; ++r)
                wp[r] = static_cast<float>(world[r] * x + world[4 + r] * y + world[8 + r] * z + world[12 + r]);
            mesh.positions.push_back(wp);
            if (haveNormals) {
                Vec3 wn;
                for (int r = 0; r < 3; ++r)
                    wn[r] = static_cast<float>(nm[r] * n[3 * v] + nm[3 + r] * n[3 * v + 1] + nm[6 + r] * n[3 * v + 2]);
                mesh.normals.push_back(wn);
            }
            if (haveTangents) {
                Vec4 wt;
                for (int r = 0; r < 3; ++r)
                    wt[r] = static_cast<float>(world[r] * t[4 * v] + world[4 + r] * t[4 * v + 1] +
                                               world[8 + r] * t[4 * v + 2]);
                wt[3] = t[4 * v + 3] < 0.0f ? -1.0f : 1.0f;
                mesh.tangents.push_back(wt);
            }
            if (haveColors) mesh.colors.push_back({c4[4 * v], c4[4 * v + 1], c4[4 * v + 2], c4[4 * v + 3]});
        }
        if (mesh.uvSets.size() < sets) mesh.uvSets.resize(sets);
        for (std::size_t s = 0; s < sets; ++s) {
            std::vector<float> uv;
            if (auto e = floats(attribute("TEXCOORD_" + std::to_string(s)), 2, uv)) return e;
            if (uv.size() != 2 * count) return fmt::format("mesh {}: TEXCOORD_{} does not match POSITION", meshIndex, s);
            std::vector<Vec2>& set = mesh.uvSets[s];
            set.resize(base);  // sets missing from earlier primitives are cut by uvSetCount below
            for (std::size_t v = 0; v < count; ++v) set.push_back({uv[2 * v], 1.0f - uv[2 * v + 1]});
        }
        if (!haveNormals) mesh.normals.clear();
        if (!haveTangents) mesh.tangents.clear();
        for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
            for (int k = 0; k < 3; ++k)
                if (idx[i + k] >= count)
                    return fmt::format("mesh {}: index {} is beyond the primitive's {} vertices", meshIndex,
                                       idx[i + k], count);
            mesh.triangles.push_back({base + idx[i], base + idx[i + 1], base + idx[i + 2]});
        }
        return std::nullopt;
    }

    std::optional<std::string> node(int index, const Matrix& parent, int depth) {
        if (index < 0 || static_cast<std::size_t>(index) >= model.nodes.size() || depth > 256)
            return fmt::format("node {} does not exist or the node hierarchy has a cycle", index);
        // glTF gives a node one parent: a node reached twice is a malformed (or hostile) hierarchy, whose
        // shared children would otherwise be walked once per path, exponentially many times.
        if (!visited.insert(index).second) return fmt::format("node {} has more than one parent", index);
        const tinygltf::Node& n = model.nodes[static_cast<std::size_t>(index)];
        const Matrix world = multiply(parent, localMatrix(n));
        if (n.mesh >= 0) {
            if (static_cast<std::size_t>(n.mesh) >= model.meshes.size())
                return fmt::format("node {} refers to mesh {}, which does not exist", index, n.mesh);
            for (const tinygltf::Primitive& prim : model.meshes[static_cast<std::size_t>(n.mesh)].primitives)
                if (auto e = primitive(prim, world, n.mesh)) return e;
        }
        for (int child : n.children)
            if (auto e = node(child, world, depth + 1)) return e;
        return std::nullopt;
    }
};

bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;
}

}  // namespace

std::optional<std::string> readGltf(const std::filesystem::path& path, const MeshLimits& limits, Mesh& mesh) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(skipImage, nullptr);
    tinygltf::Model model;
    std::string error, warning;
    const bool binary = path.extension() == ".glb" || path.extension() == ".GLB";
    const bool ok = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, path.string())
                           : loader.LoadASCIIFromFile(&model, &error, &warning, path.string());
    if (!ok) {
        while (!error.empty() && error.back() == '\n') error.pop_back();
        return fmt::format("cannot read glTF: {}", error.empty() ? "unknown error" : error);
    }
    Reader reader{model, limits, mesh};
    if (!model.scenes.empty()) {
        const std::size_t scene = model.defaultScene >= 0 ? static_cast<std::size_t>(model.defaultScene) : 0;
        if (scene >= model.scenes.size()) return fmt::format("default scene {} does not exist", scene);
        for (int root : model.scenes[scene].nodes)
            if (auto e = reader.node(root, kIdentity, 0)) return e;
    } else {
        for (std::size_t m = 0; m < model.meshes.size(); ++m)
            for (const tinygltf::Primitive& prim : model.meshes[m].primitives)
                if (auto e = reader.primitive(prim, kIdentity, static_cast<int>(m))) return e;
    }
    mesh.uvSets.resize(reader.uvSetCount);
    mesh.normalsFromFile = !mesh.normals.empty();
    mesh.tangentsFromFile = !mesh.tangents.empty();
    return std::nullopt;
}

}  // namespace mxkit::mesh::detail
