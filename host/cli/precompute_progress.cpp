#include "precompute_progress.h"

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <memory>

namespace fd::cli {

std::function<void(const PrecomputeProgress&)> terminalProgress() {
    if (!::isatty(STDERR_FILENO)) return {};
    struct State {
        std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
        bool quiet = false, announced = false;
    };
    auto state = std::make_shared<State>();
    return [state](const PrecomputeProgress& p) {
        if (!state->announced) {
            state->announced = true, state->start = std::chrono::steady_clock::now();
            state->quiet = p.points < kLongPrecomputePoints;
            if (state->quiet) return;
            if (p.solvedPoints < p.points) std::fprintf(stderr, "precompute: %d points, solved on a simplified copy of %d", p.points, p.solvedPoints);
            else std::fprintf(stderr, "precompute: %d points", p.points);
            std::fprintf(stderr, "; about %.1f GB of memory at peak\n", p.expectedBytes * 1e-9);
        }
        if (state->quiet) return;
        constexpr int kWidth = 30;
        const int filled = static_cast<int>(p.fraction * kWidth + 0.5);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - state->start).count();
        std::fprintf(stderr, "\r  [%.*s%.*s] %3.0f%%  %-20s %6.1f s\x1b[K", filled, "##############################", kWidth - filled,
                     "..............................", 100 * p.fraction, p.stage, seconds);
        if (p.fraction >= 1) std::fputc('\n', stderr);
        std::fflush(stderr);
    };
}

}  // namespace fd::cli
