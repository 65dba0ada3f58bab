#pragma once
/// \file frame_solver.h
/// The per-frame solve of a take: target feature positions in, the evaluators' FrameParams
/// out, frame after frame, on buffers it keeps.

#include <Eigen/Core>

#include <facedrive/core/result.h>
#include <facedrive/runtime/frame_params.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd {

/// prepareFrame for the frames of one take, in order. It reuses its buffers: once a set
/// of present features has been seen, a frame allocates nothing. The blendshape methods'
/// temporal term and warm start read the previous frame's weights.
class FrameSolver {
public:
    /// `rig` must outlive the solver.
    FrameSolver(const RigRuntime& rig, FrameSolveOptions options) : m_rig(&rig), m_options(options) {}

    /// One frame's parameters into `frame` (its vectors keep their capacity); the errors
    /// are prepareFrame's.
    Result<void> solve(const Eigen::MatrixX3d& featurePositions, FrameParams& frame) {
        return prepareFrame(*m_rig, featurePositions, m_options, frame, m_scratch);
    }

    /// Forgets the previous frame (a cut in the take).
    void reset() { m_scratch.previousWeights.resize(0); }

    const FrameSolveOptions& options() const { return m_options; }
    /// The blendshape solver's iterations in the last frame (active-set steps or sweeps).
    int lastIterations() const { return m_scratch.blend.iterations; }
    const RigRuntime& rig() const { return *m_rig; }

private:
    const RigRuntime* m_rig;
    FrameSolveOptions m_options;
    FrameScratch m_scratch;
};

}  // namespace fd
