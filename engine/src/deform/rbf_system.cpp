#include <facedrive/deform/rbf_system.h>

#include <facedrive/core/missing_samples.h>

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
    RbfSystem system;
    system.m_radii = radii;
    system.m_kernel = kernel;
    system.m_matrix.resize(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) system.m_matrix(i, j) = evaluateKernel(kernel, distances(i, j), radii[j]);
    if (!system.m_matrix.allFinite()) return makeError(ErrorCode::Singular, "RBF matrix has non-finite entries");
    system.m_lu.compute(system.m_matrix);
    system.m_rcond = system.m_lu.rcond();
    if (!(system.m_rcond > 1e-14))
        return makeError(ErrorCode::Singular, "RBF matrix is singular (reciprocal condition " + std::to_string(system.m_rcond) + ")");
    return system;
}

Eigen::MatrixX3d RbfSystem::solve(const Eigen::MatrixX3d& values) const { return m_lu.solve(values); }

Result<Eigen::MatrixX3d> RbfSystem::solveSubset(const Eigen::MatrixX3d& values) const {
    const std::vector<bool> present = presentRows(values);
    std::vector<Eigen::Index> kept;
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(present.size()); ++i)
        if (present[i]) kept.push_back(i);
    if (kept.size() == present.size()) return solve(values);
    Eigen::MatrixX3d result = Eigen::MatrixX3d::Zero(values.rows(), 3);
    if (kept.empty()) return result;
    const Eigen::Index m = static_cast<Eigen::Index>(kept.size());
    auto lu = m_cache->get(present, [&]() -> Result<Eigen::PartialPivLU<Eigen::MatrixXd>> {
        Eigen::MatrixXd sub(m, m);
        for (Eigen::Index a = 0; a < m; ++a)
            for (Eigen::Index b = 0; b < m; ++b) sub(a, b) = m_matrix(kept[a], kept[b]);
        Eigen::PartialPivLU<Eigen::MatrixXd> factorised(sub);
        if (!(factorised.rcond() > 1e-14)) return makeError(ErrorCode::Singular, "RBF matrix restricted to the present features is singular");
        return factorised;
    });
    if (!lu) return lu.error();
    Eigen::MatrixX3d subValues(m, 3);
    for (Eigen::Index a = 0; a < m; ++a) subValues.row(a) = values.row(kept[a]);
    const Eigen::MatrixX3d c = (*lu)->solve(subValues);
    for (Eigen::Index a = 0; a < m; ++a) result.row(kept[a]) = c.row(a);
    return result;
}

}  // namespace fd
