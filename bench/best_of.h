#pragma once
// The benchmarks' timers: the best wall-clock time of `repeat` runs of f, or -1 when a run fails; and the
// best wall-clock and best process CPU time (all threads) of such runs, which on a loaded machine still
// compare where wall times do not.
#include <algorithm>
#include <chrono>

#include <time.h>

template <class F>
double bestSeconds(int repeat, F&& f) {
    double best = 1e30;
    for (int r = 0; r < repeat; ++r) {
        auto t0 = std::chrono::steady_clock::now();
        if (!f()) return -1.0;
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return best;
}

inline double processCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct BestTimes {
    double wall = 1e30, cpu = 1e30;  // each the smallest of its own; wall -1 when a run failed
};

template <class F>
BestTimes bestTimes(int repeat, F&& f) {
    BestTimes best;
    for (int r = 0; r < repeat; ++r) {
        const double c0 = processCpuSeconds();
        auto t0 = std::chrono::steady_clock::now();
        if (!f()) return {-1.0, -1.0};
        best.wall = std::min(best.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        best.cpu = std::min(best.cpu, processCpuSeconds() - c0);
    }
    return best;
}
