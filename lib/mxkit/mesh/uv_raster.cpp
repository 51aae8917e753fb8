#include "mxkit/mesh/uv_raster.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fmt/format.h>
#include <set>
#include <thread>

#include "mxkit/mesh/vec.h"
#include "mxkit/resolve/filename.h"

namespace mxkit::mesh {

namespace {

// Sub-texel precision of the snapped vertices: 8 bits, as GPU rasterisers use.
constexpr int kSubBits = 8;
constexpr double kSub = 1 << kSubBits;

struct Fixed {
    std::int64_t x, y;
};

// Edge a->b at p, positive on the interior side of a triangle of positive area.
std::int64_t edge(const Fixed& a, const Fixed& b, const Fixed& p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// A centre on the edge a->b belongs to this triangle when the edge is a top or left edge; the same edge seen
// from the neighbour runs b->a and fails the test, so exactly one of the two triangles takes the centre.
bool topLeft(const Fixed& a, const Fixed& b) {
    const std::int64_t dx = b.x - a.x, dy = b.y - a.y;
    return dy > 0 || (dy == 0 && dx < 0);
}

struct Point {
    double x, y;
};

// Barycentrics (of b and c) of the point of triangle abc nearest to p: p's own inside, else its projection
// onto the nearest edge.
void nearestBarycentrics(const Point& p, const Point& a, const Point& b, const Point& c, float& wb, float& wc) {
    const double d = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    const double l1 = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / d;
    const double l2 = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / d;
    if (l1 >= 0.0 && l2 >= 0.0 && l1 + l2 <= 1.0) {
        wb = static_cast<float>(l1);
        wc = static_cast<float>(l2);
        return;
    }
    // The three edges as (start, end, weights at start, weights at end) in (wb, wc).
    const Point* ends[3][2] = {{&a, &b}, {&b, &c}, {&c, &a}};
    const double weights[3][2][2] = {{{0, 0}, {1, 0}}, {{1, 0}, {0, 1}}, {{0, 1}, {0, 0}}};
    double best = INFINITY;
    for (int e = 0; e < 3; ++e) {
        const Point& s = *ends[e][0];
        const Point& t = *ends[e][1];
        const double ex = t.x - s.x, ey = t.y - s.y, len2 = ex * ex + ey * ey;
        const double f = len2 > 0.0 ? std::clamp(((p.x - s.x) * ex + (p.y - s.y) * ey) / len2, 0.0, 1.0) : 0.0;
        const double qx = s.x + f * ex - p.x, qy = s.y + f * ey - p.y, dist = qx * qx + qy * qy;
        if (dist < best) {
            best = dist;
            wb = static_cast<float>(weights[e][0][0] * (1 - f) + weights[e][1][0] * f);
            wc = static_cast<float>(weights[e][0][1] * (1 - f) + weights[e][1][1] * f);
        }
    }
}

// A vertex's uv in texel units of the tile's image, y downwards.
Point texelSpace(const Vec2& uv, const UdimTile& tile, int width, int height) {
    return {(static_cast<double>(uv[0]) - tile.u) * width, (tile.v + 1.0 - static_cast<double>(uv[1])) * height};
}

}  // namespace

std::size_t TexelMap::count(TexelState s) const { return static_cast<std::size_t>(std::count(state.begin(), state.end(), s)); }

std::size_t TexelMap::bytes() const {
    return triangle.size() * sizeof(std::int32_t) + (b1.size() + b2.size()) * sizeof(float) + state.size() * sizeof(TexelState);
}

TileListResult meshTiles(const Mesh& mesh) {
    TileListResult result;
    std::set<UdimTile> tiles;
    const std::vector<Vec2>& uv = mesh.uvs();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
        for (std::uint32_t i : tri)
            for (int k = 0; k < 2; ++k) {
                lo[k] = std::min(lo[k], static_cast<double>(uv[i][k]));
                hi[k] = std::max(hi[k], static_cast<double>(uv[i][k]));
            }
        // Tiles floor(lo) .. ceil(hi) - 1: a bound lying exactly on an integer does not reach the next tile.
        const int u0 = static_cast<int>(std::floor(lo[0])), u1 = static_cast<int>(std::ceil(hi[0])) - 1;
        const int v0 = static_cast<int>(std::floor(lo[1])), v1 = static_cast<int>(std::ceil(hi[1])) - 1;
        if (u0 < 0 || v0 < 0 || u1 >= kUdimTilesPerSide || v1 >= kUdimTilesPerSide) {
            result.error = fmt::format("triangle {} has uvs outside the UDIM range {}..{} (u and v in 0..{}): u {}..{}, v {}..{}",
                                       t, kFirstUdim, kLastUdim, kUdimTilesPerSide, lo[0], hi[0], lo[1], hi[1]);
            return result;
        }
        for (int v = v0; v <= std::max(v0, v1); ++v)
            for (int u = u0; u <= std::max(u0, u1); ++u) tiles.insert(UdimTile{u, v});
    }
    result.tiles.assign(tiles.begin(), tiles.end());
    return result;
}

namespace {

// Runs band(y0, y1) over `threads` bands of the rows 0..height, the first on the calling thread. Each band
// writes only its own rows, and what a row gets does not depend on the others, so the map is the same for
// any number of threads.
template <class Band>
void inRowBands(int height, int threads, const Band& band) {
    threads = std::max(1, std::min(threads, height / 16));
    std::vector<std::thread> others;
    for (int k = 1; k < threads; ++k) others.emplace_back([&band, k, height, threads] { band(height * k / threads, height * (k + 1) / threads); });
    band(0, height / threads);
    for (std::thread& t : others) t.join();
}

}  // namespace

TexelMap rasterizeUv(const Mesh& mesh, const UdimTile& tile, int width, int height, int padding, int threads) {
    TexelMap map;
    map.width = width;
    map.height = height;
    map.tile = tile;
    const std::size_t texels = static_cast<std::size_t>(width) * height;
    map.triangle.assign(texels, -1);
    map.b1.assign(texels, 0.0f);
    map.b2.assign(texels, 0.0f);
    map.state.assign(texels, TexelState::Empty);
    const std::vector<Vec2>& uv = mesh.uvs();

    // Coverage of the rows y0..y1: every triangle in ascending order, so the lowest-numbered keeps a texel.
    auto cover = [&](int bandY0, int bandY1) {
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
            const auto& tri = mesh.triangles[t];
            Point p[3];
            double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
            for (int c = 0; c < 3; ++c) {
                p[c] = texelSpace(uv[tri[c]], tile, width, height);
                lo[0] = std::min(lo[0], p[c].x), hi[0] = std::max(hi[0], p[c].x);
                lo[1] = std::min(lo[1], p[c].y), hi[1] = std::max(hi[1], p[c].y);
            }
            // Texels whose centre (x + 0.5) lies within the bounds, in this band.
            if (hi[0] < 0.0 || hi[1] < bandY0 || lo[0] > width || lo[1] > bandY1) continue;  // another tile's or band's
            const int y0 = std::max(bandY0, static_cast<int>(std::ceil(lo[1] - 0.5)));
            const int y1 = std::min(bandY1 - 1, static_cast<int>(std::floor(hi[1] - 0.5)));
            if (y0 > y1) continue;
            Fixed f[3];
            for (int c = 0; c < 3; ++c) f[c] = {std::llround(p[c].x * kSub), std::llround(p[c].y * kSub)};
            std::int64_t area = edge(f[0], f[1], f[2]);
            if (area == 0) continue;  // thinner than the snapping grid: padding reaches it if anything does
            int order[3] = {0, 1, 2};
            if (area < 0) {
                std::swap(order[1], order[2]);
                area = -area;
            }
            const Fixed& a = f[order[0]];
            const Fixed& b = f[order[1]];
            const Fixed& c = f[order[2]];
            const bool tlBC = topLeft(b, c), tlCA = topLeft(c, a), tlAB = topLeft(a, b);
            const int x0 = std::max(0, static_cast<int>(std::ceil(lo[0] - 0.5)));
            const int x1 = std::min(width - 1, static_cast<int>(std::floor(hi[0] - 0.5)));
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) {
                    const Fixed centre{(static_cast<std::int64_t>(x) << kSubBits) + (1 << (kSubBits - 1)),
                                       (static_cast<std::int64_t>(y) << kSubBits) + (1 << (kSubBits - 1))};
                    const std::int64_t ea = edge(b, c, centre), eb = edge(c, a, centre), ec = edge(a, b, centre);
                    if (!(ea > 0 || (ea == 0 && tlBC)) || !(eb > 0 || (eb == 0 && tlCA)) ||
                        !(ec > 0 || (ec == 0 && tlAB)))
                        continue;
                    const std::size_t i = map.index(x, y);
                    if (map.state[i] != TexelState::Empty) continue;  // an overlap: the lower triangle keeps it
                    map.state[i] = TexelState::Covered;
                    map.triangle[i] = static_cast<std::int32_t>(t);
                    // Weights from the unsnapped vertices: exact at the centre, whatever the snapping did.
                    nearestBarycentrics({x + 0.5, y + 0.5}, p[0], p[1], p[2], map.b1[i], map.b2[i]);
                }
        }
    };
    inRowBands(height, threads, cover);

    // Padding rings: each looks only at the texels filled before it, so ring k is k texels from an island.
    static constexpr int kNeighbours[8][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}, {-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
    std::vector<std::int32_t> before;
    for (int ring = 0; ring < padding; ++ring) {
        before = map.triangle;
        std::atomic<bool> grew{false};
        auto pad = [&](int bandY0, int bandY1) {
            bool grewHere = false;
            for (int y = bandY0; y < bandY1; ++y)
                for (int x = 0; x < width; ++x) {
                    const std::size_t i = map.index(x, y);
                    if (before[i] >= 0) continue;
                    // Of the neighbours' triangles, the one with the surface point nearest to this centre (the
                    // lowest-numbered on a tie): a corner texel takes the corner, not a diagonal's far end.
                    double best = INFINITY;
                    for (const auto& d : kNeighbours) {
                        const int nx = x + d[0], ny = y + d[1];
                        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
                        const std::int32_t t = before[map.index(nx, ny)];
                        if (t < 0 || (t == map.triangle[i])) continue;
                        const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
                        const Point a = texelSpace(uv[tri[0]], tile, width, height);
                        const Point b = texelSpace(uv[tri[1]], tile, width, height);
                        const Point c = texelSpace(uv[tri[2]], tile, width, height);
                        float wb = 0.0f, wc = 0.0f;
                        nearestBarycentrics({x + 0.5, y + 0.5}, a, b, c, wb, wc);
                        const double wa = 1.0 - wb - wc;
                        const double qx = wa * a.x + wb * b.x + wc * c.x - (x + 0.5);
                        const double qy = wa * a.y + wb * b.y + wc * c.y - (y + 0.5);
                        const double dist = qx * qx + qy * qy;
                        if (dist < best || (dist == best && t < map.triangle[i])) {
                            best = dist;
                            map.triangle[i] = t;
                            map.b1[i] = wb;
                            map.b2[i] = wc;
                        }
                    }
                    if (map.triangle[i] >= 0) {
                        map.state[i] = TexelState::Padding;
                        grewHere = true;
                    }
                }
            if (grewHere) grew = true;
        };
        inRowBands(height, threads, pad);
        if (!grew) break;
    }
    return map;
}

