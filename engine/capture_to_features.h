#pragma once
/// \file capture_to_features.h
/// From a marker capture to per-frame target feature positions: label matching, unit
/// conversion and retargeting (METHOD.md stage 1).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/marker_set.h"
#include "engine/result.h"
#include "engine/retarget.h"
#include "engine/rig.h"

namespace fd {

/// How a capture drives a rig.
struct CaptureOptions {
    RetargetOptions retarget;
    int neutralFrame = 0;       ///< frame (0-based row of the capture) holding the neutral face
    double unitScale = 1.0;     ///< capture units -> rig units
};

/// For each rig feature, the capture column (marker index) with the same label. An
/// absent label is an error naming the feature and the file; unmatched markers are
/// returned in `unmatched` for a warning.
Result<std::vector<int>> matchMarkersToFeatures(const Rig& rig, const MarkerSet& capture, const std::string& captureName,
                                                std::vector<std::string>* unmatched = nullptr);

/// Target-space feature positions (n x 3, rig units) for every frame of the capture.
/// Missing samples are reported as not supported yet (error naming frame and marker).
Result<std::vector<Eigen::MatrixX3d>> captureToFeatures(const Rig& rig, const MarkerSet& capture, const std::vector<int>& match,
                                                        const CaptureOptions& options, const std::string& captureName);

}  // namespace fd
