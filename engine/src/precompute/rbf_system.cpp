#include <facedrive/precompute/rbf_system.h>

#include <Eigen/LU>

namespace fd {

Result<RbfSystem> RbfSystem::create(const Eigen::MatrixXd& distances, const Eigen::VectorXd& radii, RadialKernel kernel) {
    const Eigen::Index n = distances.rows();
    for (Eigen::Index j = 0; j < n; ++j)
        if (!(radii[j] > 0.0)) {
            Eigen::Index other = 0;
            for (Eigen::Index i = 0; i < n; ++i)
                if (i != j && distances(i, j) <= 0.0) other = i;
            return makeError(ErrorCode::Singular, "RBF centres " + std::to_string(other) + " and " + std::to_string(j) + " coincide");
        }
    Eigen::MatrixXd matrix(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) matrix(i, j) = evaluateKernel(kernel, distances(i, j), radii[j]);
    if (!matrix.allFinite()) return makeError(ErrorCode::Singular, "RBF matrix has non-finite entries");
    RbfSystem system;
    system.m_rcond = Eigen::PartialPivLU<Eigen::MatrixXd>(matrix).rcond();
    if (!(system.m_rcond > 1e-14))
        return makeError(ErrorCode::Singular, "RBF matrix is singular (reciprocal condition " + std::to_string(system.m_rcond) + ")");
    system.m_radii = radii;
    system.m_kernel = kernel;
    system.m_solver = SubsetSolver(std::move(matrix));
    return system;
}

}  // namespace fd
