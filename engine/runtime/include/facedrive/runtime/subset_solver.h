#pragma once
/// \file subset_solver.h
/// A dense n x n system over the features, solved each frame on the features present
/// (or missing) in it: the RBF systems and the biharmonic completion. Factorisations are
/// made on first use and cached per set (numerics/subset_cache.h); copies share them.
/// The header names no solver: the factorisations live in the source.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>

namespace fd {

class SubsetSolver {
public:
    /// Buffers a solve reuses: frame after frame with the same set of present rows (its
    /// factorisation cached), the solves below allocate nothing.
    struct Scratch {
        std::vector<bool> present;
        std::vector<Eigen::Index> kept, missing;
        Eigen::MatrixX3d gathered, rhs, solved;  // n x 3 each, their top rows in use
    };

    /// An empty (0 x 0) system.
    SubsetSolver();
    explicit SubsetSolver(Eigen::MatrixXd matrix);

    const Eigen::MatrixXd& matrix() const { return m_matrix; }
    Eigen::Index size() const { return m_matrix.rows(); }

    /// n x 3 coefficients C of the system restricted to the rows of `values` that are
    /// present (not NaN): K_pp C_p = values_p, C = 0 on the missing rows. LU with partial
    /// pivoting (multiquadric matrices are not positive definite); fails when the
    /// restricted matrix is singular.
    Result<Eigen::MatrixX3d> solvePresent(const Eigen::MatrixX3d& values) const;
    Result<void> solvePresent(const Eigen::MatrixX3d& values, Eigen::MatrixX3d& out, Scratch& scratch) const;

    /// `values` with the missing (NaN) rows replaced by the minimiser of the quadratic
    /// form v^T K v given the present rows: K_mm v_m = -K_mp v_p (LDLT; K symmetric).
    /// All missing: zero. Fails when K_mm is not positive definite.
    Result<Eigen::MatrixX3d> completeMissing(const Eigen::MatrixX3d& values) const;
    Result<void> completeMissing(const Eigen::MatrixX3d& values, Eigen::MatrixX3d& out, Scratch& scratch) const;

private:
    struct Caches;
    Eigen::MatrixXd m_matrix;
    std::shared_ptr<Caches> m_caches;
};

}  // namespace fd
