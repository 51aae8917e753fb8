#pragma once
// Executes a compiled program over batches of points. One Runtime per thread: it owns that thread's
// registers; the Program is shared and never written.

#include <cstddef>
#include <vector>

#include "mxkit/eval/program.h"

namespace mxkit::eval {

class Runtime {
public:
    explicit Runtime(const Program& program);

    // Runs every instruction for `count` lanes (1..kBatchSize) of `geometry`.
    void run(const GeometryBatch& geometry, int count);

    // The register of program output `index` after run(): components * kBatchSize floats, component-major.
    const float* output(std::size_t index) const;
    int outputComponents(std::size_t index) const;

private:
    const Program& program_;
    std::vector<float> registers_;
    // Ports of every instruction, built once: running a batch is then kernel calls and nothing else.
    std::vector<std::vector<InPort>> inPorts_;
    std::vector<std::vector<OutPort>> outPorts_;
    // Geometry shifted one texel in u and in v, for instructions upstream of a differentiating kernel.
    bool shifts_ = false;
    std::vector<float> shifted_[2];  // texcoord (2) and position (3) components, kBatchSize each
    GeometryBatch shiftedBatch_[2];
    void shiftGeometry(const GeometryBatch& geometry, int count);
};

}  // namespace mxkit::eval
