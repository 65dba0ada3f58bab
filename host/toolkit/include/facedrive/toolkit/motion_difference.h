#pragma once
/// \file motion_difference.h
/// How far one rig's face moves from a reference rig's on the same feature targets: what
/// the multilevel precompute is measured by against the full-resolution one.
#include <vector>

#include <Eigen/Core>

#include <facedrive/runtime/deformation_method.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd::toolkit {

/// sqrt(sum |a - b|^2 / sum |b - rest|^2) over the vertices and frames, a from `rig` and b
/// from `reference` (same mesh and features), each frame's targets the features' positions:
/// the part of the reference's motion the other rig gets wrong (0: the same face). It bounds
/// how far a fidelity figure (docs/FIDELITY.md, the same ratio against truth) can move.
double motionDifference(const RigRuntime& rig, const RigRuntime& reference, const std::vector<Eigen::MatrixX3d>& targets, DeformationMethod method);

}  // namespace fd::toolkit
