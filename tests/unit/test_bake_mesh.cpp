// Baking onto a mesh's uv layout: each texel holds the graph's value at the surface point it shows.

#include "bake_harness.h"

#include <cmath>

#include "mesh_harness.h"
#include "mxkit/bake/mesh_surface.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/mesh/uv_raster.h"

using namespace mxkit;
using namespace bakeharness;

namespace {

// 2 * position + 0.5 * normal: depends on both, and tells the cube's faces apart.
const char* kGraph = R"(
  <nodegraph name="g">
    <position name="p" type="vector3" />
    <normal name="n" type="vector3" />
    <multiply name="p2" type="vector3"><input name="in1" type="vector3" nodename="p" /><input name="in2" type="float" value="2" /></multiply>
    <multiply name="n2" type="vector3"><input name="in1" type="vector3" nodename="n" /><input name="in2" type="float" value="0.5" /></multiply>
    <add name="sum" type="vector3"><input name="in1" type="vector3" nodename="p2" /><input name="in2" type="vector3" nodename="n2" /></add>
    <output name="out" type="vector3" nodename="sum" />
  </nodegraph>
)";

mesh::Mesh load(const fs::path& path) {
    mesh::MeshReadResult r = mesh::readMesh(path);
    REQUIRE_MESSAGE(r.mesh, r.error);
    return std::move(*r.mesh);
}

// Two unit cubes, the second one tile to the right in uv (tiles 1001 and 1002); not finished (no tangents).
mesh::Mesh twoTileCube() {
    mesh::Mesh two = meshharness::cube();
    const mesh::Mesh second = meshharness::cube(1.0f);
    const auto base = static_cast<std::uint32_t>(two.positions.size());
    two.positions.insert(two.positions.end(), second.positions.begin(), second.positions.end());
    two.normals.insert(two.normals.end(), second.normals.begin(), second.normals.end());
    two.uvSets[0].insert(two.uvSets[0].end(), second.uvSets[0].begin(), second.uvSets[0].end());
    for (auto tri : second.triangles) two.triangles.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
    return two;
}

bake::BakeResult bakeOnto(const mesh::Mesh& m, const fs::path& output, int width, int height, int padding = 4) {
    const Document doc = document(kGraph);
    bake::BakeOptions options;
    options.element = "g/out";
    options.output = output;
    options.width = width;
    options.height = height;
    options.depth = bake::BitDepth::Float;
    options.threads = 2;
    options.mesh = &m;
    options.padding = padding;
    return bake::bake(doc, standardLibraries(), options);
}

// Every texel equals the program evaluated (as mxeval does) at the texel's surface point; empty texels 0.
void checkAgainstEval(const mesh::Mesh& m, const Image& image, const mesh::UdimTile& tile, int padding) {
    const Document doc = document(kGraph);
    eval::LibraryLookup lookup(doc, standardLibraries());
    eval::CompileResult compiled = eval::compile(doc, "g/out", "", lookup);
    REQUIRE(compiled.program);
    const mesh::TexelMap map = mesh::rasterizeUv(m, tile, image.width, image.height, padding);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::size_t i = map.index(x, y);
            std::vector<float> expected(3, 0.0f);
            if (map.triangle[i] >= 0)
                expected = eval::evaluateAt(*compiled.program,
                                            bake::evalPointOf(mesh::surfaceAt(m, static_cast<std::uint32_t>(map.triangle[i]),
                                                                              map.b1[i], map.b2[i]),
                                                              image.width, image.height))[0];
            for (int c = 0; c < 3; ++c) CHECK(image.at(x, y, c) == expected[static_cast<std::size_t>(c)]);
        }
}

}  // namespace

TEST_CASE("bake mesh: a cube's texels hold the graph at their surface point") {
    Scratch scratch;
    meshharness::writeObj(meshharness::cube(), scratch.root / "cube.obj");
    const mesh::Mesh cube = load(scratch.root / "cube.obj");
    const bake::BakeResult r = bakeOnto(cube, scratch.root / "cube.exr", 64, 32);
    REQUIRE_MESSAGE(r.status == bake::BakeResult::Status::Ok, messages(r));
    const Image image = readImage(scratch.root / "cube.exr");
    checkAgainstEval(cube, image, {}, 4);
    // Independently of the rasteriser: inside a face's cell the value is 2 p + n / 2 of the cube's point.
    int checked = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) {
            mesh::Vec3 p, n;
            if (!meshharness::cubePointAt((x + 0.5f) / 64, 1.0f - (y + 0.5f) / 32, p, n)) continue;
            for (int c = 0; c < 3; ++c) CHECK(image.at(x, y, c) == doctest::Approx(2 * p[c] + 0.5f * n[c]).epsilon(1e-5));
            ++checked;
        }
    CHECK(checked == 6 * 12 * 14);
}

