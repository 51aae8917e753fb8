#include "mxkit/eval/runtime.h"

#include <algorithm>

namespace mxkit::eval {

std::vector<float> Program::constantValue(std::size_t output) const {
    const RegisterInfo& r = registers.at(static_cast<std::size_t>(outputs.at(output).reg));
    if (!r.constant) return {};
    return std::vector<float>(constants.begin() + static_cast<std::ptrdiff_t>(r.constantOffset),
                              constants.begin() + static_cast<std::ptrdiff_t>(r.constantOffset) + r.components);
}

Runtime::Runtime(const Program& program) : program_(program), registers_(program.registerFileFloats, 0.0f) {
    // Constant registers hold their value in every lane from the start and are never written again.
    for (const RegisterInfo& r : program.registers) {
        if (!r.constant) continue;
        for (int c = 0; c < r.components; ++c) {
            float v = program.constants[r.constantOffset + static_cast<std::size_t>(c)];
            std::fill_n(registers_.begin() + static_cast<std::ptrdiff_t>(r.offset + static_cast<std::size_t>(c) * kBatchSize),
                        kBatchSize, v);
        }
    }
    for (const Instruction& ins : program.instructions) shifts_ = shifts_ || ins.geometryVariant != 0;
    if (shifts_)
        for (auto& buffer : shifted_) buffer.assign(5 * kBatchSize, 0.0f);
    inPorts_.resize(program.instructions.size());
    outPorts_.resize(program.instructions.size());
    for (std::size_t i = 0; i < program.instructions.size(); ++i) {
        const Instruction& ins = program.instructions[i];
        for (std::size_t k = 0; k < ins.inputs.size(); ++k) {
            InPort port;
            if (ins.inputs[k] >= 0) {
                const RegisterInfo& r = program.registers[static_cast<std::size_t>(ins.inputs[k])];
                port.data = registers_.data() + r.offset;
                port.components = r.components;
            } else {
                port.text = &ins.texts[k];
            }
            inPorts_[i].push_back(port);
        }
        for (int reg : ins.outputs) {
            const RegisterInfo& r = program.registers[static_cast<std::size_t>(reg)];
            outPorts_[i].push_back(OutPort{registers_.data() + r.offset, r.components});
        }
    }
}

void Runtime::shiftGeometry(const GeometryBatch& geometry, int count) {
    // Variant v moves the point one texel along u (v = 1) or v (v = 2): texcoord by the texel size, and
    // position by dP/du or dP/dv times that step (on the plane, the bake quad or a triangle of a mesh, the
    // point the neighbouring texel sees). World-space values of the shifted point follow from its object
    // position through the same transform.
    for (int v = 0; v < 2; ++v) {
        float* tc = shifted_[v].data();
        float* pos = tc + 2 * kBatchSize;
        const float step = geometry.texelSize[v];
        for (int c = 0; c < 2; ++c)
            for (int i = 0; i < count; ++i)
                tc[c * kBatchSize + i] = (geometry.texcoord ? geometry.texcoord[c * kBatchSize + i] : 0.0f) + (c == v ? step : 0.0f);
        const float* derivative = v == 0 ? geometry.dPdu : geometry.dPdv;
        const float* dir = derivative ? derivative : v == 0 ? geometry.tangent : geometry.bitangent;
        for (int c = 0; c < 3; ++c)
            for (int i = 0; i < count; ++i) {
                float p = geometry.position ? geometry.position[c * kBatchSize + i] : 0.0f;
                float d = dir ? dir[c * kBatchSize + i] : (c == v ? 1.0f : 0.0f);
                pos[c * kBatchSize + i] = p + d * step;
            }
        shiftedBatch_[v] = geometry;
        shiftedBatch_[v].texcoord = tc;
        shiftedBatch_[v].position = pos;
    }
}

void Runtime::run(const GeometryBatch& geometry, int count) {
    if (shifts_) shiftGeometry(geometry, count);
    KernelCall call;
    call.count = count;
    call.geometry = &geometry;
    for (std::size_t i = 0; i < program_.instructions.size(); ++i) {
        const Instruction& ins = program_.instructions[i];
        call.inputs = inPorts_[i].data();
        call.inputCount = static_cast<int>(inPorts_[i].size());
        call.outputs = outPorts_[i].data();
        call.outputCount = static_cast<int>(outPorts_[i].size());
        call.state = ins.state.get();
        call.geometry = ins.geometryVariant == 0 ? &geometry : &shiftedBatch_[ins.geometryVariant - 1];
        ins.kernel->run(call);
    }
}

const float* Runtime::output(std::size_t index) const {
    const RegisterInfo& r = program_.registers.at(static_cast<std::size_t>(program_.outputs.at(index).reg));
    return registers_.data() + r.offset;
}

int Runtime::outputComponents(std::size_t index) const {
    return program_.registers.at(static_cast<std::size_t>(program_.outputs.at(index).reg)).components;
}

}  // namespace mxkit::eval
