#pragma once
/// \file blend_strength.h
/// How strongly a take should lean on the face's blendshapes, and how much its weights
/// should be held back, told by the take itself: each marker in turn is left out of a
/// sample of its frames and predicted from the others, for each candidate strength (the
/// solved weights scaled by it: 0 is the biharmonic interpolant alone, 1 the shapes as
/// solved) and each candidate scale of the solve's L2 and L1 terms (0: none, for markers
/// that determine the weights exactly; up to 10 times the defaults, for noisy ones), and
/// the pair that predicts the left-out markers best is chosen. A basis that cannot explain
/// the motion gets strength 0, so the prior never does worse than interpolation on what the
/// markers can tell (docs/BLENDSHAPES.md).

#include <utility>
#include <vector>

#include <facedrive/capture/capture_to_features.h>
#include <facedrive/core/result.h>
#include <facedrive/runtime/frame_params.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd {

/// What is cross-validated.
struct BlendChoiceOptions {
    bool strength = true;      ///< the strength (blendshapes; blendshapes-only has none): else the solve's
    bool regularisers = true;  ///< the scale of the L2 and L1 terms: else the solve's, as given
    int sampleFrames = 24;     ///< frames sampled, spread over the take
};

struct BlendStrengthChoice {
    double strength = 1.0;
    double regularisation = 1.0;  ///< the scale the solve's L2 and L1 were multiplied by
    /// (strength, regularisation scale, RMS error of the left-out markers in rig units) of
    /// every candidate pair.
    struct Candidate {
        double strength, regularisation, error;
    };
    std::vector<Candidate> errors;
    int frames = 0;  ///< frames sampled
    /// `solve` with the choice applied.
    FrameSolveOptions applied(FrameSolveOptions solve) const;
};

/// The candidates: strengths 0, 0.25, 0.5, 0.75 and 1; regularisation scales 0, 0.1, 1, 10.
inline constexpr double kBlendStrengths[] = {0.0, 0.25, 0.5, 0.75, 1.0};
inline constexpr double kRegularisationScales[] = {0.0, 0.1, 1.0, 10.0};
/// A scale other than the given one is taken only where its left-out RMS error is this
/// fraction below the given one's: within the estimate's noise (a nearly collinear basis
/// gains 0.6% at 0.1, its weights then wander more from frame to frame) the defaults stay.
inline constexpr double kClearlyBetter = 0.02;

/// Cross-validates what `options` says of `solve` (method blendshapes or blendshapes-only)
/// over `frames`.
Result<BlendStrengthChoice> chooseBlendStrength(const RigRuntime& rig, const FeatureFrames& frames, const FrameSolveOptions& solve,
                                                const BlendChoiceOptions& options = {});

}  // namespace fd
