// Rasterising meshes in uv space: texel-centre coverage, the top-left rule on shared edges, overlaps,
// UDIM tiles, padding, and the surface points the texels carry.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "mesh_harness.h"
#include "mxkit/mesh/uv_raster.h"
#include "temp_tree.h"

using namespace mxkit::mesh;

namespace {

Mesh finished(Mesh m) {
    const auto error = finishMesh(m, {});
    REQUIRE_MESSAGE(!error, *error);
    return m;
}

// A unit-square quad in uv (lo..hi in u and v), two triangles sharing the diagonal lo-hi.
Mesh quad(float lo, float hi) {
    Mesh m;
    m.positions = {{lo, lo, 0}, {hi, lo, 0}, {hi, hi, 0}, {lo, hi, 0}};
    m.uvSets = {{{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

float centreU(const TexelMap& map, int x) { return map.tile.u + (x + 0.5f) / map.width; }
float centreV(const TexelMap& map, int y) { return map.tile.v + 1.0f - (y + 0.5f) / map.height; }

}  // namespace

TEST_CASE("mesh raster: texel centres on a shared edge belong to exactly one triangle") {
    // 16 x 16 texels, quad over texels 4..12: the diagonal passes exactly through 8 texel centres... and the
    // quad's own edges pass between texels. Each triangle alone covers a part; together they cover every
    // centre inside the quad exactly once.
    const Mesh both = finished(quad(0.25f, 0.75f));
    Mesh first = both, second = both;
    first.triangles = {both.triangles[0]};
    second.triangles = {both.triangles[1]};
    const TexelMap a = rasterizeUv(first, {}, 16, 16, 0), b = rasterizeUv(second, {}, 16, 16, 0);
    const TexelMap ab = rasterizeUv(both, {}, 16, 16, 0);
    CHECK(ab.count(TexelState::Covered) == 64);
    CHECK(a.count(TexelState::Covered) + b.count(TexelState::Covered) == 64);
    int onDiagonal = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const std::size_t i = ab.index(x, y);
            const bool inA = a.state[i] == TexelState::Covered, inB = b.state[i] == TexelState::Covered;
            CHECK_FALSE((inA && inB));
            const bool inside = x >= 4 && x < 12 && y >= 4 && y < 12;
            CHECK((inA || inB) == inside);
            if (inside) CHECK(ab.triangle[i] == (inA ? 0 : 1));
            if (inside && x + y == 15) ++onDiagonal;  // centre on the line u = v
        }
    CHECK(onDiagonal == 8);
}

TEST_CASE("mesh raster: overlapping uv islands go to the lowest-numbered triangle") {
    Mesh m = quad(0.25f, 0.75f);
    // The same quad again, mirrored in object space, on the same uvs: triangles 2 and 3 hide under 0 and 1.
    for (int k = 0; k < 4; ++k) {
        Vec3 p = m.positions[k];
        p[2] = 1.0f;
        m.positions.push_back(p);
        m.uvSets[0].push_back(m.uvSets[0][k]);
    }
    m.triangles.push_back({4, 6, 5});  // opposite winding: still the same uv footprint
    m.triangles.push_back({4, 7, 6});
    const TexelMap map = rasterizeUv(finished(m), {}, 16, 16, 0);
    CHECK(map.count(TexelState::Covered) == 64);
    for (std::int32_t t : map.triangle) CHECK(t < 2);
}

TEST_CASE("mesh raster: covered texels carry the surface point at their centre") {
    const Mesh cube = finished(meshharness::cube());
    const TexelMap map = rasterizeUv(cube, {}, 64, 32, 0);
    // Each face's cell holds 12 x 14 texel centres (3/16 of 64, 7/16 of 32); six faces.
    CHECK(map.count(TexelState::Covered) == 6 * 12 * 14);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) {
            const std::size_t i = map.index(x, y);
            if (map.state[i] != TexelState::Covered) continue;
            const SurfaceSample s = surfaceAt(cube, static_cast<std::uint32_t>(map.triangle[i]), map.b1[i], map.b2[i]);
            CHECK(s.uv[0] == doctest::Approx(centreU(map, x)).epsilon(1e-6));
            CHECK(s.uv[1] == doctest::Approx(centreV(map, y)).epsilon(1e-6));
            // On the cube's face: the normal's axis coordinate is +-0.5, the others inside.
            const int face = map.triangle[i] / 2;
            const int axis = face / 2;
            CHECK(s.position[axis] == doctest::Approx(face % 2 ? -0.5f : 0.5f));
            CHECK(s.normal == cube.normals[cube.triangles[static_cast<std::size_t>(map.triangle[i])][0]]);
            CHECK(std::abs(s.position[(axis + 1) % 3]) < 0.5f);
            CHECK(s.color == Vec4{1, 1, 1, 1});
            // The frame is orthonormal and right-handed (no mirrored uvs on this cube).
            CHECK(std::abs(s.tangent[0] * s.normal[0] + s.tangent[1] * s.normal[1] + s.tangent[2] * s.normal[2]) < 1e-6f);
            const Vec3 c{s.normal[1] * s.tangent[2] - s.normal[2] * s.tangent[1],
                         s.normal[2] * s.tangent[0] - s.normal[0] * s.tangent[2],
                         s.normal[0] * s.tangent[1] - s.normal[1] * s.tangent[0]};
            CHECK(c == s.bitangent);
        }
}

TEST_CASE("mesh raster: padding grows islands ring by ring with the nearest edge point") {
    const Mesh m = finished(quad(0.25f, 0.75f));  // texels 4..11 covered in a 16 x 16 image
    for (int padding : {0, 1, 4}) {
        CAPTURE(padding);
        const TexelMap map = rasterizeUv(m, {}, 16, 16, padding);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) {
                const int dx = x < 4 ? 4 - x : x > 11 ? x - 11 : 0, dy = y < 4 ? 4 - y : y > 11 ? y - 11 : 0;
                const int ring = std::max(dx, dy);
                const std::size_t i = map.index(x, y);
                const TexelState expected =
                    ring == 0 ? TexelState::Covered : ring <= padding ? TexelState::Padding : TexelState::Empty;
                CHECK(map.state[i] == expected);
                if (map.state[i] != TexelState::Padding) continue;
                // The surface point is the texel centre clamped onto the quad.
                const SurfaceSample s = surfaceAt(m, static_cast<std::uint32_t>(map.triangle[i]), map.b1[i], map.b2[i]);
                CHECK(s.uv[0] == doctest::Approx(std::clamp(centreU(map, x), 0.25f, 0.75f)).epsilon(1e-6));
                CHECK(s.uv[1] == doctest::Approx(std::clamp(centreV(map, y), 0.25f, 0.75f)).epsilon(1e-6));
            }
    }
    // Rings stop at the image's border and never cross into another tile's texels.
    const TexelMap wide = rasterizeUv(m, {}, 16, 16, 100);
    CHECK(wide.count(TexelState::Empty) == 0);
}

TEST_CASE("mesh raster: the UDIM tiles are the unit squares the triangles cover") {
    Mesh two = meshharness::cube();
    const Mesh second = meshharness::cube(1.0f);
    const auto base = static_cast<std::uint32_t>(two.positions.size());
    two.positions.insert(two.positions.end(), second.positions.begin(), second.positions.end());
    two.normals.insert(two.normals.end(), second.normals.begin(), second.normals.end());
    two.uvSets[0].insert(two.uvSets[0].end(), second.uvSets[0].begin(), second.uvSets[0].end());
    for (auto tri : second.triangles) two.triangles.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
    two = finished(two);
    const TileListResult tiles = meshTiles(two);
    REQUIRE(tiles.error.empty());
    REQUIRE(tiles.tiles.size() == 2);
    CHECK(tiles.tiles[0].number() == 1001);
    CHECK(tiles.tiles[1].number() == 1002);
    // Each tile's image shows its own cube only.
    for (const UdimTile& tile : tiles.tiles) {
        const TexelMap map = rasterizeUv(two, tile, 64, 32, 0);
        CHECK(map.count(TexelState::Covered) == 6 * 12 * 14);
        for (std::size_t i = 0; i < map.triangle.size(); ++i)
            if (map.triangle[i] >= 0) CHECK((map.triangle[i] >= 12) == (tile.u == 1));
    }
    // A quad ending exactly on u = 1 stays in 1001.
    CHECK(meshTiles(finished(quad(0.0f, 1.0f))).tiles == std::vector<UdimTile>{{0, 0}});
    // uvs below 0 or beyond u = 10 have no UDIM.
    CHECK(meshTiles(finished(quad(-0.5f, 0.5f))).error.find("outside the UDIM range 1001..1100") != std::string::npos);
    CHECK_FALSE(meshTiles(finished(quad(9.0f, 10.5f))).error.empty());
    // Nor v from 10 on: UDIM 1101 and beyond are tiles no texture lookup reads (resolve/filename.h).
    Mesh high = quad(0.25f, 0.75f);
    for (auto& t : high.uvSets[0]) t[1] += 10.0f;
    CHECK(meshTiles(finished(high)).error.find("outside the UDIM range 1001..1100") != std::string::npos);
}

TEST_CASE("mesh raster: OBJ and glTF of the same sphere rasterise to the same texels") {
    mxkit_test::TempTree dir;
    const Mesh sphere = meshharness::sphere();
    meshharness::writeObj(sphere, dir / "sphere.obj");
    meshharness::writeGlb(sphere, dir / "sphere.glb");
    const MeshReadResult obj = readMesh(dir / "sphere.obj"), glb = readMesh(dir / "sphere.glb");
    REQUIRE_MESSAGE(obj.mesh, obj.error);
    REQUIRE_MESSAGE(glb.mesh, glb.error);
    const TexelMap a = rasterizeUv(*obj.mesh, {}, 64, 64), b = rasterizeUv(*glb.mesh, {}, 64, 64);
    CHECK(a.triangle == b.triangle);
    CHECK(a.b1 == b.b1);
    CHECK(a.b2 == b.b2);
    // The lat-long layout fills the square but for half of each pole row (one triangle per quad there).
    CHECK(a.count(TexelState::Covered) == 64 * 64 * 7 / 8);
}

TEST_CASE("mesh raster: bands of rows on several threads give the map one thread gives") {
    // Two spheres overlapping in uv (the lower-numbered triangle must win in every band), and padding rings
    // that cross the bands' borders.
    Mesh two = meshharness::sphere(32, 16);
    const auto base = static_cast<std::uint32_t>(two.positions.size());
    const Mesh copy = two;
    two.positions.insert(two.positions.end(), copy.positions.begin(), copy.positions.end());
    two.normals.insert(two.normals.end(), copy.normals.begin(), copy.normals.end());
    two.uvSets[0].insert(two.uvSets[0].end(), copy.uvSets[0].begin(), copy.uvSets[0].end());
    for (auto tri : copy.triangles) two.triangles.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
    // The first in uv 0.3..0.9, the second in 0.05..0.55: they overlap, and padding rings go round both.
    for (std::uint32_t v = 0; v < two.positions.size(); ++v)
        for (float& c : two.uvSets[0][v]) c = v < base ? 0.3f + 0.6f * c : 0.05f + 0.5f * c;
    const Mesh m = finished(two);
    const TexelMap one = rasterizeUv(m, {}, 96, 80, 3, 1);
    CHECK(one.count(TexelState::Padding) > 0);
    for (int threads : {2, 3, 7}) {
        const TexelMap many = rasterizeUv(m, {}, 96, 80, 3, threads);
        CHECK(many.triangle == one.triangle);
        CHECK(many.b1 == one.b1);
        CHECK(many.b2 == one.b2);
        CHECK(many.state == one.state);
    }
}
