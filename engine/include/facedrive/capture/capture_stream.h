#pragma once
/// \file capture_stream.h
/// The per-frame part of the capture chain (docs/METHOD.md stage 1): rigid head
/// stabilisation against the neutral frame and retargeting, for frames that come one at
/// a time. captureToFeatures runs a whole capture through it; `facedrive live` runs
/// each frame as it arrives.

#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/capture/retarget.h>
#include <facedrive/core/result.h>
#include <facedrive/deform/rig_runtime.h>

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

private:
    CaptureStream(const RigRuntime& rig, Retargeter retargeter) : m_rig(&rig), m_retargeter(std::move(retargeter)) {}
    /// The frame's markers rigidly aligned to the reference (features only from there on).
    Result<Eigen::MatrixX3d> stabilise(const FrameMarkers& markers) const;
    const RigRuntime* m_rig;
    Retargeter m_retargeter;
    std::vector<int> m_stabilizers;
    FrameMarkers m_reference;        // what the stabilisers are aligned to
    bool m_toRestPose = false;       // the reference is the rig's rest pose
    bool m_retargets = true;
    Eigen::MatrixX3d m_neutral;      // the stabilised neutral features: where a missing one is parked
};

}  // namespace fd
