#include <facedrive/numerics/rigid_alignment.h>

#include <Eigen/SVD>

namespace fd {

Result<SimilarityTransform> umeyama(const Eigen::MatrixX3d& from, const Eigen::MatrixX3d& to) {
    auto rigid = kabsch(from, to);
    if (!rigid) return rigid.error();
    // With R fixed, the best scale is sum (R a_i . b_i) / sum |a_i|^2 over centred points.
    const Eigen::RowVector3d cf = from.colwise().mean(), ct = to.colwise().mean();
    const Eigen::MatrixX3d a = from.rowwise() - cf, b = to.rowwise() - ct;
    SimilarityTransform t;
    t.rotation = rigid->rotation;
    t.scale = (a * t.rotation.transpose()).cwiseProduct(b).sum() / a.squaredNorm();
    if (!(t.scale > 0.0)) return makeError(ErrorCode::InvalidInput, "similarity alignment: degenerate scale");
    t.translation = ct.transpose() - t.scale * t.rotation * cf.transpose();
    return t;
}

Result<RigidTransform> kabsch(const Eigen::Ref<const Eigen::MatrixX3d>& from, const Eigen::Ref<const Eigen::MatrixX3d>& to) {
    if (from.rows() < 3 || from.rows() != to.rows())
        return makeError(ErrorCode::InvalidInput, "rigid alignment needs at least 3 corresponding points, got " + std::to_string(from.rows()));
    const Eigen::RowVector3d cf = from.colwise().mean(), ct = to.colwise().mean();
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();  // sum of (from_i - cf)^T (to_i - ct), without temporaries
    for (Eigen::Index i = 0; i < from.rows(); ++i) H.noalias() += (from.row(i) - cf).transpose() * (to.row(i) - ct);
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d s = svd.singularValues();
    if (!(s[1] > 1e-9 * std::max(1.0, s[0]))) return makeError(ErrorCode::InvalidInput, "rigid alignment: the points are (nearly) collinear");
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;  // no reflections
    RigidTransform t;
    t.rotation = svd.matrixV() * D * svd.matrixU().transpose();
    t.translation = ct.transpose() - t.rotation * cf.transpose();
    return t;
}

}  // namespace fd
