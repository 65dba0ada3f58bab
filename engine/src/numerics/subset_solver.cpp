#include <facedrive/numerics/subset_solver.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <facedrive/core/missing_samples.h>
#include <facedrive/numerics/subset_cache.h>

namespace fd {

struct SubsetSolver::Caches {
    SubsetCache<Eigen::PartialPivLU<Eigen::MatrixXd>> present;  // keyed by the present set
    SubsetCache<Eigen::LDLT<Eigen::MatrixXd>> missing;          // keyed by the present set too
};

SubsetSolver::SubsetSolver() : m_caches(std::make_shared<Caches>()) {}

SubsetSolver::SubsetSolver(Eigen::MatrixXd matrix) : m_matrix(std::move(matrix)), m_caches(std::make_shared<Caches>()) {}

namespace {

void splitRows(const std::vector<bool>& present, std::vector<Eigen::Index>& kept, std::vector<Eigen::Index>& missing) {
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(present.size()); ++i) (present[i] ? kept : missing).push_back(i);
}

}  // namespace

Result<Eigen::MatrixX3d> SubsetSolver::solvePresent(const Eigen::MatrixX3d& values) const {
    if (values.rows() != size()) return makeError(ErrorCode::InvalidInput, "system of " + std::to_string(size()) + " rows given " + std::to_string(values.rows()) + " values");
    const std::vector<bool> present = presentRows(values);
    std::vector<Eigen::Index> kept, missing;
    splitRows(present, kept, missing);
    Eigen::MatrixX3d result = Eigen::MatrixX3d::Zero(values.rows(), 3);
    if (kept.empty()) return result;
    auto lu = m_caches->present.get(present, [&]() -> Result<Eigen::PartialPivLU<Eigen::MatrixXd>> {
        Eigen::PartialPivLU<Eigen::MatrixXd> factorised(m_matrix(kept, kept));
        if (!(factorised.rcond() > 1e-14))
            return makeError(ErrorCode::Singular, missing.empty() ? "RBF matrix is singular" : "RBF matrix restricted to the present features is singular");
        return factorised;
    });
    if (!lu) return lu.error();
    const Eigen::MatrixX3d c = (*lu)->solve(values(kept, Eigen::placeholders::all));
    result(kept, Eigen::placeholders::all) = c;
    return result;
}

Result<Eigen::MatrixX3d> SubsetSolver::completeMissing(const Eigen::MatrixX3d& values) const {
    if (values.rows() != size()) return makeError(ErrorCode::InvalidInput, "system of " + std::to_string(size()) + " rows given " + std::to_string(values.rows()) + " values");
    const std::vector<bool> present = presentRows(values);
    std::vector<Eigen::Index> kept, missing;
    splitRows(present, kept, missing);
    if (missing.empty()) return values;
    if (kept.empty()) return Eigen::MatrixX3d(Eigen::MatrixX3d::Zero(values.rows(), 3));
    auto ldlt = m_caches->missing.get(present, [&]() -> Result<Eigen::LDLT<Eigen::MatrixXd>> {
        Eigen::LDLT<Eigen::MatrixXd> factorised(m_matrix(missing, missing));
        if (factorised.info() != Eigen::Success || !factorised.isPositive())
            return makeError(ErrorCode::Singular, "biharmonic energy restricted to the missing features is not positive definite");
        return factorised;
    });
    if (!ldlt) return ldlt.error();
    const Eigen::MatrixX3d keptValues = values(kept, Eigen::placeholders::all);
    Eigen::MatrixX3d out = values;
    out(missing, Eigen::placeholders::all) = -(*ldlt)->solve(m_matrix(missing, kept) * keptValues);
    return out;
}

}  // namespace fd
