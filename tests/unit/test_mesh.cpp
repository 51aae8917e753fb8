// Reading meshes (OBJ, glTF, GLB) into mxkit::mesh::Mesh, generated normals and tangents, and the errors.

#include <doctest/doctest.h>

#include <cmath>

#include "mesh_harness.h"
#include "mxkit/mesh/mesh.h"
#include "mxkit/mesh/vec.h"
#include <fstream>
#include <iterator>
#include "temp_tree.h"

using namespace mxkit::mesh;

namespace {

Mesh readOk(const std::filesystem::path& path, const MeshReadOptions& options = {}) {
    MeshReadResult r = readMesh(path, options);
    REQUIRE_MESSAGE(r.mesh, r.error);
    return std::move(*r.mesh);
}

std::string readError(const std::filesystem::path& path, const MeshReadOptions& options = {}) {
    MeshReadResult r = readMesh(path, options);
    CHECK_FALSE(r.mesh);
    CHECK(r.error.rfind(path.string() + ": ", 0) == 0);
    return r.error;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("mesh: OBJ, glTF and GLB of the same cube read to the same mesh") {
    mxkit_test::TempTree dir;
    const Mesh cube = meshharness::cube();
    meshharness::writeObj(cube, dir / "cube.obj");
    meshharness::writeGltf(cube, dir / "cube.gltf");
    meshharness::writeGlb(cube, dir / "cube.glb");
    const Mesh obj = readOk(dir / "cube.obj"), gltf = readOk(dir / "cube.gltf"), glb = readOk(dir / "cube.glb");
    for (const Mesh* m : {&obj, &gltf, &glb}) {
        CHECK(m->triangles == cube.triangles);
        CHECK(m->positions == cube.positions);
        CHECK(m->uvs() == cube.uvs());
        CHECK(m->normals == cube.normals);
        CHECK(m->normalsFromFile);
        CHECK_FALSE(m->tangentsFromFile);
        CHECK(m->tangents == obj.tangents);
    }
}

TEST_CASE("mesh: generated tangents follow dP/du, are orthogonal to the normal, and carry the mirror sign") {
    // One quad in the z = 0 plane, u along +X and v along +Y: tangent +X, handedness +1.
    Mesh quad;
    quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    quad.uvSets = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
    quad.triangles = {{0, 1, 2}, {0, 2, 3}};
    Mesh mirrored = quad;
    for (Vec2& uv : mirrored.uvSets[0]) uv[0] = 1.0f - uv[0];  // u now grows along -X
    REQUIRE_FALSE(finishMesh(quad, {}));
    REQUIRE_FALSE(finishMesh(mirrored, {}));
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK(quad.normals[i] == Vec3{0, 0, 1});
        CHECK(quad.tangents[i][0] == doctest::Approx(1.0f));
        CHECK(quad.tangents[i][3] == 1.0f);
        CHECK(mirrored.tangents[i][0] == doctest::Approx(-1.0f));
        // cross(N, T) = cross(+Z, -X) = -Y while v still grows along +Y: mirrored.
        CHECK(mirrored.tangents[i][3] == -1.0f);
    }
    // On the sphere the tangents are unit, orthogonal to the normals and point along increasing u.
    Mesh sphere = meshharness::sphere();
    sphere.normals.clear();  // generated too
    REQUIRE_FALSE(finishMesh(sphere, {}));
    std::vector<bool> used(sphere.positions.size(), false);
    for (const auto& tri : sphere.triangles)
        for (std::uint32_t v : tri) used[v] = true;
    for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
        if (!used[i]) continue;  // the seam's copy of each pole
        const Vec3 t{sphere.tangents[i][0], sphere.tangents[i][1], sphere.tangents[i][2]};
        CHECK(length(t) == doctest::Approx(1.0f).epsilon(1e-5));
        CHECK(std::abs(dot(t, sphere.normals[i])) < 1e-5f);
        CHECK(dot(sphere.normals[i], normalizeOr(sphere.positions[i], Vec3{0, 0, 0})) > 0.97f);
    }
}

