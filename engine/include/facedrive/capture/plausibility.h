#pragma once
/// \file plausibility.h
/// Guard rails for a performance: markers that jump between frames, and the size that
/// limits on motion are stated against.

#include <vector>

#include <facedrive/capture/capture_to_features.h>
#include <facedrive/deform/rig_runtime.h>

namespace fd {

/// The face's size: the diagonal of the bounding box of the rig's features at rest (the
/// part of the mesh the markers cover; a head with shoulders is not a bigger face).
double faceSize(const RigRuntime& rig);

/// A feature that moved further than the limit from one frame to the next.
struct MarkerJump {
    int frame = 0;    ///< the frame it arrived in
    int feature = 0;
    double distance = 0.0;
};

/// Every jump over `limit` (rig units) between consecutive frames where the feature is present.
std::vector<MarkerJump> findMarkerJumps(const FeatureFrames& frames, double limit);

}  // namespace fd
