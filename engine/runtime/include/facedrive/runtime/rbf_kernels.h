#pragma once
/// \file rbf_kernels.h
/// Radial kernels of the paper and the per-centre radius rule (docs/METHOD.md stages 1, 2b).

#include <cmath>

#include <Eigen/Core>

namespace fd {

/// Multiquadric psi(r) = sqrt(r^2 + c^2) (paper eq. 10, global deformation).
inline double multiquadric(double r, double c) { return std::sqrt(r * r + c * c); }

/// Inverse multiquadric phi(r) = 1 / sqrt(r^2 + c^2) (paper eq. 1, retargeting).
inline double inverseMultiquadric(double r, double c) { return 1.0 / std::sqrt(r * r + c * c); }

/// Kernel choice where docs/METHOD.md leaves it open (GRBF).
enum class RadialKernel { Multiquadric, InverseMultiquadric };

inline double evaluateKernel(RadialKernel kernel, double r, double c) {
    return kernel == RadialKernel::Multiquadric ? multiquadric(r, c) : inverseMultiquadric(r, c);
}

/// Per-centre radius c_j = min_{i != j} D(i, j) over an n x n distance matrix (our
/// reading of the paper's r_j). Requires n >= 2.
Eigen::VectorXd nearestNeighborRadii(const Eigen::MatrixXd& distances);

/// n x n Euclidean distances between the rows of an n x 3 matrix.
Eigen::MatrixXd pairwiseDistances(const Eigen::MatrixX3d& points);

}  // namespace fd
