#include "mxkit/bake/tile_renderer.h"

#include <algorithm>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>

#include "mxkit/eval/context.h"
#include "mxkit/eval/runtime.h"
#include "mxkit/eval/transform.h"

namespace mxkit::bake {

void samplePoint(const RenderRequest& request, int x, int y, int sx, int sy, float& u, float& v) {
    const double n = request.samples;
    const double fx = (x + (sx + 0.5) / n) / request.grid.width;
    const double fy = (y + (sy + 0.5) / n) / request.grid.height;
    u = static_cast<float>(request.udimU + fx);
    v = static_cast<float>(request.udimV + 1.0 - fy);
}

std::array<float, 3> bakePosition(BakeGeometry geometry, float u, float v, int udimU, int udimV) {
    if (geometry == BakeGeometry::Uv) return {u, v, 0.0f};
    // MaterialX draws the same quad for every UDIM tile: the position spans [-1, 1] over each tile.
    return {2.0f * (u - static_cast<float>(udimU)) - 1.0f, 2.0f * (v - static_cast<float>(udimV)) - 1.0f, 0.0f};
}

float bakePositionPerUv(BakeGeometry geometry) { return geometry == BakeGeometry::Uv ? 1.0f : 2.0f; }

eval::EvalPoint texelPoint(const RenderRequest& request, int x, int y) {
    eval::EvalPoint p;
    RenderRequest centre = request;
    centre.samples = 1;
    samplePoint(centre, x, y, 0, 0, p.uv[0], p.uv[1]);
    p.position = bakePosition(request.geometry, p.uv[0], p.uv[1], request.udimU, request.udimV);
    p.dPdu = {bakePositionPerUv(request.geometry), 0.0f, 0.0f};
    p.dPdv = {0.0f, bakePositionPerUv(request.geometry), 0.0f};
    p.resolution = {request.grid.width, request.grid.height};
    p.footprint = true;
    p.toWorld = request.toWorld;
    return p;
}

namespace {

// The request's output for the batch just run, in the points' tangent frames when it is a normal.
const float* outputOf(const RenderRequest& request, eval::Runtime& runtime, const eval::GeometryBatch& batch, int count,
                      std::array<float, 3 * eval::kBatchSize>& scratch) {
    const float* out = runtime.output(request.output);
    if (!request.tangentSpaceNormal) return out;
    std::copy_n(out, scratch.size(), scratch.begin());
    eval::tangentSpaceLanes(batch, scratch.data(), count);
    return scratch.data();
}

// Geometry of one batch on the plane z = 0: normal +Z, tangent +X, bitangent +Y; position by BakeGeometry.
struct BatchGeometry {
    std::vector<float> texcoord = std::vector<float>(2 * eval::kBatchSize, 0.0f);
    std::vector<float> position = std::vector<float>(3 * eval::kBatchSize, 0.0f);
    std::vector<float> normal = std::vector<float>(3 * eval::kBatchSize, 0.0f);
    std::vector<float> tangent = std::vector<float>(3 * eval::kBatchSize, 0.0f);
    std::vector<float> bitangent = std::vector<float>(3 * eval::kBatchSize, 0.0f);
    std::vector<float> geomcolor = std::vector<float>(4 * eval::kBatchSize, 1.0f);
    std::vector<float> dPdu = std::vector<float>(3 * eval::kBatchSize, 0.0f);
    std::vector<float> dPdv = std::vector<float>(3 * eval::kBatchSize, 0.0f);

