#pragma once
/// \file plausibility.h
/// Guard rails for a performance: markers that jump between frames, and the size that
/// limits on motion are stated against.

#include <limits>
#include <vector>

#include <facedrive/capture/capture_to_features.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd {

/// The face's size: the diagonal of the bounding box of the rig's features at rest (the
/// part of the mesh the markers cover; a head with shoulders is not a bigger face).
double faceSize(const RigRuntime& rig);

/// A frame whose deformation is implausible: a vertex moved further than the limit.
struct ImplausibleFrame {
    int frame = 0;
    int vertex = 0;             ///< the vertex that moved furthest
    double displacement = 0.0;  ///< how far, rig units
};

/// Guard rails: a vertex displaced further than this (rig units) marks its frame
/// implausible; with `strict` the first such frame is an error and nothing is written.
struct PlausibilityLimits {
    double maxDisplacement = std::numeric_limits<double>::infinity();
    bool strict = false;
};

/// A feature that moved further than the limit from one frame to the next.
struct MarkerJump {
    int frame = 0;  ///< the frame it arrived in
    int feature = 0;
    double distance = 0.0;
};

/// Every jump over `limit` (rig units) between consecutive frames where the feature is present.
std::vector<MarkerJump> findMarkerJumps(const FeatureFrames& frames, double limit);

}  // namespace fd
