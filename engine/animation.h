#pragma once
/// \file animation.h
/// Evaluating a whole performance: into a point cache, or into memory.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/capture_to_features.h"
#include "engine/deformation_method.h"
#include "engine/evaluator.h"
#include "engine/result.h"
#include "engine/rig.h"

namespace fd {

/// What evaluating an animation took.
struct AnimationStats {
    int frames = 0;
    double prepareSeconds = 0.0;   ///< prepareFrame (RBF solves) over all frames
    double evaluateSeconds = 0.0;  ///< the evaluator over all frames
    double maxDisplacement = 0.0;  ///< largest vertex displacement seen, rig units
};

/// Called with each frame's #V x 3 positions, in order.
using FrameSink = std::function<void(const std::vector<float>& positions)>;

/// Prepares and evaluates every frame (features missing in a frame are left out of it)
/// and hands the positions to `sink`. Stops at the first failing frame, naming it.
Result<AnimationStats> evaluateAnimation(const Rig& rig, Evaluator& evaluator, const FeatureFrames& featureFrames, DeformationMethod method,
                                         double alpha, const FrameSink& sink);

/// evaluateAnimation streamed into a PC2 at `path`, which appears only if every frame
/// succeeded.
Result<AnimationStats> writePointCacheAnimation(const Rig& rig, Evaluator& evaluator, const FeatureFrames& featureFrames, DeformationMethod method,
                                                double alpha, const std::string& path);

}  // namespace fd
