#include "mxkit/eval/context.h"

#include <algorithm>

#include "mxkit/eval/runtime.h"

namespace mxkit::eval {

std::array<float, 2> texelSizeOf(int width, int height) {
    return {1.0f / static_cast<float>(width), 1.0f / static_cast<float>(height)};
}

GeometryBatch GeometryBuffers::batch() const {
    GeometryBatch g;
    g.texcoord = texcoord.data();
    g.position = position.data();
    g.normal = normal.data();
    g.tangent = tangent.data();
    g.bitangent = bitangent.data();
    g.geomcolor = geomcolor.data();
    g.frame = frame;
    g.time = time;
    g.texelSize[0] = texelSize[0];
    g.texelSize[1] = texelSize[1];
    g.footprint = footprint;
    g.dPdu = dPdu.data();
    g.dPdv = dPdv.data();
    g.toWorld = toWorld;
    return g;
}

int GeometryBuffers::fill(const EvalPoint* points, int count) {
    count = std::min(count, kBatchSize);
    // Lanes past `count` hold zeros; the others are all written below, so they are not cleared first (a mesh
    // bake fills a batch per 64 texels).
    auto lanes = [count](std::vector<float>& v, int components) {
        v.resize(static_cast<std::size_t>(components) * kBatchSize);
        for (int c = 0; c < components; ++c) std::fill(v.begin() + c * kBatchSize + count, v.begin() + (c + 1) * kBatchSize, 0.0f);
    };
    lanes(texcoord, 2);
    lanes(position, 3);
    lanes(normal, 3);
    lanes(tangent, 3);
    lanes(bitangent, 3);
    lanes(geomcolor, 4);
    lanes(dPdu, 3);
    lanes(dPdv, 3);
    for (int i = 0; i < count; ++i) {
        const EvalPoint& p = points[i];
        for (int c = 0; c < 2; ++c) texcoord[c * kBatchSize + i] = p.uv[c];
        std::array<float, 3> pos = p.position ? *p.position : std::array<float, 3>{p.uv[0], p.uv[1], 0.0f};
        for (int c = 0; c < 3; ++c) {
            position[c * kBatchSize + i] = pos[c];
            normal[c * kBatchSize + i] = p.normal[c];
            tangent[c * kBatchSize + i] = p.tangent[c];
            bitangent[c * kBatchSize + i] = p.bitangent[c];
            dPdu[c * kBatchSize + i] = p.dPdu[c];
            dPdv[c * kBatchSize + i] = p.dPdv[c];
        }
        for (int c = 0; c < 4; ++c) geomcolor[c * kBatchSize + i] = p.geomcolor[c];
    }
    if (count > 0) {
        frame = points[0].frame;
        time = points[0].time;
        texelSize = texelSizeOf(points[0].resolution[0], points[0].resolution[1]);
        footprint = points[0].footprint;
        toWorld = points[0].toWorld;
    }
    return count;
}

std::vector<std::vector<float>> evaluateAt(const Program& program, const EvalPoint& point) {
    Runtime runtime(program);
    GeometryBuffers buffers;
    buffers.fill(&point, 1);
    GeometryBatch g = buffers.batch();
    runtime.run(g, 1);
    std::vector<std::vector<float>> values;
    for (std::size_t o = 0; o < program.outputs.size(); ++o) {
        const float* data = runtime.output(o);
        std::vector<float> v;
        for (int c = 0; c < runtime.outputComponents(o); ++c) v.push_back(data[c * kBatchSize]);
        values.push_back(std::move(v));
    }
    return values;
}

}  // namespace mxkit::eval
