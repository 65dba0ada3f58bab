#pragma once
/// \file sparse_cholesky.h
/// Sparse symmetric positive-definite factorisation: CHOLMOD's supernodal LLT when
/// facedrive was built with SuiteSparse, Eigen's SimplicialLDLT otherwise.

#include <memory>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <facedrive/core/result.h>

namespace fd {

/// Factorise once, solve many right-hand sides (the heat method's whole point).
class SparseCholesky {
public:
    /// Factorises the SPD matrix `A` (lower triangle used); fails if it is not SPD.
    static Result<SparseCholesky> factorise(const Eigen::SparseMatrix<double>& A);

    /// Solves A X = B for a block of right-hand sides.
    Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const;

    /// "cholmod-supernodal" or "eigen-simplicial-ldlt".
    static const char* backendName();

    SparseCholesky(SparseCholesky&&) noexcept;
    SparseCholesky& operator=(SparseCholesky&&) noexcept;
    ~SparseCholesky();

private:
    struct Impl;
    explicit SparseCholesky(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> m_impl;
};

}  // namespace fd