TEST_CASE("bake mesh: a sphere baked from OBJ and from glTF gives the same image, equal to eval") {
    Scratch scratch;
    const mesh::Mesh source = meshharness::sphere();
    meshharness::writeObj(source, scratch.root / "sphere.obj");
    meshharness::writeGltf(source, scratch.root / "sphere.gltf");
    const mesh::Mesh obj = load(scratch.root / "sphere.obj"), gltf = load(scratch.root / "sphere.gltf");
    REQUIRE(bakeOnto(obj, scratch.root / "obj.exr", 48, 48).status == bake::BakeResult::Status::Ok);
    REQUIRE(bakeOnto(gltf, scratch.root / "gltf.exr", 48, 48).status == bake::BakeResult::Status::Ok);
    const Image a = readImage(scratch.root / "obj.exr"), b = readImage(scratch.root / "gltf.exr");
    CHECK(a.pixels == b.pixels);
    checkAgainstEval(obj, a, {}, 4);
    // Surface points lie on the sphere (within the facets' chord error), so 2 p + n / 2 has length ~1.5.
    for (int y = 8; y < 40; ++y)
        for (int x = 0; x < 48; ++x) {
            const float l = std::sqrt(a.at(x, y, 0) * a.at(x, y, 0) + a.at(x, y, 1) * a.at(x, y, 1) + a.at(x, y, 2) * a.at(x, y, 2));
            CHECK(l == doctest::Approx(1.5f).epsilon(0.05));
        }
}

TEST_CASE("bake mesh: a two-tile mesh bakes one image per UDIM tile") {
    Scratch scratch;
    mesh::Mesh two = twoTileCube();
    meshharness::writeObj(two, scratch.root / "two.obj");
    const mesh::Mesh m = load(scratch.root / "two.obj");
    // Tiled: the name needs <UDIM>.
    CHECK(bakeOnto(m, scratch.root / "two.exr", 32, 16).status == bake::BakeResult::Status::Usage);
    const bake::BakeResult r = bakeOnto(m, scratch.root / "two.<UDIM>.exr", 32, 16);
    REQUIRE_MESSAGE(r.status == bake::BakeResult::Status::Ok, messages(r));
    CHECK(r.udimSource == "mesh");
    CHECK(scratch.files(scratch.root) == std::vector<std::string>{"two.1001.exr", "two.1002.exr", "two.obj"});
    const Image a = readImage(scratch.root / "two.1001.exr"), b = readImage(scratch.root / "two.1002.exr");
    checkAgainstEval(m, a, {0, 0}, 4);
    checkAgainstEval(m, b, {1, 0}, 4);
    CHECK(a.pixels == b.pixels);  // the same cube, one tile apart in u
}

TEST_CASE("bake mesh: each tile's texel map is rasterised once for all its outputs, within the memory budget") {
    mesh::Mesh two = twoTileCube();
    REQUIRE_FALSE(mesh::finishMesh(two, {}));
    const mesh::UdimTile first{0, 0}, next{1, 0};
    const mesh::TexelMap expectFirst = mesh::rasterizeUv(two, first, 32, 16, 2), expectNext = mesh::rasterizeUv(two, next, 32, 16, 2);
    auto same = [](const mesh::TexelMap& a, const mesh::TexelMap& b) {
        return a.tile == b.tile && a.triangle == b.triangle && a.b1 == b.b1 && a.b2 == b.b2 && a.state == b.state;
    };
    // Outputs are baked tile after tile, output after output: 1001, 1002, 1001, 1002, 1001, 1002.
    auto bakeThreeOutputs = [&](bake::MeshBakeSurface& surface) {
        for (int output = 0; output < 3; ++output) {
            CHECK(same(surface.texels(first), expectFirst));
            CHECK(same(surface.texels(next), expectNext));
        }
    };
    bake::MeshBakeSurface roomy(two, 32, 16, 2);
    bakeThreeOutputs(roomy);
    CHECK(roomy.rasterizations() == 2);
    // No room: every tile is rasterised again for each output (only the last one is at hand).
    bake::MeshBakeSurface none(two, 32, 16, 2, nullptr, 1, 0);
    bakeThreeOutputs(none);
    CHECK(none.rasterizations() == 6);
    // Room for one map: 1001 is kept; 1002, the last one rasterised, stays at hand between 1001's uses.
    bake::MeshBakeSurface one(two, 32, 16, 2, nullptr, 1, expectFirst.bytes());
    bakeThreeOutputs(one);
    CHECK(one.rasterizations() == 2);
    CHECK(expectFirst.bytes() == 13u * 32u * 16u);
}

