#pragma once
/// \file frame_params.h
/// The per-frame input of the evaluators: target feature displacements and solved
/// RBF coefficients. CPU and GPU evaluators read the same FrameParams.

#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>
#include <facedrive/runtime/blendshape_solve.h>
#include <facedrive/runtime/deformation_method.h>
#include <facedrive/runtime/rig_runtime.h>
#include <facedrive/runtime/subset_solver.h>

namespace fd {

/// One frame, n features, all float and row-major (n x 3).
struct FrameParams {
    DeformationMethod method = DeformationMethod::Hybrid;
    float alpha = 0.5f;                  ///< blend of eq. 11 (used by hybrid)
    std::vector<float> featurePosition;  ///< n x 3, m_i + s_i (PBW's d_ip is measured to these)
    std::vector<float> displacement;     ///< n x 3, s_i (0 where missing; biharmonic: its completion)
    std::vector<float> present;          ///< n, 1 or 0, from the NaN rows: for the evaluators' loops
    std::vector<float> globalCoeff;      ///< n x 3, c of Psi c = s (rbf, hybrid)
    std::vector<float> grbfCoeff;        ///< n x 3, GRBF coefficients (grbf)
    /// K blendshape weights in [0, 1] (blendshapes, blendshapes-only; empty otherwise).
    /// blendshapes: `displacement` then holds what the shapes leave at the features (the
    /// residual, missing ones completed), interpolated biharmonically on top of the blend.
    std::vector<float> weights;
};

/// How a frame is solved: the method, hybrid's blend, the blendshape weights' regularisers.
struct FrameSolveOptions {
    DeformationMethod method = kDefaultMethod;
    double alpha = 0.5;  ///< hybrid's blend: 1 = pure PBW, 0 = pure RBF
    BlendshapeSolveOptions blendshapes;
};

/// Turns target-space feature positions (n x 3, in the rig's units) into FrameParams:
/// s_i = position - m_i and the RBF solves the method needs. A NaN row is a feature
/// missing this frame (facedrive/core/missing_samples.h): it gets zero displacement (the
/// biharmonic method: its completion), is left out of the RBF solves (factorisations
/// cached per missing set) and out of PBW. An infinite coordinate is an error.
Result<FrameParams> prepareFrame(const RigRuntime& rig, const Eigen::MatrixX3d& featurePositions, DeformationMethod method, double alpha);

/// Buffers prepareFrame reuses from frame to frame (a live loop's): with them and the
/// same FrameParams, a frame whose set of present features has been seen before
/// allocates nothing. They also carry the previous frame's blendshape weights, for the
/// temporal term and the warm start (a take solved in order: FrameSolver).
struct FrameScratch {
    Eigen::MatrixX3d s, known, solved;
    SubsetSolver::Scratch solve;
    BlendshapeScratch blend;
    Eigen::VectorXd weights, previousWeights;  // previousWeights empty: no previous frame
    Eigen::VectorXd fitted;                    // 3n: the features' motion the weights make
};

/// prepareFrame into `frame` (its vectors keep their capacity), with `scratch`; the
/// blendshape methods solve their weights with `options.blendshapes`.
Result<void> prepareFrame(const RigRuntime& rig, const Eigen::MatrixX3d& featurePositions, const FrameSolveOptions& options, FrameParams& frame,
                          FrameScratch& scratch);
/// The same with the default blendshape options.
Result<void> prepareFrame(const RigRuntime& rig, const Eigen::MatrixX3d& featurePositions, DeformationMethod method, double alpha, FrameParams& frame,
                          FrameScratch& scratch);

/// One face's input to prepareFrames.
struct FrameRequest {
    const RigRuntime* rig = nullptr;
    const Eigen::MatrixX3d* featurePositions = nullptr;
    DeformationMethod method = DeformationMethod::Hybrid;
    double alpha = 0.5;
};

/// prepareFrame of many faces at once, the faces shared out over the threads (faces may
/// share a rig: its caches are thread-safe). `frames` gets one entry per request; the
/// first failure is returned, naming the face's index.
Result<void> prepareFrames(const std::vector<FrameRequest>& requests, std::vector<FrameParams>& frames);

}  // namespace fd
