#pragma once
// The benchmarks' timer: the best wall-clock time of `repeat` runs of f, or -1 when a run fails.
#include <algorithm>
#include <chrono>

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
