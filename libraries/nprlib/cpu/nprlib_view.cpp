// Native CPU kernel for nprlib's viewdirection: the direction from the viewer to the shaded point (OSL's I).
//
// mxkit's geometric context has no camera (docs/evaluator-color-and-adjustment.md, "Geometric context"). It
// is a bake: every point is seen head-on, from the side its normal faces, so the view direction is the
// negated normal. Without a normal array that is the unit plane seen from +Z: (0, 0, -1). As for the other
// geometric nodes there is one coordinate space, so `space` changes nothing.

#include <algorithm>
#include <cstddef>

#include "mxkit/eval/kernel.h"

namespace mxkit::eval {
namespace {

// Inputs: space.
void mx_viewdirection(const KernelCall& call) {
    const float* normal = call.geometry->normal;
    const OutPort& out = call.out();
    for (int c = 0; c < 3; ++c) {
        float* o = out.component(c);
        if (normal) {
            const float* n = normal + c * kBatchSize;
            for (int i = 0; i < call.count; ++i) o[i] = -n[i];
        } else {
            std::fill_n(o, call.count, c == 2 ? -1.0f : 0.0f);
        }
    }
}

const KernelDefinition kViewKernels[] = {
    {"mx_viewdirection", mx_viewdirection, nullptr, true},
};

const KernelRegistration kRegisterViewKernels(kViewKernels, std::size(kViewKernels));

}  // namespace
}  // namespace mxkit::eval
