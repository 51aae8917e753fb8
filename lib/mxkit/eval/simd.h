#pragma once
// The instruction set a kernel's lane loop runs with, chosen at run time.
//
// libmxkit is built for the x86-64 baseline (SSE2), which every such machine runs. A kernel whose lane loop
// gains from wider vectors (the noises) hands the loop to simd::dispatch, which has it compiled three times,
// for the baseline, for AVX2 and for AVX-512 (x86-64-v4), and runs the widest one the processor supports
// (asked once, through cpuid). The loop body has to be code the compiler can vectorise: straight-line
// arithmetic and selects, no calls into other libraries (libm's sin or pow stay scalar in every version).
//
// Every version computes the same IEEE operations in the same order, so the results are bit-identical
// whichever runs: vectorising never reassociates, and the kernels (libraries/*/cpu) are compiled with
// -ffp-contract=off, so that the AVX-512 version (which may use FMA) does not fuse a multiply and an add that
// the baseline rounds twice (lib/CMakeLists.txt); code elsewhere that dispatches needs the same flag.
// tests/unit/test_simd.cpp compares the versions of every dispatched kernel.

#include <optional>
#include <string_view>

namespace mxkit::eval::simd {

enum class Level { Baseline, Avx2, Avx512 };

// The widest level this processor runs.
Level supported();
// The level dispatch uses: supported(), lowered by the environment variable MXKIT_SIMD (baseline, avx2 or
// avx512) or by setActive.
Level active();
// For tests and benchmarks; a level above supported() is lowered to it. Not for use while kernels run.
void setActive(Level level);

std::string_view name(Level level);
std::optional<Level> parseLevel(std::string_view name);

#if defined(__x86_64__) && defined(__GNUC__)
// flatten inlines everything the loop calls, so that the whole body is compiled for the function's target.
template <class Loop>
[[gnu::flatten]] inline void runBaseline(const Loop& loop) { loop(); }
template <class Loop>
[[gnu::flatten, gnu::target("avx2")]] inline void runAvx2(const Loop& loop) { loop(); }
template <class Loop>
[[gnu::flatten, gnu::target("arch=x86-64-v4")]] inline void runAvx512(const Loop& loop) { loop(); }

template <class Loop>
inline void dispatch(const Loop& loop) {
    switch (active()) {
    case Level::Avx512: runAvx512(loop); return;
    case Level::Avx2: runAvx2(loop); return;
    case Level::Baseline: runBaseline(loop); return;
    }
}
#else
template <class Loop>
inline void dispatch(const Loop& loop) { loop(); }
#endif

}  // namespace mxkit::eval::simd
