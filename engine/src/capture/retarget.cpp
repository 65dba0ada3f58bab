#include <facedrive/capture/retarget.h>

#include <limits>

#include <facedrive/runtime/rbf_kernels.h>

namespace fd {

Result<Retargeter> Retargeter::create(const Eigen::MatrixX3d& sourceNeutral, const Eigen::MatrixX3d& target, const Eigen::MatrixXd& targetGeodesics,
                                      const RetargetOptions& options, const std::optional<Eigen::MatrixXd>& sourceGeodesics) {
    const Eigen::Index n = sourceNeutral.rows();
    Retargeter r;
    r.m_options = options;
    r.m_neutral = sourceNeutral;
    if (options.mode == RetargetMode::None) return r;
    if (!sourceNeutral.allFinite()) return makeError(ErrorCode::InvalidInput, "retargeting: the neutral frame has missing or non-finite markers");

    const Eigen::MatrixXd sourceEuclidean = pairwiseDistances(sourceNeutral);
    if (sourceGeodesics) {
        r.m_geodesics = *sourceGeodesics;
    } else {
        // Our reading: target geodesics scaled by the source/target size ratio.
        const Eigen::MatrixXd targetEuclidean = pairwiseDistances(target);
        const double ratio = sourceEuclidean.sum() / targetEuclidean.sum();
        r.m_geodesics = ratio * targetGeodesics;
    }
    r.m_geodesics = 0.5 * (r.m_geodesics + r.m_geodesics.transpose()).eval();
    r.m_geodesics.diagonal().setZero();
    r.m_radius = nearestNeighborRadii(sourceEuclidean);
    if (!(r.m_radius.minCoeff() > 0.0)) return makeError(ErrorCode::InvalidInput, "retargeting: two source markers coincide in the neutral frame");

    Eigen::MatrixXd phi(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)  // at frame 0 the paper's row radius is c_i
            phi(i, j) = inverseMultiquadric(r.m_geodesics(i, j), r.m_radius[options.radius == RetargetRadius::PaperPerRow ? i : j]);

    if (options.mode == RetargetMode::Paper) {
        Eigen::PartialPivLU<Eigen::MatrixXd> lu(phi);
        if (!(lu.rcond() > 1e-14)) return makeError(ErrorCode::Singular, "retargeting: the neutral-frame kernel matrix is singular");
        r.m_weights = lu.solve(target);
        return r;
    }
    // Spatial: [Phi P; P^T 0] [W; V] = [M; 0], P = [F^0 1], so affine motion is exact.
    Eigen::MatrixXd system = Eigen::MatrixXd::Zero(n + 4, n + 4);
    system.topLeftCorner(n, n) = phi;
    Eigen::MatrixXd P(n, 4);
    P << sourceNeutral, Eigen::VectorXd::Ones(n);
    system.topRightCorner(n, 4) = P;
    system.bottomLeftCorner(4, n) = P.transpose();
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + 4, 3);
    rhs.topRows(n) = target;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(system);
    if (lu.rank() < n + 4)
        return makeError(ErrorCode::Singular, "retargeting: the neutral markers are degenerate (all on one plane or line?) for the spatial mode");
    const Eigen::MatrixXd solution = lu.solve(rhs);
    r.m_weights = solution.topRows(n);
    r.m_affine = solution.bottomRows(4);
    return r;
}

void Retargeter::frameKernel(const Eigen::MatrixX3d& F, Eigen::MatrixXd& k) const {
    const Eigen::Index n = F.rows();
    k.resize(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        double rowRadius = 0.0;
        if (m_options.radius == RetargetRadius::PaperPerRow) {
            rowRadius = std::numeric_limits<double>::infinity();
            for (Eigen::Index j = 0; j < n; ++j)
                if (j != i) rowRadius = std::min(rowRadius, (F.row(i) - F.row(j)).norm());
        }
        for (Eigen::Index j = 0; j < n; ++j) {
            // Our reading of frame-k geodesics: the neutral geodesic scaled by the change of
            // the Euclidean distance to the centre; a marker's own centre: its displacement.
            const double now = (F.row(i) - m_neutral.row(j)).norm();
            const double d = i == j ? now : m_geodesics(i, j) * now / (m_neutral.row(i) - m_neutral.row(j)).norm();
            k(i, j) = inverseMultiquadric(d, m_options.radius == RetargetRadius::PaperPerRow ? rowRadius : m_radius[j]);
        }
    }
}

Eigen::MatrixX3d Retargeter::apply(const Eigen::MatrixX3d& F) const {
    Eigen::MatrixX3d out;
    Eigen::MatrixXd kernel;
    apply(F, out, kernel);
    return out;
}

void Retargeter::apply(const Eigen::MatrixX3d& F, Eigen::MatrixX3d& out, Eigen::MatrixXd& kernel) const {
    if (m_options.mode == RetargetMode::None) {
        out = F;
        return;
    }
    frameKernel(F, kernel);
    out.noalias() = kernel * m_weights;
    if (m_options.mode == RetargetMode::Spatial) {  // + [F 1] [A^T; b^T]
        out.noalias() += F * m_affine.topRows<3>();
        out.rowwise() += m_affine.row(3);
    }
}

}  // namespace fd
