#pragma once
/// \file blendshape_solve.h
/// One frame's blendshape weights from the features present in it (docs/BLENDSHAPES.md):
///   minimise  1/2 |D_p w - s_p|^2 + 1/2 l2 |w|^2 + l1 sum w + 1/2 t |w - w_prev|^2
///             + 1/2 m sum_pairs (w_L - w_R)^2     subject to 0 <= w <= 1,
/// D_p the present features' rows of the basis, s_p their displacements. The strengths
/// are fractions of the basis's scale (the mean of D^T D's diagonal), so they hold in any
/// units and for any number of features. A bounded convex quadratic program: solved by a
/// primal active-set method (exact, a Cholesky of the free shapes per step, warm-started
/// from the previous frame's set) or projected Gauss-Seidel (docs/BLENDSHAPES.md measures
/// both).

#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>
#include <facedrive/runtime/blendshape_basis.h>

namespace fd {

struct BlendshapeSolveOptions {
    enum class Solver { ActiveSet, ProjectedGaussSeidel };
    double l2 = 0.01;       ///< ridge: keeps correlated shapes from trading off
    double l1 = 0.002;      ///< sparsity: shapes the markers do not call for stay at 0
    double temporal = 0.0;  ///< towards the previous frame's weights (a take solved in order)
    double symmetry = 0.0;  ///< _L/_R pairs towards each other
    Solver solver = Solver::ActiveSet;
    /// The prior's strength: the solved weights are scaled by it before the residual is
    /// taken (blendshapes), so 1 is the shapes as solved and 0 the biharmonic interpolant
    /// alone. A take's capture plan chooses it by cross-validation (CapturePlanOptions).
    double strength = 1.0;
    int maxIterations = 200;  ///< active-set steps, or Gauss-Seidel sweeps
};

/// What a solve reuses: sized on the first frame, then nothing is allocated.
struct BlendshapeScratch {
    Eigen::MatrixXd hessian, factor;
    Eigen::VectorXd gradient, rhs, target;
    Eigen::VectorXd motion;  // 3n: the present features' displacements, 0 for missing ones
    std::vector<int> freeShapes;
    std::vector<signed char> bound;  // per shape: -1 held at 0, +1 held at 1, 0 free
    int iterations = 0;              ///< of the last solve
};

/// Fills `weights` (K) for displacements `s` (n x 3, NaN rows missing). `previous` (K, or
/// empty) anchors the temporal term and warm-starts the solve. Fails on options out of
/// range (negative strengths); a frame with no feature present gets the weights that
/// minimise the regularisers alone (the previous ones, or zero).
Result<void> solveBlendshapeWeights(const BlendshapeBasis& basis, const Eigen::MatrixX3d& s, const BlendshapeSolveOptions& options,
                                    const Eigen::VectorXd& previous, Eigen::VectorXd& weights, BlendshapeScratch& scratch);

}  // namespace fd
