#pragma once
/// \file take_player.h
/// A take played in a renderer: the rig, the capture run once through the capture plan
/// (as `facedrive animate` runs it), and each shown frame solved on demand for the method
/// chosen. Solving a frame allocates nothing once the take is loaded.
#include <memory>
#include <string>
#include <vector>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/io/rig_loading.h>

#include "pose_source.h"

namespace fd::qt {

class TakePlayer final : public PoseSource {
public:
    /// Loads the rig (a baked rig, or a rig file whose precompute runs now) and plans the
    /// capture at `mocapPath` through it; `method` empty: the rig's default.
    static Result<std::unique_ptr<TakePlayer>> open(const std::string& rigPath, const std::string& mocapPath, const std::string& method);

    /// The method's solve for the take's frames (the blendshape prior's strength chosen as
    /// animate chooses it); allocates, so call it when the user switches, not per frame.
    Result<void> useMethod(const std::string& method) override;
    /// Frame `frame` solved (when it or the method changed). Frames in order are solved
    /// as animate solves the take; after a jump the solve starts afresh.
    Result<bool> pose(int frame, FrameParams& params) override;

    int frameCount() const override { return m_take.frames.frameCount(); }
    double rateHz() const override { return m_take.rateHz > 0 ? m_take.rateHz : 30.0; }
    const std::string& method() const override { return m_method; }

private:
    TakePlayer() = default;
    std::optional<CapturePlan> m_plan;
    PlannedTake m_take;
    std::optional<FrameSolver> m_solver;
    std::string m_method;
    int m_lastFrame = -2;   // the frame solved last: the next one is warm-started from it
    bool m_changed = true;  // the method changed since the last pose
};

}  // namespace fd::qt