TEST_CASE("bake mesh: padding fills the rings around the islands, and uvs without a tile are refused") {
    Scratch scratch;
    const mesh::Mesh cube = meshharness::cube();
    mesh::Mesh m = cube;
    REQUIRE_FALSE(mesh::finishMesh(m, {}));
    for (int padding : {0, 2}) {
        const fs::path out = scratch.root / ("pad" + std::to_string(padding) + ".exr");
        REQUIRE(bakeOnto(m, out, 64, 32, padding).status == bake::BakeResult::Status::Ok);
        const Image image = readImage(out);
        checkAgainstEval(m, image, {}, padding);
        const mesh::TexelMap map = mesh::rasterizeUv(m, {}, 64, 32, padding);
        int nonZero = 0;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 64; ++x)
                if (image.at(x, y, 0) != 0 || image.at(x, y, 1) != 0 || image.at(x, y, 2) != 0) ++nonZero;
        // Padding texels are exactly those within `padding` texels (Chebyshev) of a covered one.
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 64; ++x) {
                if (map.state[map.index(x, y)] == mesh::TexelState::Covered) continue;
                bool near = false;
                for (int dy = -padding; dy <= padding; ++dy)
                    for (int dx = -padding; dx <= padding; ++dx) {
                        const int nx = x + dx, ny = y + dy;
                        if (nx >= 0 && ny >= 0 && nx < 64 && ny < 32 && map.state[map.index(nx, ny)] == mesh::TexelState::Covered)
                            near = true;
                    }
                CHECK((map.state[map.index(x, y)] == mesh::TexelState::Padding) == near);
            }
        if (padding > 0) CHECK(map.count(mesh::TexelState::Padding) > 0);
        CHECK(static_cast<std::size_t>(nonZero) <= map.count(mesh::TexelState::Covered) + map.count(mesh::TexelState::Padding));
        CHECK(static_cast<std::size_t>(nonZero) > map.count(mesh::TexelState::Covered) * 9 / 10 + map.count(mesh::TexelState::Padding) * 9 / 10);
    }
    mesh::Mesh negative = cube;
    for (mesh::Vec2& uv : negative.uvSets[0]) uv[0] -= 0.5f;
    REQUIRE_FALSE(mesh::finishMesh(negative, {}));
    const bake::BakeResult r = bakeOnto(negative, scratch.root / "neg.exr", 8, 8);
    CHECK(r.status == bake::BakeResult::Status::Usage);
    CHECK(messages(r).find("outside the UDIM range 1001..1100") != std::string::npos);
    CHECK_FALSE(fs::exists(scratch.root / "neg.exr"));
}

