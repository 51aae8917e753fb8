// A mesh bake's spaces and steps: world space under a transform, the mesh's own dP/du for derivative nodes,
// supersampling within the triangles, and normal inputs baked in the mesh's tangent space.

#include "bake_harness.h"

#include <cmath>

#include "mesh_harness.h"
#include "mxkit/bake/mesh_surface.h"
#include "mxkit/eval/compiler.h"
#include "mxkit/eval/context.h"
#include "mxkit/eval/library_lookup.h"
#include "mxkit/eval/transform.h"
#include "mxkit/io/reader.h"
#include "mxkit/mesh/uv_raster.h"

using namespace mxkit;
using namespace bakeharness;

namespace {

// Rotate 90 degrees about Z after scaling by (2, 1, 0.5), then move by (10, -3, 4): as column vectors
// world = A p + t with A p = (-y, 2x, z / 2). Written in MaterialX's matrix44 order (rows; p' = p M).
const char* kMatrix = "0,2,0,0, -1,0,0,0, 0,0,0.5,0, 10,-3,4,1";

mesh::Vec3 worldPoint(const mesh::Vec3& p) { return {-p[1] + 10.0f, 2.0f * p[0] - 3.0f, 0.5f * p[2] + 4.0f}; }
// Normals by the inverse transpose, R S^-1: (-y, x / 2, 2 z), renormalised.
mesh::Vec3 worldNormal(const mesh::Vec3& n) {
    const mesh::Vec3 v{-n[1], 0.5f * n[0], 2.0f * n[2]};
    const float l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return {v[0] / l, v[1] / l, v[2] / l};
}

eval::SpaceTransform transform() {
    eval::SpaceTransformResult r = eval::parseSpaceTransform(kMatrix);
    REQUIRE_MESSAGE(r.transform, r.error);
    return *r.transform;
}

eval::Program compileOrFail(const Document& doc, const std::string& element) {
    eval::LibraryLookup lookup(doc, standardLibraries());
    eval::CompileResult r = eval::compile(doc, element, "", lookup);
    std::string why;
    for (const Diagnostic& d : r.diagnostics) why += formatDiagnostic(d) + "\n";
    REQUIRE_MESSAGE(r.program, element << ": " << why);
    return std::move(*r.program);
}

// The same geometric nodes in object and in world space.
const char* kSpaces = R"(
  <nodegraph name="g">
    <position name="po" type="vector3"><input name="space" type="string" value="object" /></position>
    <position name="pw" type="vector3"><input name="space" type="string" value="world" /></position>
    <normal name="nm" type="vector3"><input name="space" type="string" value="model" /></normal>
    <normal name="nw" type="vector3"><input name="space" type="string" value="world" /></normal>
    <tangent name="tw" type="vector3"><input name="space" type="string" value="world" /></tangent>
    <bitangent name="bw" type="vector3"><input name="space" type="string" value="world" /></bitangent>
    <transformpoint name="tp" type="vector3"><input name="in" type="vector3" value="1, 2, 3" /><input name="fromspace" type="string" value="object" /><input name="tospace" type="string" value="world" /></transformpoint>
    <transformpoint name="back" type="vector3"><input name="in" type="vector3" nodename="pw" /><input name="fromspace" type="string" value="world" /><input name="tospace" type="string" value="object" /></transformpoint>
    <transformvector name="tv" type="vector3"><input name="in" type="vector3" value="1, 2, 3" /><input name="fromspace" type="string" value="object" /><input name="tospace" type="string" value="world" /></transformvector>
    <transformnormal name="tn" type="vector3"><input name="in" type="vector3" value="0, 0, 3" /><input name="fromspace" type="string" value="object" /><input name="tospace" type="string" value="world" /></transformnormal>
    <multiply name="n2" type="vector3"><input name="in1" type="vector3" nodename="nw" /><input name="in2" type="float" value="0.5" /></multiply>
    <add name="world" type="vector3"><input name="in1" type="vector3" nodename="pw" /><input name="in2" type="vector3" nodename="n2" /></add>
    <multiply name="m2" type="vector3"><input name="in1" type="vector3" nodename="nm" /><input name="in2" type="float" value="0.5" /></multiply>
    <add name="object" type="vector3"><input name="in1" type="vector3" nodename="po" /><input name="in2" type="vector3" nodename="m2" /></add>
    <output name="po" type="vector3" nodename="po" />
    <output name="pw" type="vector3" nodename="pw" />
    <output name="nw" type="vector3" nodename="nw" />
    <output name="tw" type="vector3" nodename="tw" />
    <output name="bw" type="vector3" nodename="bw" />
    <output name="tp" type="vector3" nodename="tp" />
    <output name="back" type="vector3" nodename="back" />
    <output name="tv" type="vector3" nodename="tv" />
    <output name="tn" type="vector3" nodename="tn" />
    <output name="world" type="vector3" nodename="world" />
    <output name="object" type="vector3" nodename="object" />
  </nodegraph>
)";

