#pragma once
// A compiled node graph: a flat, typed, topologically ordered list of kernel calls over registers.
// Built by the compiler (compiler.h), run by the runtime (runtime.h); read-only once built, so one program
// is shared by every thread.

#include <memory>
#include <string>
#include <vector>

#include "mxkit/eval/kernel.h"
#include "mxkit/model/source_location.h"

namespace mxkit::eval {

struct RegisterInfo {
    int components = 1;
    std::size_t offset = 0;  // in floats, into a register file of kBatchSize floats per component
    bool constant = false;   // same value in every lane, known at compile time
    std::size_t constantOffset = 0;  // into Program::constants when constant
    std::string type;        // MaterialX type name, for messages and output formatting
};

struct Instruction {
    const KernelDefinition* kernel = nullptr;
    std::vector<int> inputs;            // register per input, -1 for string inputs
    std::vector<std::string> texts;     // value per input for string inputs (empty otherwise)
    std::vector<int> outputs;           // register per output
    std::shared_ptr<const void> state;  // what the kernel's prepare() built
    int geometryVariant = 0;            // 0: the geometry as given; 1, 2: shifted one texel in u, in v
    std::string node;                   // name path of the node, for messages: "graph1/noise1"
    SourceLocation location;
};

struct ProgramOutput {
    std::string name;  // output name ("out")
    std::string type;
    int reg = -1;
};

struct Program {
    std::vector<RegisterInfo> registers;
    std::vector<float> constants;  // one value (components floats) per constant register
    std::vector<Instruction> instructions;
    std::vector<ProgramOutput> outputs;
    std::size_t registerFileFloats = 0;  // size of one thread's register file
    bool readsGeometry = false;          // false when every output is constant

    // Values of a constant output (components floats); empty when the output varies per point.
    std::vector<float> constantValue(std::size_t output) const;
};

}  // namespace mxkit::eval
