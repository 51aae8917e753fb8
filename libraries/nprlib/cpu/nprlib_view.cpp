// Native CPU kernel for nprlib's view-dependent node: viewdirection. (nprlib's other data-typed nodes,
// facingratio and gooch_shade, are nodegraphs of stdlib nodes and this one.)
//
// mxkit's context has no camera: a point is seen head-on, along its normal, as an orthographic view of the
// baked surface sees it. The view direction points from the eye to the point, as MaterialX's generators
// compute it (position - eye), so it is the opposite of the normal: (0, 0, -1) on the unit plane of a bake
// with no mesh. facingratio is then 1 everywhere, with faceforward on or off. `space` picks the normal's
// space, object or world (they differ under a --transform; docs/evaluator-color-and-adjustment.md,
// "Geometric context").

#include <cstddef>

#include "mxkit/eval/kernel.h"
#include "mxkit/eval/transform.h"

namespace mxkit::eval {
namespace {

// Inputs: space.
void mx_viewdirection(const KernelCall& call) {
    const OutPort& out = call.out();
    if (call.geometry->normal) {
        geometricLanes(*call.geometry, call.geometry->normal, VectorKind::Normal, geometricSpaceOf(call), out, call.count);
        for (int c = 0; c < 3; ++c) {
            float* o = out.component(c);
            for (int i = 0; i < call.count; ++i) o[i] = -o[i];
        }
        return;
    }
    for (int c = 0; c < 3; ++c) {
        float* o = out.component(c);
        const float flat = c == 2 ? -1.0f : 0.0f;
        for (int i = 0; i < call.count; ++i) o[i] = flat;
    }
}

const KernelDefinition kViewKernels[] = {
    {"mx_viewdirection", mx_viewdirection, prepareGeometricSpace, true},
};

const KernelRegistration kRegisterView(kViewKernels, std::size(kViewKernels));

}  // namespace
}  // namespace mxkit::eval
