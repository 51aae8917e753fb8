// Native CPU kernels for the cmlib "colortransform" nodegroup: the official colour-management nodes, each
// converting one of MaterialX's default colour spaces to lin_rec709 (g18_rec709_to_lin_rec709, ...).
//
// One kernel per node, `mx_<node>`, serving its color3 and color4 variants (alpha passes through). prepare()
// builds the node's transform once from lib/mxkit/eval/colorspace.h, which holds the transfer functions and
// matrices of the official cmlib nodegraphs; the kernel only applies it.

#include <cstddef>
#include <memory>

#include "mxkit/eval/colorspace.h"
#include "mxkit/eval/kernel.h"

namespace mxkit::eval {
namespace {

// The source space of each node, in the order of the definitions below.
constexpr const char* kSourceSpaces[] = {
    "g18_rec709", "g22_rec709",   "rec709_display", "acescg",         "g22_ap1",
    "srgb_texture", "lin_adobergb", "adobergb",     "srgb_displayp3", "lin_displayp3",
};

template <int Source>
std::shared_ptr<const void> prepareToLinRec709(const PrepareContext& context) {
    ColorTransformResult result = colorTransform(kSourceSpaces[Source], "lin_rec709");
    if (!result) {
        if (context.diagnostics)
            context.diagnostics->push_back({Severity::Error, "eval/colorspace", result.error, context.location, {}});
        return nullptr;
    }
    return std::make_shared<const ColorTransform>(*result.transform);
}

void runTransform(const KernelCall& call) {
    const auto& transform = *static_cast<const ColorTransform*>(call.state);
    applyColorTransform(transform, call.in(0).data, call.out().data, call.out().components, call.count);
}

const KernelDefinition kColorTransformKernels[] = {
    {"mx_g18_rec709_to_lin_rec709", runTransform, prepareToLinRec709<0>},
    {"mx_g22_rec709_to_lin_rec709", runTransform, prepareToLinRec709<1>},
    {"mx_rec709_display_to_lin_rec709", runTransform, prepareToLinRec709<2>},
    {"mx_acescg_to_lin_rec709", runTransform, prepareToLinRec709<3>},
    {"mx_g22_ap1_to_lin_rec709", runTransform, prepareToLinRec709<4>},
    {"mx_srgb_texture_to_lin_rec709", runTransform, prepareToLinRec709<5>},
    {"mx_lin_adobergb_to_lin_rec709", runTransform, prepareToLinRec709<6>},
    {"mx_adobergb_to_lin_rec709", runTransform, prepareToLinRec709<7>},
    {"mx_srgb_displayp3_to_lin_rec709", runTransform, prepareToLinRec709<8>},
    {"mx_lin_displayp3_to_lin_rec709", runTransform, prepareToLinRec709<9>},
};

const KernelRegistration kRegisterColorTransforms(kColorTransformKernels, std::size(kColorTransformKernels));

}  // namespace
}  // namespace mxkit::eval
