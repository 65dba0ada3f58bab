#pragma once
/// \file marker_neighbours.h
/// Which markers a marker's motion is compared with: those that move with it. Along the
/// skin where a rig says (its geodesics go round the mouth and the eyes, so a lip's
/// neighbours are on its own lip); else, over a whole take, the nearest of the markers that
/// stay near it (the other lip is far whenever the mouth opens); else, live and without a
/// rig, the nearest in the first frame.

#include <vector>

#include <Eigen/Core>

#include <facedrive/capture/marker_set.h>

namespace fd::cleaning {

/// Each row's `count` neighbours, nearest first: by its row of `skin` where that gives
/// `count` finite distances to others, else by its row of `distance` (NaN and infinite
/// entries, and the diagonal, are never chosen).
std::vector<std::vector<int>> chooseNeighbours(const Eigen::MatrixXd& distance, const Eigen::MatrixXd* skin, int count);

/// Distances between a take's markers in the first frame where both have a sample (NaN
/// where they never do).
Eigen::MatrixXd restDistances(const MarkerSet& take);

/// `rest`'s distances from each marker to those of its `candidates` nearest in `rest` that
/// stay near it over the take (infinite for the others): the 90th percentile of their
/// distance in the frames where both have a sample is within 1.5 times (kStretch) the rest one.
/// The head's motion leaves that distance as it is; markers across the mouth are far apart
/// whenever it opens; the percentile ignores faults that last under a tenth of the take.
Eigen::MatrixXd stayingNearDistances(const MarkerSet& take, const Eigen::MatrixXd& rest, int candidates);

}  // namespace fd::cleaning
