#include <facedrive/numerics/sparse_cholesky.h>

#include <algorithm>

#ifdef FACEDRIVE_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

namespace fd {

struct SparseCholesky::Impl {
#ifdef FACEDRIVE_HAVE_CHOLMOD
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver;
#else
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver;
#endif
};

SparseCholesky::SparseCholesky(std::unique_ptr<Impl> impl) : m_impl(std::move(impl)) {}
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;
SparseCholesky::~SparseCholesky() = default;

Result<SparseCholesky> SparseCholesky::factorise(const Eigen::SparseMatrix<double>& A) {
    auto impl = std::make_unique<Impl>();
    impl->solver.compute(A);
    if (impl->solver.info() != Eigen::Success) return makeError(ErrorCode::Singular, "sparse Cholesky factorisation failed: matrix is not positive definite");
    return SparseCholesky(std::move(impl));
}

#ifndef FACEDRIVE_HAVE_CHOLMOD
namespace {

/// Right-hand sides solved together: each pass over the factor serves this many.
constexpr Eigen::Index kBlock = 8;
using RowBlock = Eigen::Matrix<double, Eigen::Dynamic, kBlock, Eigen::RowMajor>;

/// Solves P A P^T = L D L^T for kBlock columns at once. Eigen's own solve walks the
/// whole factor once per column; with the columns interleaved, one walk serves all,
/// and the factor (tens of MB on 100k vertices) is read from memory once per block.
void solveBlock(const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>& ldlt, RowBlock& x) {
    const Eigen::SparseMatrix<double>& L = ldlt.matrixL().nestedExpression();
    const auto& D = ldlt.vectorD();
    const Eigen::Index n = L.outerSize();
    const int* outer = L.outerIndexPtr();
    const int* inner = L.innerIndexPtr();
    const double* value = L.valuePtr();
    for (Eigen::Index j = 0; j < n; ++j)  // L z = y (unit diagonal, strictly lower part stored)
        for (int p = outer[j]; p < outer[j + 1]; ++p)
            if (inner[p] > j) x.row(inner[p]) -= value[p] * x.row(j);
    for (Eigen::Index j = 0; j < n; ++j) x.row(j) /= D[j];
    for (Eigen::Index j = n - 1; j >= 0; --j)  // L^T v = w
        for (int p = outer[j]; p < outer[j + 1]; ++p)
            if (inner[p] > j) x.row(j) -= value[p] * x.row(inner[p]);
}

}  // namespace
#endif

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& B) const {
#ifdef FACEDRIVE_HAVE_CHOLMOD
    // CHOLMOD's solve shares workspace in its common object: one call, BLAS does the threading.
    return m_impl->solver.solve(B);
#else
    // The factor is read-only during a solve, so blocks of columns can go to threads.
    const auto& ldlt = m_impl->solver;
    Eigen::MatrixXd X(B.rows(), B.cols());
    const Eigen::Index blocks = (B.cols() + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(dynamic)
    for (Eigen::Index b = 0; b < blocks; ++b) {
        const Eigen::Index first = b * kBlock, width = std::min(kBlock, B.cols() - first);
        RowBlock x = RowBlock::Zero(B.rows(), kBlock);
        x.leftCols(width) = ldlt.permutationP() * B.middleCols(first, width);
        solveBlock(ldlt, x);
        X.middleCols(first, width) = ldlt.permutationPinv() * x.leftCols(width);
    }
    return X;
#endif
}

const char* SparseCholesky::backendName() {
#ifdef FACEDRIVE_HAVE_CHOLMOD
    return "cholmod-supernodal";
#else
    return "eigen-simplicial-ldlt";
#endif
}

}  // namespace fd
