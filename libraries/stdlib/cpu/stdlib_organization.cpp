// CPU kernels for the stdlib nodes of nodegroups "organization" (dot) and "application" (frame, time).

#include "kernel_loops.h"

namespace mxkit::stdlib_cpu {
namespace {

// dot passes `in` through (the `note` string is documentation only). Its string and filename variants
// have no register: the compiler passes their text on (passedInput).
void mx_dot(const KernelCall& call) {
    if (call.outputCount > 0 && call.inputCount > 0 && call.in(0).data) copyPort(call.in(0), call.out(), call.count);
}

void fill(const KernelCall& call, float value) {
    float* po = call.out().component(0);
    for (int i = 0; i < call.count; ++i) po[i] = value;
}

// The host's frame and time come with the batch (GeometryBatch defaults: frame 1, time 0, the nodedefs'
// defaults). time's `fps` input is not used: the official GLSL and OSL implementations also return the
// host's time as is.
void mx_frame(const KernelCall& call) { fill(call, call.geometry ? call.geometry->frame : 1.0f); }
void mx_time(const KernelCall& call) { fill(call, call.geometry ? call.geometry->time : 0.0f); }

const eval::KernelDefinition kKernels[] = {
    {"mx_dot", mx_dot, nullptr, false, -1, 0},
    {"mx_frame", mx_frame},
    {"mx_time", mx_time},
};

const eval::KernelRegistration kRegistration(kKernels, sizeof(kKernels) / sizeof(kKernels[0]));

}  // namespace
}  // namespace mxkit::stdlib_cpu