void checkVector(const std::vector<float>& got, const mesh::Vec3& want, double epsilon = 1e-5) {
    REQUIRE(got.size() == 3);
    for (int c = 0; c < 3; ++c) CHECK(got[static_cast<std::size_t>(c)] == doctest::Approx(want[static_cast<std::size_t>(c)]).epsilon(epsilon));
}

bake::BakeResult bakeGraph(const Document& doc, const std::string& element, const mesh::Mesh& m, const fs::path& output,
                           int size, const eval::SpaceTransform* toWorld, int samples = 1) {
    bake::BakeOptions options;
    options.element = element;
    options.output = output;
    options.width = options.height = size;
    options.depth = bake::BitDepth::Float;
    options.threads = 2;
    options.mesh = &m;
    options.toWorld = toWorld;
    options.samples = samples;
    return bake::bake(doc, standardLibraries(), options);
}

}  // namespace

TEST_CASE("transform: 16 numbers in MaterialX's matrix44 order, and bad matrices refused with the reason") {
    const eval::SpaceTransform t = transform();
    float lanes[3 * eval::kBatchSize] = {};
    lanes[0] = 1, lanes[eval::kBatchSize] = 2, lanes[2 * eval::kBatchSize] = 3;
    eval::transformLanes(&t, true, eval::VectorKind::Point, lanes, lanes, 1);
    CHECK(lanes[0] == doctest::Approx(8.0f));
    CHECK(lanes[eval::kBatchSize] == doctest::Approx(-1.0f));
    CHECK(lanes[2 * eval::kBatchSize] == doctest::Approx(5.5f));
    eval::transformLanes(&t, false, eval::VectorKind::Point, lanes, lanes, 1);
    CHECK(lanes[0] == doctest::Approx(1.0f));
    CHECK(lanes[eval::kBatchSize] == doctest::Approx(2.0f));
    CHECK(lanes[2 * eval::kBatchSize] == doctest::Approx(3.0f));
    // White space alone separates as well as commas.
    CHECK(eval::parseSpaceTransform("1 0 0 0\n0 1 0 0\n0 0 1 0\n5 6 7 1").transform);

    auto refused = [](const char* text) {
        eval::SpaceTransformResult r = eval::parseSpaceTransform(text);
        CHECK_FALSE(r.transform);
        return r.error;
    };
    CHECK(refused("1,0,0") == "a matrix has 16 numbers (4 rows of 4), this has 3");
    CHECK(refused("1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1,9").find("more ('9' is the 17th)") != std::string::npos);
    CHECK(refused("1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,one") == "'one' (number 16 of the matrix) is not a number");
    CHECK(refused("1,0,0,0,0,nan,0,0,0,0,1,0,0,0,0,1") == "number 6 of the matrix is not finite (nan)");
    CHECK(refused("1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1e999").find("is not a number") != std::string::npos);
    CHECK(refused("1,0,0,0,0,0,0,0,0,0,1,0,0,0,0,1").find("the matrix is singular") != std::string::npos);
    CHECK(refused("1,0,0,0,2,4,0,0,0,0,1,0,0,0,0,1e-12").find("not (0, 0, 0, 1)") != std::string::npos);
    CHECK(refused("1,0,0,1,0,1,0,0,0,0,1,0,0,0,0,1").find("a projection is no placement") != std::string::npos);
    mxkit_test::TempTree dir;
    eval::SpaceTransformResult missing = eval::readSpaceTransform(dir / "none.txt");
    CHECK_FALSE(missing.transform);
    CHECK(missing.error == (dir / "none.txt").string() + ": cannot be read");
}

