#pragma once
/// \file rbf_system.h
/// An interpolating RBF system over n centres, factorised once (LU with partial
/// pivoting: multiquadric matrices are not positive definite), solved per frame.

#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include <facedrive/deform/rbf_kernels.h>
#include <facedrive/core/result.h>

namespace fd {

/// K_ij = kernel(D(i, j), c_j) for a distance matrix D and radii c; solve K C = S.
/// The global deformation (Euclidean D, paper eq. 10) and GRBF (geodesic D) are both this.
class RbfSystem {
public:
    /// Builds and factorises; fails if K is singular or ill-conditioned beyond use.
    static Result<RbfSystem> create(const Eigen::MatrixXd& distances, const Eigen::VectorXd& radii, RadialKernel kernel);

    /// n x 3 coefficients C with K C = S for n x 3 values S at the centres.
    Eigen::MatrixX3d solve(const Eigen::MatrixX3d& values) const;

    /// Coefficients using only the centres with present[i] true (the others get 0):
    /// the system restricted to them, factorised on first use and cached per subset.
    Result<Eigen::MatrixX3d> solveSubset(const Eigen::MatrixX3d& values, const std::vector<bool>& present) const;

    /// Reciprocal condition estimate of K (LAPACK-style rcond from the LU).
    double reciprocalCondition() const { return m_rcond; }

    const Eigen::VectorXd& radii() const { return m_radii; }
    RadialKernel kernel() const { return m_kernel; }

private:
    RbfSystem() = default;
    Eigen::MatrixXd m_matrix;
    Eigen::VectorXd m_radii;
    RadialKernel m_kernel = RadialKernel::Multiquadric;
    Eigen::PartialPivLU<Eigen::MatrixXd> m_lu;
    double m_rcond = 0.0;
    // Subset factorisations, keyed by the presence mask; shared so the system stays copyable.
    struct SubsetCache {
        std::mutex mutex;
        std::map<std::vector<bool>, Eigen::PartialPivLU<Eigen::MatrixXd>> lu;
    };
    std::shared_ptr<SubsetCache> m_cache = std::make_shared<SubsetCache>();
};

}  // namespace fd
