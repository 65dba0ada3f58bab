#pragma once
/// \file rbf_system.h
/// An interpolating RBF system over n centres, built and checked once by the precompute;
/// its per-frame solves are a SubsetSolver (facedrive/runtime/subset_solver.h).

#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>
#include <facedrive/runtime/rbf_kernels.h>
#include <facedrive/runtime/subset_solver.h>

namespace fd {

/// K_ij = kernel(D(i, j), c_j) for a distance matrix D and radii c; solve K C = S.
/// The global deformation (Euclidean D, paper eq. 10) and GRBF (geodesic D) are both this.
class RbfSystem {
public:
    /// Builds K and checks its LU factorisation; fails if K is singular or ill-conditioned
    /// beyond use (the solves factorise again, per set of present centres).
    static Result<RbfSystem> create(const Eigen::MatrixXd& distances, const Eigen::VectorXd& radii, RadialKernel kernel);

    /// Coefficients using only the centres whose values are not missing (NaN rows; the
    /// others get 0): SubsetSolver::solvePresent.
    Result<Eigen::MatrixX3d> solveSubset(const Eigen::MatrixX3d& values) const { return m_solver.solvePresent(values); }

    /// Reciprocal condition estimate of K (LAPACK-style rcond from the LU).
    double reciprocalCondition() const { return m_rcond; }

    const Eigen::VectorXd& radii() const { return m_radii; }
    RadialKernel kernel() const { return m_kernel; }
    const SubsetSolver& solver() const { return m_solver; }

private:
    RbfSystem() = default;
    SubsetSolver m_solver;
    Eigen::VectorXd m_radii;
    RadialKernel m_kernel = RadialKernel::Multiquadric;
    double m_rcond = 0.0;
};

}  // namespace fd