TEST_CASE("transform: geometric and transform nodes give object and world space apart under a transform") {
    const Document doc = document(kSpaces);
    const eval::SpaceTransform t = transform();
    eval::EvalPoint p;
    p.uv = {0.25f, 0.5f};
    p.position = std::array<float, 3>{0.3f, 0.2f, 0.1f};
    p.normal = {0.6f, 0.0f, 0.8f};
    p.tangent = {0.8f, 0.0f, -0.6f};
    p.bitangent = {0.0f, 1.0f, 0.0f};
    auto at = [&](const char* output, const eval::SpaceTransform* toWorld) {
        eval::EvalPoint q = p;
        q.toWorld = toWorld;
        return eval::evaluateAt(compileOrFail(doc, std::string("g/") + output), q).at(0);
    };
    checkVector(at("po", &t), {0.3f, 0.2f, 0.1f});
    checkVector(at("pw", &t), worldPoint({0.3f, 0.2f, 0.1f}));
    checkVector(at("back", &t), {0.3f, 0.2f, 0.1f});
    checkVector(at("nw", &t), worldNormal({0.6f, 0.0f, 0.8f}));
    // Tangents by A, renormalised: (0, 1.6, -0.3) / |.|, still perpendicular to the world normal.
    const float l = std::sqrt(1.6f * 1.6f + 0.3f * 0.3f);
    checkVector(at("tw", &t), {0.0f, 1.6f / l, -0.3f / l});
    checkVector(at("bw", &t), {-1.0f, 0.0f, 0.0f});
    checkVector(at("tp", &t), {8.0f, -1.0f, 5.5f});
    checkVector(at("tv", &t), {-2.0f, 2.0f, 1.5f});
    checkVector(at("tn", &t), {0.0f, 0.0f, 1.0f});
    // Without a transform the spaces are one: world values are the object's.
    checkVector(at("pw", nullptr), {0.3f, 0.2f, 0.1f});
    checkVector(at("nw", nullptr), {0.6f, 0.0f, 0.8f});
    checkVector(at("tp", nullptr), {1.0f, 2.0f, 3.0f});
}

TEST_CASE("bake mesh: under a transform, world-space texels equal eval at their surface point, object-space ones stay") {
    Scratch scratch;
    mesh::Mesh sphere = meshharness::sphere();
    REQUIRE_FALSE(mesh::finishMesh(sphere, {}));
    const Document doc = document(kSpaces);
    const eval::SpaceTransform t = transform();
    const int size = 32;
    for (const char* space : {"world", "object"}) {
        const fs::path out = scratch.root / (std::string(space) + ".exr");
        const bake::BakeResult r = bakeGraph(doc, std::string("g/") + space, sphere, out, size, &t);
        REQUIRE_MESSAGE(r.status == bake::BakeResult::Status::Ok, messages(r));
        const Image image = readImage(out);
        const eval::Program program = compileOrFail(doc, std::string("g/") + space);
        const mesh::TexelMap map = mesh::rasterizeUv(sphere, {}, size, size);
        std::size_t checked = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const std::size_t i = map.index(x, y);
                if (map.triangle[i] < 0) continue;
                const mesh::SurfaceSample s = mesh::surfaceAt(sphere, static_cast<std::uint32_t>(map.triangle[i]), map.b1[i], map.b2[i]);
                const std::vector<float> expected = eval::evaluateAt(program, bake::evalPointOf(s, size, size, &t))[0];
                // By hand: p + n / 2 in object space, or A p + t + n_world / 2.
                mesh::Vec3 byHand;
                if (std::string(space) == "world") {
                    const mesh::Vec3 pw = worldPoint(s.position), nw = worldNormal(s.normal);
                    byHand = {pw[0] + 0.5f * nw[0], pw[1] + 0.5f * nw[1], pw[2] + 0.5f * nw[2]};
                } else {
                    byHand = {s.position[0] + 0.5f * s.normal[0], s.position[1] + 0.5f * s.normal[1], s.position[2] + 0.5f * s.normal[2]};
                }
                for (int c = 0; c < 3; ++c) {
                    CHECK(image.at(x, y, c) == expected[static_cast<std::size_t>(c)]);
                    CHECK(image.at(x, y, c) == doctest::Approx(byHand[static_cast<std::size_t>(c)]).epsilon(1e-5));
                }
                ++checked;
            }
        CHECK(checked > 500);
    }
}

