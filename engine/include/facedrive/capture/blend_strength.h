#pragma once
/// \file blend_strength.h
/// How strongly a take should lean on the face's blendshapes, told by the take itself:
/// each marker in turn is left out of a sample of its frames and predicted from the
/// others, with the solved weights scaled by each candidate strength (0: the biharmonic
/// interpolant alone; 1: the shapes as solved), and the strength that predicts the
/// left-out markers best is chosen. A basis that cannot explain the motion gets 0, so
/// the prior never does worse than interpolation on what the markers can tell
/// (docs/BLENDSHAPES.md).

#include <utility>
#include <vector>

#include <facedrive/capture/capture_to_features.h>
#include <facedrive/core/result.h>
#include <facedrive/runtime/frame_params.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd {

struct BlendStrengthChoice {
    double strength = 1.0;
    std::vector<std::pair<double, double>> errors;  ///< (strength, RMS error of the left-out markers, rig units)
    int frames = 0;                                 ///< frames sampled
};

/// Cross-validates the strength of `solve` (method blendshapes) over up to `sampleFrames`
/// frames spread over `frames`, candidates 0, 0.25, 0.5, 0.75 and 1.
Result<BlendStrengthChoice> chooseBlendStrength(const RigRuntime& rig, const FeatureFrames& frames, const FrameSolveOptions& solve, int sampleFrames = 24);

}  // namespace fd
