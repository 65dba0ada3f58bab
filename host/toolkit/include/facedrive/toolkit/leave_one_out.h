#pragma once
/// \file leave_one_out.h
/// How well a method knows the face between the markers, measured on real markers
/// without dense truth: each marker in turn is left out after the neutral frame (its
/// samples missing), the take animated, and the left-out marker's vertex compared with
/// where the same method puts it when it sees the marker (docs/FIDELITY.md).

#include <string>
#include <utility>
#include <vector>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/capture/marker_set.h>
#include <facedrive/core/result.h>

namespace fd::toolkit {

struct LeaveOneOutFigures {
    /// sqrt(sum |left out - seen|^2 / sum |seen - rest|^2) over every left-out marker's
    /// vertex and frame: 0 the method knows each marker from the others, 1 no better
    /// than leaving that skin at rest.
    double unexplained = 0.0;
    double meanError = 0.0;                                 ///< mean |left out - seen|, rig units
    std::vector<std::pair<std::string, double>> perMarker;  ///< RMS error per feature, worst first
    int frames = 0;
};

/// Leave-one-out over every feature of `plan`'s rig on `capture` (named `name`), with the
/// plan's own method and options; the CPU evaluator.
Result<LeaveOneOutFigures> leaveOneOut(const CapturePlan& plan, const MarkerSet& capture, const std::string& name);

}  // namespace fd::toolkit
