#pragma once
/// \file live_session.h
/// What `facedrive live` does with each datagram before deforming: decode it (facedrive's
/// OSC frames), drop late and duplicate frames, turn the markers into target features
/// (the capture plan's LiveCapture) and solve the frame (its FrameSolver), counting every
/// outcome. Its buffers are reused: a steady stream allocates nothing per frame.

#include <cstdint>
#include <string>

#include <facedrive/capture/live_capture.h>
#include <facedrive/live/osc_frames.h>
#include <facedrive/runtime/frame_solver.h>

namespace fd::live {

/// What became of one datagram.
enum class Outcome { Applied, Malformed, Late, Duplicate, WaitingForNeutral, Rejected };

struct LiveCounts {
    long received = 0, applied = 0, dropped = 0, duplicated = 0, malformed = 0, skippedMessages = 0, waiting = 0, rejected = 0;
};

class LiveSession {
public:
    LiveSession(LiveCapture capture, FrameSolver solver) : m_capture(std::move(capture)), m_solver(std::move(solver)) {}

    /// One datagram. Applied: params() holds the frame to deform. Rejected: the chain
    /// refused this frame (lastRejection() says why); the last good pose stays.
    Outcome accept(const uint8_t* data, size_t size);

    const FrameParams& params() const { return m_params; }
    const LiveCounts& counts() const { return m_counts; }
    /// The frame number of the last applied frame, as the sender numbered it.
    int32_t lastAppliedNumber() const { return m_lastApplied; }
    const std::string& lastRejection() const { return m_lastRejection; }
    long unknownLabels() const { return m_capture.unknownLabels(); }
    long heldSamples() const { return m_capture.heldSamples(); }
    LiveCleaningCounts cleaning() const { return m_capture.cleaning(); }

private:
    LiveCapture m_capture;
    FrameSolver m_solver;
    LiveFrame m_frame;
    Eigen::MatrixX3d m_target;
    FrameParams m_params;
    bool m_anyApplied = false;
    int32_t m_lastApplied = 0;
    LiveCounts m_counts;
    std::string m_lastRejection;
};

}  // namespace fd::live