TEST_CASE("bake mesh: a normal encoded in the mesh's tangent space decodes back through normalmap") {
    // D, a direction tilted off the surface normal along the frame, encoded as (D.T, D.B, D.N) / 2 + 1/2;
    // normalmap reading the baked image at each covered texel rebuilds D from the same frame.
    const char* kDirection = R"(
    <tangent name="t" type="vector3" /><bitangent name="b" type="vector3" /><normal name="n" type="vector3" />
    <multiply name="t5" type="vector3"><input name="in1" type="vector3" nodename="t" /><input name="in2" type="float" value="0.5" /></multiply>
    <multiply name="b3" type="vector3"><input name="in1" type="vector3" nodename="b" /><input name="in2" type="float" value="-0.3" /></multiply>
    <add name="nt" type="vector3"><input name="in1" type="vector3" nodename="n" /><input name="in2" type="vector3" nodename="t5" /></add>
    <add name="ntb" type="vector3"><input name="in1" type="vector3" nodename="nt" /><input name="in2" type="vector3" nodename="b3" /></add>
    <normalize name="d" type="vector3"><input name="in" type="vector3" nodename="ntb" /></normalize>)";
    const std::string body = std::string("<nodegraph name=\"enc\">") + kDirection + R"(
    <dotproduct name="x" type="float"><input name="in1" type="vector3" nodename="d" /><input name="in2" type="vector3" nodename="t" /></dotproduct>
    <dotproduct name="y" type="float"><input name="in1" type="vector3" nodename="d" /><input name="in2" type="vector3" nodename="b" /></dotproduct>
    <dotproduct name="z" type="float"><input name="in1" type="vector3" nodename="d" /><input name="in2" type="vector3" nodename="n" /></dotproduct>
    <combine3 name="xyz" type="vector3"><input name="in1" type="float" nodename="x" /><input name="in2" type="float" nodename="y" /><input name="in3" type="float" nodename="z" /></combine3>
    <multiply name="half" type="vector3"><input name="in1" type="vector3" nodename="xyz" /><input name="in2" type="float" value="0.5" /></multiply>
    <add name="enc01" type="vector3"><input name="in1" type="vector3" nodename="half" /><input name="in2" type="float" value="0.5" /></add>
    <output name="out" type="vector3" nodename="enc01" />
  </nodegraph>
  <nodegraph name="dir">)" + kDirection + R"(
    <output name="out" type="vector3" nodename="d" />
  </nodegraph>
  <nodegraph name="dec">
    <image name="img" type="vector3"><input name="file" type="filename" value="enc.exr" /></image>
    <normalmap name="nm" type="vector3"><input name="in" type="vector3" nodename="img" /></normalmap>
    <output name="out" type="vector3" nodename="nm" />
  </nodegraph>
)";
    Scratch scratch;
    // The sphere (generated tangents) and a quad with mirrored uvs (handedness -1).
    mesh::Mesh mirrored;
    mirrored.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    mirrored.uvSets = {{{0.875f, 0.125f}, {0.125f, 0.125f}, {0.125f, 0.875f}, {0.875f, 0.875f}}};
    mirrored.triangles = {{0, 1, 2}, {0, 2, 3}};
    mesh::Mesh sphere = meshharness::sphere();
    for (mesh::Mesh* m : {&sphere, &mirrored}) {
        REQUIRE_FALSE(mesh::finishMesh(*m, {}));
        const Document doc = document(body, (scratch.root / "nm.mtlx").string());
        bake::BakeOptions options;
        options.element = "enc/out";
        options.output = scratch.root / "enc.exr";
        options.width = options.height = 32;
        options.depth = bake::BitDepth::Float;
        options.threads = 1;
        options.mesh = m;
        const bake::BakeResult r = bake::bake(doc, standardLibraries(), options);
        REQUIRE_MESSAGE(r.status == bake::BakeResult::Status::Ok, messages(r));
        eval::LibraryLookup lookup(doc, standardLibraries());
        eval::CompileResult dec = eval::compile(doc, "dec/out", "", lookup), dir = eval::compile(doc, "dir/out", "", lookup);
        REQUIRE(dec.program);
        REQUIRE(dir.program);
        const mesh::TexelMap map = mesh::rasterizeUv(*m, {}, 32, 32);
        std::size_t checked = 0;
        for (std::size_t i = 0; i < map.state.size(); ++i) {
            if (map.state[i] != mesh::TexelState::Covered) continue;
            const eval::EvalPoint p = bake::evalPointOf(
                mesh::surfaceAt(*m, static_cast<std::uint32_t>(map.triangle[i]), map.b1[i], map.b2[i]), 32, 32);
            const std::vector<float> decoded = eval::evaluateAt(*dec.program, p)[0], want = eval::evaluateAt(*dir.program, p)[0];
            for (int c = 0; c < 3; ++c) CHECK(decoded[static_cast<std::size_t>(c)] == doctest::Approx(want[static_cast<std::size_t>(c)]).epsilon(1e-4));
            ++checked;
        }
        CHECK(checked > 100);
        if (m == &mirrored) CHECK(m->tangents[0][3] == -1.0f);
    }
}
