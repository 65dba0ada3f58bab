#pragma once
/// \file morph_targets.h
/// An animation compressed into morph targets: the principal components of its
/// displacements from the rest pose, and each frame's coefficients. Formats without a
/// vertex cache (glTF) carry an animation this way.

#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>

namespace fd {

/// rest + sum_k coefficients(t, k) * targets.row(k) approximates frame t.
struct MorphTargets {
    Eigen::MatrixXf targets;       ///< K x 3V, orthonormal directions of displacement
    Eigen::MatrixXf coefficients;  ///< frames x K
    /// sqrt(sum |approximation - frame|^2 / sum |frame - rest|^2) over all vertices and
    /// frames: 0 exact, 1 no better than the rest pose (0 for a still animation).
    double unexplained = 0.0;
};

struct MorphTargetOptions {
    int targets = 0;  ///< K; 0: the smallest K that leaves at most maxUnexplained, capped by maxTargets
    int maxTargets = 64;
    double maxUnexplained = 0.005;
};

/// The principal components of `frames` (each #V x 3 floats) about `rest` (#V x 3).
/// `name` prefixes errors: no frames, a frame of the wrong size, K out of range.
Result<MorphTargets> compressToMorphTargets(const std::vector<float>& rest, const std::vector<std::vector<float>>& frames, const MorphTargetOptions& options,
                                            const std::string& name);

}  // namespace fd
