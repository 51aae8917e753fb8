#include "mxkit/bake/progress.h"

#include <fmt/core.h>

#include <string>

namespace mxkit::bake {

void ProgressBar::update(std::size_t done, std::size_t total) {
    auto now = std::chrono::steady_clock::now();
    if (drawn_ && done < total && now - lastDraw_ < std::chrono::milliseconds(100)) return;
    lastDraw_ = now;
    drawn_ = true;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double fraction = total ? double(done) / double(total) : 1.0;
    const int width = 30;
    const int filled = static_cast<int>(fraction * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(width - filled), '.');
    std::string left = done > 0 && done < total ? fmt::format("{:.1f}s left", elapsed / fraction - elapsed) : fmt::format("{:.1f}s", elapsed);
    fmt::print(stream_, "\r[{}] {}/{} tiles  {}   ", bar, done, total, left);
    std::fflush(stream_);
}

void ProgressBar::finish() {
    if (drawn_) fmt::print(stream_, "\n");
    drawn_ = false;
}

}  // namespace mxkit::bake
