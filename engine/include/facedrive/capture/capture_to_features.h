#pragma once
/// \file capture_to_features.h
/// From a marker capture to per-frame target feature positions: label matching, unit
/// conversion, gap filling, rigid head stabilisation and retargeting (docs/METHOD.md stage 1).

#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/capture/gap_filling.h>
#include <facedrive/capture/marker_set.h>
#include <facedrive/capture/retarget.h>
#include <facedrive/core/result.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd {

/// How a capture drives a rig.
struct CaptureOptions {
    RetargetOptions retarget;
    int neutralFrame = 0;    ///< frame (0-based row of the capture) holding the neutral face
    double unitScale = 1.0;  ///< capture units -> rig units
    /// Capture markers (columns) that move with the skull: rigid skin (forehead, nose
    /// bridge) or off the skin (a headband); features or not. Their pose in each frame is
    /// aligned (Kabsch) to the neutral frame; with RetargetMode::None and every one a
    /// feature, to the rig's rest positions. Empty: no stabilisation.
    std::vector<int> stabilizeMarkers;
    int maxGapFrames = 0;  ///< gaps up to this long are filled; longer ones leave the feature out
};

/// Per-frame target feature positions.
struct FeatureFrames {
    std::vector<Eigen::MatrixX3d> positions;  ///< per frame n x 3, rig units; a feature missing in a frame is a NaN row
    GapReport gaps;
    /// Frames with fewer than 3 stabilisation markers (after gap filling), or degenerate
    /// ones, that kept the head pose of the frame before (the neutral frame's at the start).
    int heldPoseFrames = 0;
    int frameCount() const { return static_cast<int>(positions.size()); }
};

/// For each rig feature, the capture column (marker index) with the same label. An
/// absent label is an error naming the feature and the file; unmatched markers are
/// returned in `unmatched` for a warning.
Result<std::vector<int>> matchMarkersToFeatures(const RigRuntime& rig, const MarkerSet& capture, const std::string& captureName,
                                                std::vector<std::string>* unmatched = nullptr);

/// Runs the whole chain for every frame. Errors name the capture and the frame: a
/// neutral frame with missing markers (retargeting trains on it), or with fewer than 3
/// stabilisation markers or degenerate ones (any other frame keeps the pose before it).
Result<FeatureFrames> captureToFeatures(const RigRuntime& rig, const MarkerSet& capture, const std::vector<int>& match, const CaptureOptions& options,
                                        const std::string& captureName);

}  // namespace fd
