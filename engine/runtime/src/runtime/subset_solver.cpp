#include <facedrive/runtime/subset_solver.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <facedrive/core/missing_samples.h>
#include <facedrive/runtime/subset_cache.h>

namespace fd {

struct SubsetSolver::Caches {
    SubsetCache<Eigen::PartialPivLU<Eigen::MatrixXd>> present;  // keyed by the present set
    SubsetCache<Eigen::LDLT<Eigen::MatrixXd>> missing;          // keyed by the present set too
};

SubsetSolver::SubsetSolver() : m_caches(std::make_shared<Caches>()) {}

SubsetSolver::SubsetSolver(Eigen::MatrixXd matrix) : m_matrix(std::move(matrix)), m_caches(std::make_shared<Caches>()) {}

namespace {

/// The present rows of `values` and the two index lists, into the scratch's buffers.
void splitRows(const Eigen::MatrixX3d& values, SubsetSolver::Scratch& scratch) {
    const Eigen::Index n = values.rows();
    scratch.present.resize(static_cast<size_t>(n));
    scratch.kept.clear(), scratch.missing.clear();
    scratch.kept.reserve(static_cast<size_t>(n)), scratch.missing.reserve(static_cast<size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) {
        scratch.present[i] = !isMissing(values.row(i));
        (scratch.present[i] ? scratch.kept : scratch.missing).push_back(i);
    }
    for (Eigen::MatrixX3d* m : {&scratch.gathered, &scratch.rhs, &scratch.solved}) m->resize(n, 3);  // no-ops after the first frame
}

Error sizeMismatch(Eigen::Index size, Eigen::Index rows) {
    return makeError(ErrorCode::InvalidInput, "system of " + std::to_string(size) + " rows given " + std::to_string(rows) + " values");
}

}  // namespace

Result<Eigen::MatrixX3d> SubsetSolver::solvePresent(const Eigen::MatrixX3d& values) const {
    Scratch scratch;
    Eigen::MatrixX3d out;
    if (auto solved = solvePresent(values, out, scratch); !solved) return solved.error();
    return out;
}

Result<void> SubsetSolver::solvePresent(const Eigen::MatrixX3d& values, Eigen::MatrixX3d& out, Scratch& scratch) const {
    if (values.rows() != size()) return sizeMismatch(size(), values.rows());
    splitRows(values, scratch);
    const auto& kept = scratch.kept;
    out.setZero(values.rows(), 3);
    if (kept.empty()) return {};
    auto lu = m_caches->present.get(scratch.present, [&]() -> Result<Eigen::PartialPivLU<Eigen::MatrixXd>> {
        Eigen::PartialPivLU<Eigen::MatrixXd> factorised(m_matrix(kept, kept));
        if (!(factorised.rcond() > 1e-14))
            return makeError(ErrorCode::Singular,
                             scratch.missing.empty() ? "RBF matrix is singular" : "RBF matrix restricted to the present features is singular");
        return factorised;
    });
    if (!lu) return lu.error();
    const auto k = static_cast<Eigen::Index>(kept.size());
    auto rhs = scratch.gathered.topRows(k);
    for (Eigen::Index r = 0; r < k; ++r) rhs.row(r) = values.row(kept[r]);
    auto c = scratch.solved.topRows(k);
    c = (*lu)->solve(rhs);
    for (Eigen::Index r = 0; r < k; ++r) out.row(kept[r]) = c.row(r);
    return {};
}

Result<Eigen::MatrixX3d> SubsetSolver::completeMissing(const Eigen::MatrixX3d& values) const {
    Scratch scratch;
    Eigen::MatrixX3d out;
    if (auto completed = completeMissing(values, out, scratch); !completed) return completed.error();
    return out;
}

Result<void> SubsetSolver::completeMissing(const Eigen::MatrixX3d& values, Eigen::MatrixX3d& out, Scratch& scratch) const {
    if (values.rows() != size()) return sizeMismatch(size(), values.rows());
    splitRows(values, scratch);
    const auto& kept = scratch.kept;
    const auto& missing = scratch.missing;
    out = values;
    if (missing.empty()) return {};
    if (kept.empty()) {
        out.setZero();
        return {};
    }
    auto ldlt = m_caches->missing.get(scratch.present, [&]() -> Result<Eigen::LDLT<Eigen::MatrixXd>> {
        Eigen::LDLT<Eigen::MatrixXd> factorised(m_matrix(missing, missing));
        if (factorised.info() != Eigen::Success || !factorised.isPositive())
            return makeError(ErrorCode::Singular, "biharmonic energy restricted to the missing features is not positive definite");
        return factorised;
    });
    if (!ldlt) return ldlt.error();
    // K_mm v_m = -K_mp v_p, the product gathered row by row (no temporaries).
    const auto m = static_cast<Eigen::Index>(missing.size());
    auto rhs = scratch.rhs.topRows(m);
    rhs.setZero();
    for (Eigen::Index r = 0; r < m; ++r)
        for (Eigen::Index j : kept) rhs.row(r) -= m_matrix(missing[r], j) * values.row(j);
    auto v = scratch.solved.topRows(m);
    v = (*ldlt)->solve(rhs);
    for (Eigen::Index r = 0; r < m; ++r) out.row(missing[r]) = v.row(r);
    return {};
}

}  // namespace fd