    explicit BatchGeometry(BakeGeometry geometry) {
        constexpr int B = eval::kBatchSize;
        std::fill_n(normal.begin() + 2 * B, B, 1.0f);
        std::fill_n(tangent.begin(), B, 1.0f);
        std::fill_n(bitangent.begin() + B, B, 1.0f);
        std::fill_n(dPdu.begin(), B, bakePositionPerUv(geometry));
        std::fill_n(dPdv.begin() + B, B, bakePositionPerUv(geometry));
    }
    void set(const RenderRequest& request, int lane, float u, float v) {
        constexpr int B = eval::kBatchSize;
        texcoord[lane] = u;
        texcoord[B + lane] = v;
        const std::array<float, 3> p = bakePosition(request.geometry, u, v, request.udimU, request.udimV);
        position[lane] = p[0];
        position[B + lane] = p[1];
    }
    // `samples` per side: the points are then a grid `samples` times as fine, and texture lookups filter
    // over one sub-sample's cell and differentiating nodes step one sub-sample, as a bake at `samples`
    // times the resolution box-filtered down would.
    eval::GeometryBatch batch(const TileGrid& grid, int samples, const eval::SpaceTransform* toWorld) const {
        eval::GeometryBatch g;
        g.texcoord = texcoord.data();
        g.position = position.data();
        g.normal = normal.data();
        g.tangent = tangent.data();
        g.bitangent = bitangent.data();
        g.geomcolor = geomcolor.data();
        const std::array<float, 2> texel = eval::texelSizeOf(grid.width, grid.height);
        g.texelSize[0] = texel[0] / static_cast<float>(samples);
        g.texelSize[1] = texel[1] / static_cast<float>(samples);
        g.footprint = true;  // points of a grid: texture lookups filter over the cell between them
        g.dPdu = dPdu.data();
        g.dPdv = dPdv.data();
        g.toWorld = toWorld;
        return g;
    }
};

// A tile on a surface: only the texels that show a point are evaluated, in row-major order, each the mean of
// its points (which a batch boundary may split).
void renderSurfaceTile(const RenderRequest& request, eval::Runtime& runtime, Tile& tile, int components) {
    eval::GeometryBuffers buffers;
    std::array<eval::EvalPoint, eval::kBatchSize> points;
    std::vector<eval::EvalPoint> texelPoints(static_cast<std::size_t>(request.samples) * request.samples);
    std::vector<int> weight(static_cast<std::size_t>(request.grid.tileSize) * request.grid.tileSize, 0);
    int texelOf[eval::kBatchSize];
    int count = 0;
    std::array<float, 3 * eval::kBatchSize> scratch;
    auto flush = [&]() {
        if (count == 0) return;
        buffers.fill(points.data(), count);
        const eval::GeometryBatch batch = buffers.batch();
        runtime.run(batch, count);
        const float* out = outputOf(request, runtime, batch, count, scratch);
        for (int lane = 0; lane < count; ++lane) {
            float* dst = &tile.texels[static_cast<std::size_t>(texelOf[lane]) * components];
            for (int c = 0; c < components; ++c) dst[c] += out[c * eval::kBatchSize + lane];
        }
        count = 0;
    };
    for (int ty = 0; ty < tile.height; ++ty)
        for (int tx = 0; tx < tile.width; ++tx) {
            // The points go straight into the batch when they fit, else through texelPoints.
            const bool fits = count + static_cast<int>(texelPoints.size()) <= eval::kBatchSize;
            eval::EvalPoint* target = fits ? &points[static_cast<std::size_t>(count)] : texelPoints.data();
            const int n = request.surface(tile.x + tx, tile.y + ty, request.samples, target);
            const int texel = ty * request.grid.tileSize + tx;
            weight[static_cast<std::size_t>(texel)] = n;
            for (int k = 0; k < n; ++k) {
                if (!fits) points[static_cast<std::size_t>(count)] = texelPoints[static_cast<std::size_t>(k)];
                texelOf[count++] = texel;
                if (count == eval::kBatchSize) flush();
            }
        }
    flush();
    for (std::size_t texel = 0; texel < weight.size(); ++texel) {
        if (weight[texel] <= 1) continue;
        const float scale = 1.0f / static_cast<float>(weight[texel]);
        for (int c = 0; c < components; ++c) tile.texels[texel * components + static_cast<std::size_t>(c)] *= scale;
    }
}

void renderTile(const RenderRequest& request, eval::Runtime& runtime, BatchGeometry& geometry, Tile& tile) {
    const TileGrid& grid = request.grid;
    const int components = runtime.outputComponents(request.output);
    const int perTexel = request.samples * request.samples;
    placeTile(grid, tile, components);
    if (request.surface) {
        renderSurfaceTile(request, runtime, tile, components);
        return;
    }

    const eval::GeometryBatch batch = geometry.batch(grid, request.samples, request.toWorld);
    // u depends only on a sample's column (texel x, sample x), v only on its row: each worked out once per
    // tile by samplePoint, so every point is the one it gives.
    std::array<float, 3 * eval::kBatchSize> scratch;
    const int n = request.samples;
    std::vector<float> us(static_cast<std::size_t>(tile.width * n)), vs(static_cast<std::size_t>(tile.height * n));
    float unused;
    for (int tx = 0; tx < tile.width; ++tx)
        for (int sx = 0; sx < n; ++sx) samplePoint(request, tile.x + tx, tile.y, sx, 0, us[static_cast<std::size_t>(tx * n + sx)], unused);
    for (int ty = 0; ty < tile.height; ++ty)
        for (int sy = 0; sy < n; ++sy) samplePoint(request, tile.x, tile.y + ty, 0, sy, unused, vs[static_cast<std::size_t>(ty * n + sy)]);

    // Sample points in a fixed order (texel row-major, then samples row-major), in batches of kBatchSize;
    // (tx, ty, s) is the point's texel and sample, stepped along.
    const long total = static_cast<long>(tile.width) * tile.height * perTexel;
    int tx = 0, ty = 0, s = 0;
    auto step = [&] {
        if (++s < perTexel) return;
        s = 0;
        if (++tx < tile.width) return;
        tx = 0;
        ++ty;
    };
    int texelOf[eval::kBatchSize];
    for (long first = 0; first < total; first += eval::kBatchSize) {
        const int count = static_cast<int>(std::min<long>(eval::kBatchSize, total - first));
        for (int lane = 0; lane < count; ++lane, step()) {
            geometry.set(request, lane, us[static_cast<std::size_t>(tx * n + s % n)], vs[static_cast<std::size_t>(ty * n + s / n)]);
            texelOf[lane] = ty * grid.tileSize + tx;
        }
        runtime.run(batch, count);
        const float* out = outputOf(request, runtime, batch, count, scratch);
        for (int lane = 0; lane < count; ++lane) {
            float* dst = &tile.texels[static_cast<std::size_t>(texelOf[lane]) * components];
            for (int c = 0; c < components; ++c) dst[c] += out[c * eval::kBatchSize + lane];
        }
    }
    if (perTexel > 1) {
        const float scale = 1.0f / static_cast<float>(perTexel);
        for (float& t : tile.texels) t *= scale;
    }
}

}  // namespace

void placeTile(const TileGrid& grid, Tile& tile, int components) {
    tile.components = components;
    tile.x = (tile.index % grid.columns()) * grid.tileSize;
    tile.y = (tile.index / grid.columns()) * grid.tileSize;
    tile.width = std::min(grid.tileSize, grid.width - tile.x);
    tile.height = std::min(grid.tileSize, grid.height - tile.y);
    tile.texels.assign(static_cast<std::size_t>(grid.tileSize) * grid.tileSize * components, 0.0f);
}

bool renderTiles(const RenderRequest& request, const TileSink& sink) {
    const int total = request.grid.count();
    const int threads = std::max(1, std::min(request.threads, total));
    const int window = request.window > 0 ? request.window : 4 * threads;

    std::mutex mutex;
    std::condition_variable changed;
    int nextTask = 0;      // the next tile a worker takes
    int nextConsumed = 0;  // the next tile the sink wants
    bool stop = false;
    std::map<int, Tile> done;

    auto worker = [&]() {
        eval::Runtime runtime(*request.program);
        BatchGeometry geometry(request.geometry);
        for (;;) {
            Tile tile;
            {
                std::unique_lock<std::mutex> lock(mutex);
                changed.wait(lock, [&] { return stop || nextTask >= total || nextTask < nextConsumed + window; });
                if (stop || nextTask >= total) return;
                tile.index = nextTask++;
            }
            renderTile(request, runtime, geometry, tile);
            if (request.finishTile) request.finishTile(tile);
            {
                std::lock_guard<std::mutex> lock(mutex);
                done.emplace(tile.index, std::move(tile));
            }
            changed.notify_all();
        }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);

    bool ok = true;
    while (nextConsumed < total) {
        Tile tile;
        {
            std::unique_lock<std::mutex> lock(mutex);
            changed.wait(lock, [&] { return done.count(nextConsumed) != 0; });
            auto it = done.find(nextConsumed);
            tile = std::move(it->second);
            done.erase(it);
        }
        ok = sink(tile);
        {
            std::lock_guard<std::mutex> lock(mutex);
            ++nextConsumed;
            if (!ok) stop = true;
        }
        changed.notify_all();
        if (!ok) break;
    }
    for (std::thread& t : pool) t.join();
    return ok;
}

}  // namespace mxkit::bake
