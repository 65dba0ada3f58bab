#pragma once
// A progress bar for long precomputes on the terminal.
#include <functional>

#include <facedrive/precompute/rig.h>

namespace fd::cli {

/// RigOptions::progress for the tools: where stderr is a terminal and the surface has
/// kLongPrecomputePoints points or more, the points, the memory expected at peak and a bar
/// that moves as the stages go by; nothing otherwise (piped output stays clean).
std::function<void(const PrecomputeProgress&)> terminalProgress();

/// About 3 s of precompute here: below it, a bar would flash by.
inline constexpr int kLongPrecomputePoints = 50000;

}  // namespace fd::cli
