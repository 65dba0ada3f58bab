#pragma once
/// \file live_source.h
/// Markers arriving live over OSC/UDP (`facedrive stream`, a tracker): each frame drawn
/// shows the newest frame received, through the capture plan's live chain and solve (the
/// LiveSession `facedrive live` runs). Polled from the renderer's frame, without waiting;
/// a steady stream allocates nothing.
#include <memory>
#include <optional>
#include <string>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/io/rig_loading.h>
#include <facedrive/live/live_session.h>
#include <facedrive/live/udp_socket.h>

#include "pose_source.h"

namespace fd::qt {

class LiveSource final : public PoseSource {
public:
    /// Loads the rig and listens on `url` (udp://HOST:PORT); `method` empty: the rig's default.
    static Result<std::unique_ptr<LiveSource>> open(const std::string& rigPath, const std::string& url, const std::string& method);

    int frameCount() const override { return 0; }
    double rateHz() const override { return 60.0; }
    const std::string& method() const override { return m_method; }
    /// A new session for the method: the neutral face is taken again from the next complete frame.
    Result<void> useMethod(const std::string& method) override;
    /// Every datagram waiting, in order; the newest applied frame's pose.
    Result<bool> pose(int frame, FrameParams& params) override;
    const live::LiveCounts& counts() const { return m_session->counts(); }

private:
    LiveSource() = default;
    std::optional<CapturePlan> m_plan;  // the session's chain and solve were made from it
    std::optional<live::UdpReceiver> m_receiver;
    std::optional<live::LiveSession> m_session;
    std::string m_method;
};

}  // namespace fd::qt
