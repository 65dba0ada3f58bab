#pragma once
/// \file animation.h
/// Evaluating a whole performance: into a point cache, or into memory.

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/capture/capture_to_features.h>
#include <facedrive/capture/plausibility.h>
#include <facedrive/core/result.h>
#include <facedrive/io/gltf_export.h>
#include <facedrive/runtime/evaluator.h>
#include <facedrive/runtime/frame_solver.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd {

/// What evaluating an animation took.
struct AnimationStats {
    int frames = 0;
    double prepareSeconds = 0.0;                ///< prepareFrame (RBF solves) over all frames
    double evaluateSeconds = 0.0;               ///< the evaluator over all frames
    double maxDisplacement = 0.0;               ///< largest vertex displacement seen, rig units
    std::vector<ImplausibleFrame> implausible;  ///< frames over PlausibilityLimits::maxDisplacement
    GltfExportReport gltf;                      ///< what a .glb holds (writeAnimation to .glb only)
    /// Per frame, the blendshape weights solved (methods with a basis; empty otherwise).
    std::vector<std::vector<float>> weights;
};

/// Called with each frame's #V x 3 positions, in order.
using FrameSink = std::function<void(const std::vector<float>& positions)>;

/// Called after each frame with (frames done, frames in all); may be empty.
using Progress = std::function<void(int done, int total)>;

/// Solves (with `solver`, the rig's) and evaluates every frame (features missing in a frame are left out of it)
/// and hands the positions to `sink`. Stops at the first failing frame, naming it.
Result<AnimationStats> evaluateAnimation(FrameSolver& solver, Evaluator& evaluator, const FeatureFrames& featureFrames, const FrameSink& sink,
                                         const Progress& progress = {}, const PlausibilityLimits& limits = {});

/// evaluateAnimation into `path`: a PC2 point cache when it ends in .pc2, an MDD point
/// cache at `gltf.rateHz` when it ends in .mdd, a glTF file with morph targets when it
/// ends in .glb (`gltf` says its rate, units and targets; the frames are held in memory
/// until then: with a blendshape method, the face's own shapes and their weights, plus
/// corrective targets for what they leave), else a folder of OBJ frames (frame_0000.obj,
/// ...). Each appears only if every frame succeeded.
Result<AnimationStats> writeAnimation(FrameSolver& solver, Evaluator& evaluator, const FeatureFrames& featureFrames, const std::string& path,
                                      const Progress& progress = {}, const PlausibilityLimits& limits = {}, const GltfExportOptions& gltf = {});

/// True when `path` ends in `extension` (".pc2"), ignoring case.
bool hasExtension(const std::string& path, const std::string& extension);

}  // namespace fd