TEST_CASE("bake mesh: derivative nodes step by the mesh's dP/du and dP/dv, not by the unit tangent") {
    // A quad 3 wide and 2 high over the unit uv square: dP/du = (3, 0, 0), dP/dv = (0, 2, 0).
    mesh::Mesh quad;
    quad.positions = {{0, 0, 0}, {3, 0, 0}, {3, 2, 0}, {0, 2, 0}};
    quad.uvSets = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
    quad.triangles = {{0, 1, 2}, {0, 2, 3}};
    REQUIRE_FALSE(mesh::finishMesh(quad, {}));
    const mesh::SurfaceSample s = mesh::surfaceAt(quad, 1, 0.3f, 0.2f);
    checkVector({s.dPdu[0], s.dPdu[1], s.dPdu[2]}, {3, 0, 0});
    checkVector({s.dPdv[0], s.dPdv[1], s.dPdv[2]}, {0, 2, 0});
    // heighttonormal of x + y on the mesh sees slopes 3 and 2 per unit of uv: what heighttonormal of 3x + 2y
    // sees on the unit plane (u, v, 0).
    const Document doc = document(R"(
  <nodegraph name="mesh">
    <position name="p" type="vector3" />
    <dotproduct name="h" type="float"><input name="in1" type="vector3" nodename="p" /><input name="in2" type="vector3" value="1, 1, 0" /></dotproduct>
    <heighttonormal name="n" type="vector3"><input name="in" type="float" nodename="h" /><input name="scale" type="float" value="40" /></heighttonormal>
    <output name="out" type="vector3" nodename="n" />
  </nodegraph>
  <nodegraph name="plane">
    <position name="p" type="vector3" />
    <dotproduct name="h" type="float"><input name="in1" type="vector3" nodename="p" /><input name="in2" type="vector3" value="3, 2, 0" /></dotproduct>
    <heighttonormal name="n" type="vector3"><input name="in" type="float" nodename="h" /><input name="scale" type="float" value="40" /></heighttonormal>
    <output name="out" type="vector3" nodename="n" />
  </nodegraph>
)");
    Scratch scratch;
    const int size = 16;
    REQUIRE(bakeGraph(doc, "mesh/out", quad, scratch.root / "mesh.exr", size, nullptr).status == bake::BakeResult::Status::Ok);
    bake::BakeOptions options;
    options.element = "plane/out";
    options.output = scratch.root / "plane.exr";
    options.width = options.height = size;
    options.depth = bake::BitDepth::Float;
    options.geometry = bake::BakeGeometry::Uv;
    REQUIRE(bake::bake(doc, standardLibraries(), options).status == bake::BakeResult::Status::Ok);
    const Image onMesh = readImage(scratch.root / "mesh.exr"), onPlane = readImage(scratch.root / "plane.exr");
    bool tilted = false;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            for (int c = 0; c < 3; ++c) {
                CHECK(onMesh.at(x, y, c) == doctest::Approx(onPlane.at(x, y, c)).epsilon(1e-3));
                tilted = tilted || std::abs(onMesh.at(x, y, 0) - onMesh.at(x, y, 1)) > 0.01f;
            }
    CHECK(tilted);  // slopes 3 and 2 lean the normal unequally; unit steps would lean it equally
}

