#pragma once
/// \file gap_filling.h
/// Filling short gaps in marker trajectories; long gaps stay missing.

#include <facedrive/capture/marker_set.h>

namespace fd {

/// What gap filling did.
struct GapReport {
    long filledSamples = 0;   ///< samples interpolated
    long missingSamples = 0;  ///< samples left missing (gaps longer than the limit, or at an end)
};

/// Fills each run of at most `maxGapFrames` missing frames that has samples on both
/// sides with a cubic Hermite curve through the neighbouring samples (slopes from
/// finite differences, so position and velocity are continuous). Longer gaps and
/// gaps at the start or end are left missing: inventing long motion is worse than
/// leaving the feature out of those frames.
GapReport fillShortGaps(MarkerSet& markers, int maxGapFrames);

}  // namespace fd
