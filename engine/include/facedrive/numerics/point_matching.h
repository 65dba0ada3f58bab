#pragma once
/// \file point_matching.h
/// The same points in another frame and order: each target point's counterpart among the
/// source points, and the similarity (scale, rotation, translation) that puts the source
/// onto the target. How a basis made for a mesh finds its vertices in an export of that
/// mesh (welded, reordered, in other units or turned).

#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>
#include <facedrive/numerics/rigid_alignment.h>

namespace fd {

struct PointMatch {
    std::vector<int> sourceOf;      ///< per target point, its source point
    SimilarityTransform transform;  ///< source -> target
    double worst = 0.0;             ///< the largest distance of a target point from its matched source, target units
};

/// Iterated closest points with a similarity, started from the two sets' centroids and
/// spreads; each target point then takes its nearest source point. Fails, naming
/// `targetName` and the distance, when a target point stays further than `tolerance`
/// (a fraction of the target's bounding-box diagonal) from every source point.
Result<PointMatch> matchPoints(const Eigen::MatrixX3d& target, const Eigen::MatrixX3d& source, double tolerance, const std::string& targetName);

}  // namespace fd