TEST_CASE("bake mesh: --samples averages the sample points that lie on the mesh") {
    Scratch scratch;
    mesh::Mesh cube = meshharness::cube();
    REQUIRE_FALSE(mesh::finishMesh(cube, {}));
    const Document doc = document(kSpaces);
    // Not a multiple of the layout's 1/64 grid, so island edges cross texels.
    const int width = 56, height = 28, n = 3;
    bake::BakeOptions options;
    options.element = "g/object";
    options.output = scratch.root / "cube.exr";
    options.width = width;
    options.height = height;
    options.depth = bake::BitDepth::Float;
    options.mesh = &cube;
    options.samples = n;
    const bake::BakeResult r = bake::bake(doc, standardLibraries(), options);
    REQUIRE_MESSAGE(r.status == bake::BakeResult::Status::Ok, messages(r));
    const Image image = readImage(scratch.root / "cube.exr");
    // By hand from the cube's layout: the mean of p + n / 2 over the samples inside a face.
    int partial = 0, whole = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double sum[3] = {0, 0, 0};
            int inside = 0;
            for (int sy = 0; sy < n; ++sy)
                for (int sx = 0; sx < n; ++sx) {
                    mesh::Vec3 p, normal;
                    if (!meshharness::cubePointAt((x + (sx + 0.5) / n) / width, 1.0 - (y + (sy + 0.5) / n) / height, p, normal))
                        continue;
                    for (int c = 0; c < 3; ++c) sum[c] += p[c] + 0.5 * normal[c];
                    ++inside;
                }
            if (inside == 0) continue;
            (inside < n * n ? partial : whole)++;
            for (int c = 0; c < 3; ++c) CHECK(image.at(x, y, c) == doctest::Approx(sum[c] / inside).epsilon(1e-4));
        }
    CHECK(partial > 100);  // the islands' edges, where only some samples are on the mesh
    CHECK(whole > 500);
}