namespace {

// Everything of a surface sample but its derivatives. Per texel of a bake, so written to do no work twice:
// no zero-filled sample, one square root per unit vector, the fallback frame only when it is needed.
SurfaceSample interpolated(const Mesh& mesh, std::uint32_t triangle, float b1, float b2) {
    const auto& tri = mesh.triangles[triangle];
    const float w[3] = {1.0f - b1 - b2, b1, b2};
    const std::vector<Vec2>& uv = mesh.uvs();
    SurfaceSample s;
    Vec3 n{0, 0, 0}, t{0, 0, 0};
    s.position = n;
    s.uv = {0, 0};
    float sign = 0.0f;
    for (int c = 0; c < 3; ++c) {
        const std::uint32_t v = tri[c];
        s.position = add(s.position, scale(mesh.positions[v], w[c]));
        n = add(n, scale(mesh.normals[v], w[c]));
        const Vec4& tv = mesh.tangents[v];
        t = add(t, scale(Vec3{tv[0], tv[1], tv[2]}, w[c]));
        sign += tv[3] * w[c];
        s.uv[0] += uv[v][0] * w[c];
        s.uv[1] += uv[v][1] * w[c];
    }
    if (mesh.colors.empty()) {
        s.color = {1, 1, 1, 1};
    } else {
        for (int k = 0; k < 4; ++k) s.color[k] = mesh.colors[tri[0]][k] * w[0] + mesh.colors[tri[1]][k] * w[1] + mesh.colors[tri[2]][k] * w[2];
    }
    s.normal = normalizeOr(n, mesh.normals[tri[0]]);
    const Vec3 orthogonal = sub(t, scale(s.normal, dot(s.normal, t)));
    const float l = length(orthogonal);
    s.tangent = l > 1e-12f && std::isfinite(l) ? scale(orthogonal, 1.0f / l) : anyOrthogonal(s.normal);
    s.bitangent = scale(cross(s.normal, s.tangent), sign < 0.0f ? -1.0f : 1.0f);
    return s;
}

}  // namespace

