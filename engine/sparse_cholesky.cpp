#include "engine/sparse_cholesky.h"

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
    if (impl->solver.info() != Eigen::Success)
        return makeError(ErrorCode::Singular, "sparse Cholesky factorisation failed: matrix is not positive definite");
    return SparseCholesky(std::move(impl));
}

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& B) const { return m_impl->solver.solve(B); }

const char* SparseCholesky::backendName() {
#ifdef FACEDRIVE_HAVE_CHOLMOD
    return "cholmod-supernodal";
#else
    return "eigen-simplicial-ldlt";
#endif
}

}  // namespace fd
