#include "mxkit/eval/simd.h"

#include <atomic>
#include <cstdlib>

namespace mxkit::eval::simd {
namespace {

Level detect() {
#if defined(__x86_64__) && defined(__GNUC__)
    __builtin_cpu_init();
    // x86-64-v4's AVX-512 subsets, and what x86-64-v3 adds to AVX2 that the compiler may use with it.
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
        __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
        __builtin_cpu_supports("bmi2"))
        return Level::Avx512;
    if (__builtin_cpu_supports("avx2")) return Level::Avx2;
#endif
    return Level::Baseline;
}

Level lower(Level a, Level b) { return static_cast<int>(a) < static_cast<int>(b) ? a : b; }

std::atomic<Level>& current() {
    static std::atomic<Level> level = [] {
        Level l = supported();
        if (const char* asked = std::getenv("MXKIT_SIMD"))
            if (std::optional<Level> parsed = parseLevel(asked)) l = lower(l, *parsed);
        return l;
    }();
    return level;
}

}  // namespace

Level supported() {
    static const Level level = detect();
    return level;
}

Level active() { return current().load(std::memory_order_relaxed); }

void setActive(Level level) { current().store(lower(level, supported()), std::memory_order_relaxed); }

std::string_view name(Level level) {
    switch (level) {
    case Level::Avx512: return "avx512";
    case Level::Avx2: return "avx2";
    case Level::Baseline: return "baseline";
    }
    return "baseline";
}

std::optional<Level> parseLevel(std::string_view text) {
    for (Level l : {Level::Baseline, Level::Avx2, Level::Avx512})
        if (text == name(l)) return l;
    return std::nullopt;
}

}  // namespace mxkit::eval::simd
