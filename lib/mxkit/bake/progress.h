#pragma once
// A one-line progress bar for long bakes: tiles done of the total and the time left, redrawn in place.

#include <chrono>
#include <cstddef>
#include <cstdio>

namespace mxkit::bake {

class ProgressBar {
public:
    explicit ProgressBar(std::FILE* stream) : stream_(stream), start_(std::chrono::steady_clock::now()) {}
    // Redraws at most ten times a second, and always for the last tile.
    void update(std::size_t done, std::size_t total);
    // Ends the line, if anything was drawn.
    void finish();

private:
    std::FILE* stream_;
    std::chrono::steady_clock::time_point start_, lastDraw_{};
    bool drawn_ = false;
};

}  // namespace mxkit::bake
