#pragma once
/// \file rbf_system.h
/// An interpolating RBF system over n centres, factorised once (LU with partial
/// pivoting: multiquadric matrices are not positive definite), solved per frame.

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include <facedrive/deform/rbf_kernels.h>
#include <facedrive/core/result.h>
#include <facedrive/numerics/subset_cache.h>

namespace fd {

/// K_ij = kernel(D(i, j), c_j) for a distance matrix D and radii c; solve K C = S.
/// The global deformation (Euclidean D, paper eq. 10) and GRBF (geodesic D) are both this.
class RbfSystem {
public:
    /// Builds and factorises; fails if K is singular or ill-conditioned beyond use.
    static Result<RbfSystem> create(const Eigen::MatrixXd& distances, const Eigen::VectorXd& radii, RadialKernel kernel);

    /// n x 3 coefficients C with K C = S for n x 3 values S at the centres.
    Eigen::MatrixX3d solve(const Eigen::MatrixX3d& values) const;

    /// Coefficients using only the centres whose values are not missing (NaN rows; the
    /// others get 0): the system restricted to them, factorised on first use and cached
    /// per subset (SubsetCache: bounded, least recently used dropped).
    Result<Eigen::MatrixX3d> solveSubset(const Eigen::MatrixX3d& values) const;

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
    // Shared so that the system stays copyable.
    std::shared_ptr<SubsetCache<Eigen::PartialPivLU<Eigen::MatrixXd>>> m_cache = std::make_shared<SubsetCache<Eigen::PartialPivLU<Eigen::MatrixXd>>>();
};

}  // namespace fd
