#include <algorithm>

#include "mxkit/eval/kernel.h"

namespace mxkit::eval {
namespace {

// Filled by static KernelRegistration objects while libmxkit loads; read-only afterwards.
std::vector<const KernelDefinition*>& registry() {
    static std::vector<const KernelDefinition*> kernels;
    return kernels;
}

}  // namespace

KernelRegistration::KernelRegistration(const KernelDefinition* definitions, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) registry().push_back(&definitions[i]);
}

const KernelDefinition* findKernel(std::string_view function) {
    for (const KernelDefinition* k : registry())
        if (function == k->function) return k;
    return nullptr;
}

std::vector<const KernelDefinition*> allKernels() {
    std::vector<const KernelDefinition*> all = registry();
    std::sort(all.begin(), all.end(), [](const KernelDefinition* a, const KernelDefinition* b) {
        return std::string_view(a->function) < std::string_view(b->function);
    });
    return all;
}

}  // namespace mxkit::eval
