#pragma once
/// \file retarget.h
/// Retargeting source motion-capture markers into target feature positions with an
/// inverse-multiquadric RBF trained on the neutral frame (paper section 2.1,
/// docs/METHOD.md stage 1, with our readings of its open points).

#include <optional>

#include <Eigen/Core>
#include <Eigen/LU>

#include <facedrive/core/result.h>

namespace fd {

/// none: markers already are target feature positions. paper: M^k = Phi^k W literally.
/// spatial: f(F) = sum_j w_j phi_j(d(F, F_j^0)) + A F + b (the identity when source = target).
enum class RetargetMode { None, Spatial, Paper };

/// Kernel radius: our reading (one per centre from the neutral frame) or the paper's
/// literal per-row, per-frame r_i = min_{j != i} |F_i^k - F_j^k|.
enum class RetargetRadius { PerCenter, PaperPerRow };

/// Options of the retargeting.
struct RetargetOptions {
    RetargetMode mode = RetargetMode::Spatial;
    RetargetRadius radius = RetargetRadius::PerCenter;
};

/// Trained source -> target map for one capture; n markers matched to n features.
class Retargeter {
public:
    /// sourceNeutral: n x 3 markers at the neutral frame. target: n x 3 feature rest
    /// positions. targetGeodesics: n x n feature-to-feature geodesics on the target.
    /// sourceGeodesics: n x n geodesics on a source neutral mesh when there is one;
    /// otherwise the target's, scaled by the ratio of mean inter-marker distances.
    static Result<Retargeter> create(const Eigen::MatrixX3d& sourceNeutral, const Eigen::MatrixX3d& target, const Eigen::MatrixXd& targetGeodesics,
                                     const RetargetOptions& options, const std::optional<Eigen::MatrixXd>& sourceGeodesics = std::nullopt);

    /// Target feature positions (n x 3) for one frame of source markers (n x 3).
    Eigen::MatrixX3d apply(const Eigen::MatrixX3d& sourceFrame) const;

    /// apply() into `out`, the frame's kernel matrix in `kernel` (both reused: from the
    /// second frame on, nothing is allocated). `out` must not be `sourceFrame`.
    void apply(const Eigen::MatrixX3d& sourceFrame, Eigen::MatrixX3d& out, Eigen::MatrixXd& kernel) const;

private:
    Retargeter() = default;
    /// Kernel matrix of frame markers against the neutral centres, into `k` (n x n).
    void frameKernel(const Eigen::MatrixX3d& sourceFrame, Eigen::MatrixXd& k) const;

    RetargetOptions m_options;
    Eigen::MatrixX3d m_neutral;                                                  // F^0
    Eigen::MatrixXd m_geodesics;                                                 // source geodesics g_ij, symmetric, zero diagonal
    Eigen::VectorXd m_radius;                                                    // c_j
    Eigen::MatrixX3d m_weights;                                                  // W (n x 3)
    Eigen::Matrix<double, 4, 3> m_affine = Eigen::Matrix<double, 4, 3>::Zero();  // [A^T; b^T] (spatial)
};

}  // namespace fd
