#pragma once
/// \file rigid_alignment.h
/// Least-squares rigid alignment of point sets (Kabsch 1976), for head stabilisation.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <facedrive/core/result.h>

namespace fd {

/// x -> rotation * x + translation.
struct RigidTransform {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    Eigen::RowVector3d apply(const Eigen::RowVector3d& x) const { return (rotation * x.transpose() + translation).transpose(); }
};

/// x -> scale * rotation * x + translation.
struct SimilarityTransform {
    double scale = 1.0;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    Eigen::RowVector3d apply(const Eigen::RowVector3d& x) const { return (scale * rotation * x.transpose() + translation).transpose(); }
};

/// The similarity minimising sum_i |s R from_i + t - to_i|^2 (Umeyama 1991); the same
/// preconditions as kabsch.
Result<SimilarityTransform> umeyama(const Eigen::MatrixX3d& from, const Eigen::MatrixX3d& to);

/// The proper rotation and translation minimising sum_i |R from_i + t - to_i|^2 over
/// corresponding rows (k x 3 each). Fails with fewer than 3 points or when they are
/// (nearly) collinear, where the rotation about their line is undetermined.
/// Allocates nothing (takes blocks of larger matrices too).
Result<RigidTransform> kabsch(const Eigen::Ref<const Eigen::MatrixX3d>& from, const Eigen::Ref<const Eigen::MatrixX3d>& to);

}  // namespace fd