TEST_CASE("bake mesh: a shader's normal input bakes in the mesh's tangent space and decodes back through normalmap") {
    // A world-space normal leaning off the surface's along its world frame and with the position.
    const char* kMaterial = R"(
  <nodegraph name="NG">
    <normal name="n" type="vector3"><input name="space" type="string" value="world" /></normal>
    <tangent name="t" type="vector3"><input name="space" type="string" value="world" /></tangent>
    <position name="p" type="vector3" />
    <multiply name="lean" type="vector3"><input name="in1" type="vector3" nodename="t" /><input name="in2" type="float" value="0.4" /></multiply>
    <multiply name="drift" type="vector3"><input name="in1" type="vector3" nodename="p" /><input name="in2" type="float" value="0.3" /></multiply>
    <add name="a" type="vector3"><input name="in1" type="vector3" nodename="n" /><input name="in2" type="vector3" nodename="lean" /></add>
    <add name="b" type="vector3"><input name="in1" type="vector3" nodename="a" /><input name="in2" type="vector3" nodename="drift" /></add>
    <normalize name="out_n" type="vector3"><input name="in" type="vector3" nodename="b" /></normalize>
    <output name="normal" type="vector3" nodename="out_n" />
  </nodegraph>
  <standard_surface name="SR" type="surfaceshader">
    <input name="normal" type="vector3" nodegraph="NG" output="normal" />
  </standard_surface>
  <surfacematerial name="M" type="material">
    <input name="surfaceshader" type="surfaceshader" nodename="SR" />
  </surfacematerial>
)";
    mesh::Mesh sphere = meshharness::sphere();
    mesh::Mesh mirrored;  // handedness -1
    mirrored.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    mirrored.uvSets = {{{0.875f, 0.125f}, {0.125f, 0.125f}, {0.125f, 0.875f}, {0.875f, 0.875f}}};
    mirrored.triangles = {{0, 1, 2}, {0, 2, 3}};
    const eval::SpaceTransform t = transform();
    const int size = 32;
    for (mesh::Mesh* m : {&sphere, &mirrored}) {
        REQUIRE_FALSE(mesh::finishMesh(*m, {}));
        for (const eval::SpaceTransform* toWorld : {static_cast<const eval::SpaceTransform*>(nullptr), &t}) {
            Scratch scratch;
            const Document source = document(kMaterial, (scratch.root / "mat.mtlx").string());
            bake::BakeOptions options;
            options.output = scratch.root / "out";
            options.width = options.height = size;
            options.format = bake::ImageFormat::Exr;
            options.depth = bake::BitDepth::Float;
            options.mesh = m;
            options.toWorld = toWorld;
            const bake::BakeResult r = bake::bake(source, standardLibraries(), options);
            REQUIRE_MESSAGE(r.status == bake::BakeResult::Status::Ok, messages(r));
            REQUIRE(r.document);
            ReadResult read = readDocumentFromFile(*r.document);
            REQUIRE(read.document);
            const Element* shader = read.document->root.findChild("SR");
            REQUIRE(shader);
            const Element* normal = shader->findChild("normal");
            REQUIRE(normal);
            const eval::Program decoded = compileOrFail(*read.document, std::string(normal->attribute("nodename")));
            const eval::Program original = compileOrFail(source, "NG/normal");
            const mesh::TexelMap map = mesh::rasterizeUv(*m, {}, size, size);
            std::size_t checked = 0;
            float worst = 0.0f;
            for (std::size_t i = 0; i < map.state.size(); ++i) {
                if (map.state[i] != mesh::TexelState::Covered) continue;
                const eval::EvalPoint p = bake::evalPointOf(
                    mesh::surfaceAt(*m, static_cast<std::uint32_t>(map.triangle[i]), map.b1[i], map.b2[i]), size, size, toWorld);
                const std::vector<float> got = eval::evaluateAt(decoded, p)[0], want = eval::evaluateAt(original, p)[0];
                for (int c = 0; c < 3; ++c)
                    worst = std::max(worst, std::abs(got[static_cast<std::size_t>(c)] - want[static_cast<std::size_t>(c)]));
                ++checked;
            }
            INFO("largest difference " << worst << (toWorld ? " with" : " without") << " the transform");
            CHECK(worst < 1e-4f);
            CHECK(checked > 100);
        }
    }
}

TEST_CASE("bake: the flat quad under a transform bakes world-space values, and the same texels without one") {
    Scratch scratch;
    const Document doc = document(kSpaces);
    const eval::SpaceTransform t = transform();
    const int width = 8, height = 4;
    for (const eval::SpaceTransform* toWorld : {static_cast<const eval::SpaceTransform*>(nullptr), &t}) {
        bake::BakeOptions options;
        options.element = "g/world";
        options.output = scratch.root / (toWorld ? "moved.exr" : "still.exr");
        options.width = width;
        options.height = height;
        options.depth = bake::BitDepth::Float;
        options.toWorld = toWorld;
        const bake::BakeResult r = bake::bake(doc, standardLibraries(), options);
        REQUIRE_MESSAGE(r.status == bake::BakeResult::Status::Ok, messages(r));
        const Image image = readImage(options.output);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                // The quad's point (2u - 1, 2v - 1, 0) with normal +Z, placed by the transform or not.
                const eval::EvalPoint p = texelCentre(x, y, width, height);
                const mesh::Vec3 object{(*p.position)[0], (*p.position)[1], 0.0f};
                mesh::Vec3 pw = object, nw{0, 0, 1};
                if (toWorld) pw = worldPoint(object), nw = worldNormal(nw);
                for (int c = 0; c < 3; ++c)
                    CHECK(image.at(x, y, c) == doctest::Approx(pw[static_cast<std::size_t>(c)] + 0.5f * nw[static_cast<std::size_t>(c)]).epsilon(1e-5));
            }
    }
}