SurfaceSample surfaceAt(const Mesh& mesh, std::uint32_t triangle, float b1, float b2) {
    SurfaceSample s = interpolated(mesh, triangle, b1, b2);
    uvDerivatives(mesh, triangle, s.dPdu, s.dPdv);
    return s;
}

TriangleDerivatives triangleDerivatives(const Mesh& mesh) {
    TriangleDerivatives d;
    d.dPdu.resize(mesh.triangles.size());
    d.dPdv.resize(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) uvDerivatives(mesh, static_cast<std::uint32_t>(t), d.dPdu[t], d.dPdv[t]);
    return d;
}

SurfaceSample surfaceAt(const Mesh& mesh, const TriangleDerivatives& derivatives, std::uint32_t triangle, float b1, float b2) {
    SurfaceSample s = interpolated(mesh, triangle, b1, b2);
    s.dPdu = derivatives.dPdu[triangle];
    s.dPdv = derivatives.dPdv[triangle];
    return s;
}

void surfaceSamples(const Mesh& mesh, const TexelMap& map, int x, int y, int n, std::vector<SurfaceRef>& out) {
    out.clear();
    // The candidate triangles, ascending, so the first that contains a sample is the lowest-numbered.
    std::int32_t candidates[9];
    int count = 0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= map.width || ny >= map.height) continue;
            const std::int32_t t = map.triangle[map.index(nx, ny)];
            if (t < 0 || std::find(candidates, candidates + count, t) != candidates + count) continue;
            int k = count++;
            for (; k > 0 && candidates[k - 1] > t; --k) candidates[k] = candidates[k - 1];
            candidates[k] = t;
        }
    const std::vector<Vec2>& uv = mesh.uvs();
    Point corners[9][3];
    for (int k = 0; k < count; ++k) {
        const auto& tri = mesh.triangles[static_cast<std::size_t>(candidates[k])];
        for (int c = 0; c < 3; ++c) corners[k][c] = texelSpace(uv[tri[c]], map.tile, map.width, map.height);
    }
    for (int sy = 0; sy < n; ++sy)
        for (int sx = 0; sx < n; ++sx) {
            const Point p{x + (sx + 0.5) / n, y + (sy + 0.5) / n};
            for (int k = 0; k < count; ++k) {
                const Point& a = corners[k][0];
                const Point& b = corners[k][1];
                const Point& c = corners[k][2];
                const double d = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
                const double l1 = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / d;
                const double l2 = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / d;
                if (!(l1 >= 0.0 && l2 >= 0.0 && l1 + l2 <= 1.0)) continue;
                out.push_back({static_cast<std::uint32_t>(candidates[k]), static_cast<float>(l1), static_cast<float>(l2)});
                break;
            }
        }
}

}  // namespace mxkit::mesh
