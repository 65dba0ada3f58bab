#pragma once
/// \file marker_filters.h
/// Temporal filters of a capture: noise smoothing and label renaming before matching,
/// and resampling the retargeted feature frames to another frame rate.

#include <map>
#include <string>

#include <facedrive/capture/capture_to_features.h>
#include <facedrive/capture/marker_set.h>
#include <facedrive/core/result.h>

namespace fd {

/// Centred moving average over 2 * radius + 1 frames of each marker, over the samples
/// present in the window (a missing sample stays missing; gaps are not bridged).
void smoothMarkers(MarkerSet& markers, int radius);

/// Renames labels by `map` (capture label -> rig feature name); fails if two labels
/// would end up the same, naming them.
Result<void> renameMarkers(MarkerSet& markers, const std::map<std::string, std::string>& map, const std::string& captureName);

/// Reads a label map: a JSON object of "capture label": "feature name".
Result<std::map<std::string, std::string>> readLabelMap(const std::string& path);

/// Feature frames at `outputHz` from frames at `inputHz`: each output time is linearly
/// interpolated between the two capture frames around it; a feature is present there
/// only if it is present in both.
FeatureFrames resampleFeatureFrames(const FeatureFrames& frames, double inputHz, double outputHz);

}  // namespace fd