TEST_CASE("mesh: a vertex shared by a mirrored and an unmirrored triangle is split, each keeping its handedness") {
    // Two triangles of one quad sharing vertices 0 and 2; the second's uvs are mirrored across the diagonal,
    // so at 0 and 2 one corner is right-handed and one left-handed.
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.uvSets = {{{0, 0}, {1, 0}, {1, 1}, {1, 0}}};
    m.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    REQUIRE_FALSE(finishMesh(m, {}));
    // One copy each of vertices 0 and 2, for the corners of the handedness fewer have (a tie: the mirrored).
    REQUIRE(m.positions.size() == 6);
    CHECK(m.triangles[0] == std::array<std::uint32_t, 3>{0, 1, 2});
    CHECK(m.triangles[1] == std::array<std::uint32_t, 3>{4, 5, 3});
    for (std::uint32_t copy : {4u, 5u}) {
        const std::uint32_t original = copy == 4 ? 0 : 2;
        CHECK(m.positions[copy] == m.positions[original]);
        CHECK(m.uvs()[copy] == m.uvs()[original]);
        CHECK(m.colors[copy] == m.colors[original]);
        CHECK(m.normals[copy] == m.normals[original]);
    }
    for (std::uint32_t v : m.triangles[0]) CHECK(m.tangents[v][3] == 1.0f);
    for (std::uint32_t v : m.triangles[1]) CHECK(m.tangents[v][3] == -1.0f);
    // Each side's tangent is its own dP/du: +X on the first triangle; on the mirrored one u grows along +Y.
    for (std::uint32_t v : m.triangles[0]) CHECK(m.tangents[v][0] == doctest::Approx(1.0f));
    for (std::uint32_t v : m.triangles[1]) CHECK(m.tangents[v][1] == doctest::Approx(1.0f));
    // A consistently mirrored quad has nothing to split.
    Mesh whole;
    whole.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    whole.uvSets = {{{1, 0}, {0, 0}, {0, 1}, {1, 1}}};
    whole.triangles = {{0, 1, 2}, {0, 2, 3}};
    REQUIRE_FALSE(finishMesh(whole, {}));
    CHECK(whole.positions.size() == 4);
}

TEST_CASE("mesh: the uv set is chosen with uvSet and must exist") {
    mxkit_test::TempTree dir;
    meshharness::writeObj(meshharness::cube(), dir / "cube.obj");
    MeshReadOptions options;
    options.uvSet = 1;
    CHECK(contains(readError(dir / "cube.obj", options), "uv set 1 does not exist: the mesh has 1 (0..0)"));
    Mesh twoSets = meshharness::cube();
    twoSets.uvSets.push_back(twoSets.uvSets[0]);
    for (Vec2& uv : twoSets.uvSets[1]) uv[0] = 1.0f - uv[0];
    REQUIRE_FALSE(finishMesh(twoSets, options));
    CHECK(twoSets.uvSet == 1);
    CHECK(twoSets.uvs()[1][0] == 1.0f - twoSets.uvSets[0][1][0]);
    CHECK(twoSets.tangents[0][3] == -1.0f);  // the mirrored second set's tangents
}

