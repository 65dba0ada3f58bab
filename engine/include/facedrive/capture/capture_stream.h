#pragma once
/// \file capture_stream.h
/// The per-frame part of the capture chain (docs/METHOD.md stage 1): rigid head
/// stabilisation against the neutral frame and retargeting, for frames that come one at
/// a time. captureToFeatures runs a whole capture through it; `facedrive live` runs
/// each frame as it arrives.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/capture/retarget.h>
#include <facedrive/core/result.h>
#include <facedrive/numerics/rigid_alignment.h>
#include <facedrive/runtime/blendshape_solve.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd {

/// Markers of one frame, in the stream's columns: the rig's features in rig order, then
/// the stabilisation markers that are not features; rig units; a missing one a NaN row.
using FrameMarkers = Eigen::MatrixX3d;

class CaptureStream {
public:
    /// `neutral`: the neutral frame's markers. `stabilizers`: rows of the stabilisation
    /// markers (empty: no stabilisation). `neutralName` names the neutral frame in errors
    /// ("the neutral frame 0"). Fails on a feature missing in the neutral frame when
    /// retargeting (it trains on it), and as apply() does on the neutral frame itself.
    static Result<CaptureStream> create(const RigRuntime& rig, const FrameMarkers& neutral, const std::vector<int>& stabilizers,
                                        const RetargetOptions& retarget, const std::string& neutralName);

    /// Target feature positions (n x 3, rig units) of one frame; a feature missing in it is
    /// a NaN row. Fails when fewer than 3 stabilisation markers are present or they are
    /// degenerate.
    Result<Eigen::MatrixX3d> apply(const FrameMarkers& markers) const;

    /// What apply() reuses from frame to frame, and the head pose it found last.
    struct Scratch {
        Eigen::MatrixX3d aligned, from, to;
        std::vector<int> usable;
        Eigen::MatrixXd kernel;
        std::optional<RigidTransform> pose;  ///< the last frame's stabilisation
        bool heldPose = false;               ///< this frame had no pose of its own and kept `pose`
        // The pose's refinement by the face's own shapes.
        Eigen::MatrixX3d expressed;
        Eigen::VectorXd weights;
        BlendshapeScratch blend;
    };
    /// apply() into `target`: from the second frame on, it allocates nothing. A frame with
    /// fewer than 3 stabilisation markers, or degenerate ones, keeps the pose of the last
    /// frame that had one (`scratch.heldPose`); it fails only when there is none yet.
    Result<void> apply(const FrameMarkers& markers, Eigen::MatrixX3d& target, Scratch& scratch) const;

private:
    /// The rigid alignment of the stabilisers to `reference` (no stabilisers: as it is).
    struct Stabilizer {
        std::vector<int> rows;    // of the stabilisation markers
        FrameMarkers reference;   // what they are aligned to
        bool toRestPose = false;  // the reference is the rig's rest pose
        /// With the rig's rest pose as the reference, the face's own shapes (or none): the
        /// stabilisers are aligned to where they put them with this frame's expression, not
        /// to their rest, so that their own motion with the face moves no pose.
        const BlendshapeBasis* basis = nullptr;
        const Eigen::MatrixX3d* rest = nullptr;
        /// The frame's features, aligned, into scratch.aligned; fails on fewer than 3 usable
        /// or degenerate markers.
        Result<void> apply(const FrameMarkers& markers, int featureCount, Scratch& scratch) const;
        /// The pose in scratch refined by the basis: kPoseRefinements alternations.
        Result<void> refine(const FrameMarkers& markers, int featureCount, Scratch& scratch) const;
    };
    static constexpr int kPoseRefinements = 6;
    CaptureStream(const RigRuntime& rig, Stabilizer stabilizer, Retargeter retargeter, Eigen::MatrixX3d neutral)
        : m_rig(&rig), m_stabilizer(std::move(stabilizer)), m_retargeter(std::move(retargeter)), m_neutral(std::move(neutral)) {}
    const RigRuntime* m_rig;
    Stabilizer m_stabilizer;
    Retargeter m_retargeter;
    Eigen::MatrixX3d m_neutral;  // the stabilised neutral features: where a missing one is parked
};

}  // namespace fd