TEST_CASE("mesh: hostile indices, counts and hierarchies are errors, not reads out of bounds or hangs") {
    mxkit_test::TempTree dir;
    // tinyobjloader only warns about a face index past the end.
    CHECK(contains(readError(dir.write("far.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 99/3\n")),
                   "names a vertex, uv or normal that the file does not have"));
    CHECK(contains(readError(dir.write("faruv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/7 3/1\n")),
                   "names a vertex, uv or normal that the file does not have"));
    // An `mtllib` opens nothing: a missing material file is no error, and none is read.
    CHECK(readMesh(dir.write("mtl.obj", "mtllib /nonexistent/x.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                        "f 1/1 2/2 3/3\n")).mesh);
    auto gltfWith = [&](const std::string& name, const std::string& from, const std::string& to) {
        meshharness::writeGltf(meshharness::cube(), dir / (name + ".gltf"));
        std::ifstream in(dir / (name + ".gltf"));
        std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::size_t at = json.find(from);
        REQUIRE(at != std::string::npos);
        json.replace(at, from.size(), to);
        return dir.write(name + ".gltf", json);
    };
    // A count whose byte size wraps around: refused before anything is allocated or read.
    const std::string huge = readError(gltfWith("huge", "\"componentType\":5125,\"count\":", "\"componentType\":5125,\"count\":4611686018427387905,\"x\":"));
    CHECK((contains(huge, "more than mxkit reads") || contains(huge, "beyond its buffer") || contains(huge, "cannot read glTF")));
    // A node reached twice (two children naming the same node) is refused rather than walked per path.
    CHECK(contains(readError(gltfWith("shared", "\"nodes\":[{\"mesh\":0}]", "\"nodes\":[{\"children\":[1,1]},{\"mesh\":0}]")),
                   "has more than one parent"));
    // A buffer view past the list.
    CHECK_FALSE(readMesh(gltfWith("view", "{\"bufferView\":1,", "{\"bufferView\":9,")).mesh);
}

TEST_CASE("mesh: bad input is a clear error naming the file") {
    mxkit_test::TempTree dir;
    CHECK(contains(readError(dir / "missing.obj"), "cannot read OBJ"));
    CHECK(contains(readError(dir / "missing.gltf"), "cannot read glTF"));
    CHECK(contains(readError(dir.write("mesh.ply", "ply\n")), "unknown mesh format '.ply'"));
    CHECK(contains(readError(dir.write("broken.gltf", "{ not json")), "cannot read glTF"));
    CHECK(contains(readError(dir.write("nouv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")),
                   "no texture coordinates (uv)"));
    CHECK(contains(readError(dir.write("empty.obj", "vt 0 0\n")), "the mesh has no triangles"));
    CHECK(contains(readError(dir.write("mixed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                                    "f 1/1 2/2 3/3\nf 1 3 2\n")),
                   "face corner without texture coordinates"));
    CHECK(contains(readError(dir.write("line.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                                   "f 1/1 2/2 3/3\n")),
                   "triangle 0 is degenerate (zero area in object space)"));
    CHECK(contains(readError(dir.write("flatuv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 1\nvt 0.5 0.5\n"
                                                     "f 1/1 2/2 3/3\n")),
                   "triangle 0 is degenerate in uv space"));
    // A NaN position (glTF stores the bits; an OBJ parser would read "nan" as it pleases).
    Mesh nan = meshharness::cube();
    nan.positions[5][1] = std::nanf("");
    meshharness::writeGlb(nan, dir / "nan.glb");
    CHECK(contains(readError(dir / "nan.glb"), "vertex 5 has a non-finite position"));
    // UVs beyond the unit square: fine with UDIMs, an error without.
    meshharness::writeObj(meshharness::cube(1.0f), dir / "tile1002.obj");
    CHECK(readMesh(dir / "tile1002.obj").mesh);
    MeshReadOptions noUdims;
    noUdims.udims = false;
    CHECK(contains(readError(dir / "tile1002.obj", noUdims), "outside the unit square, and UDIMs are off"));
    // The limits.
    MeshReadOptions small;
    small.limits.maxTriangles = 11;
    CHECK(contains(readError(dir / "tile1002.obj", small), "12 triangles, more than the limit of 11"));
    small.limits = {};
    small.limits.maxVertices = 23;
    CHECK(contains(readError(dir / "tile1002.obj", small), "more vertices than the limit of 23"));
    // An index beyond the vertices of a glTF primitive.
    Mesh outOfRange = meshharness::cube();
    outOfRange.triangles[3][1] = 99;
    meshharness::writeGlb(outOfRange, dir / "index.glb");
    CHECK(contains(readError(dir / "index.glb"), "index 99 is beyond the primitive's 24 vertices"));
}
