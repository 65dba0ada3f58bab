#pragma once
/// \file live_session.h
/// What `facedrive live` does with each datagram before deforming: decode it (facedrive's
/// OSC frames), drop late and duplicate frames, turn the markers into target features
/// (the capture plan's LiveCapture) and solve the frame (its FrameSolver), counting every
/// outcome. Its buffers are reused: a steady stream allocates nothing per frame.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <facedrive/capture/live_capture.h>
#include <facedrive/live/osc_frames.h>
#include <facedrive/live/udp_socket.h>
#include <facedrive/runtime/frame_solver.h>

namespace fd::live {

/// What became of one datagram.
enum class Outcome { Applied, Malformed, Late, Duplicate, WaitingForNeutral, Rejected };

struct LiveCounts {
    long received = 0, applied = 0, dropped = 0, duplicated = 0, malformed = 0, skippedMessages = 0, waiting = 0, rejected = 0;
    long stale = 0;  ///< frames that arrived in a burst behind a newer one: never applied
};

/// The most datagrams receive() takes at once: a flood cannot hold the caller longer.
constexpr int kMaxBurst = 1024;

class LiveSession {
public:
    /// `maxBacklog`: the most datagrams waiting at once that are all applied (see receive()).
    LiveSession(LiveCapture capture, FrameSolver solver, int maxBacklog = 8);

    /// One datagram. Applied: params() holds the frame to deform. Rejected: the chain
    /// refused this frame (lastRejection() says why); the last good pose stays.
    Outcome accept(const uint8_t* data, size_t size);

    /// Reads `first` and the datagrams already waiting behind it (what `more()` gives, an
    /// empty optional when nothing more waits; at most kMaxBurst) into the inbox. While no
    /// more than maxBacklog() wait, all are kept, to be applied in order; beyond that live
    /// has fallen behind, and only the frame with the highest number among them is kept:
    /// the others are counted (stale, or late, duplicate and malformed as accept() counts
    /// them) and never applied. Allocates nothing per call.
    template <class More>
    void receive(std::span<const uint8_t> first, More&& more) {
        m_inboxCount = m_inboxNext = 0;
        m_behind = false;
        take(first);
        for (int i = 1; i < kMaxBurst; ++i) {
            const std::optional<std::span<const uint8_t>> next = more();
            if (!next) break;
            take(*next);
        }
    }
    /// A frame already decoded (a video's lifted landmarks): as accept() after decoding.
    Outcome acceptFrame(const MarkerFrame& frame) {
        ++m_counts.received;
        return applyFrame(frame);
    }
    /// The inbox's next datagram through accept(); nothing when the inbox is empty.
    std::optional<Outcome> acceptNext() {
        if (m_inboxNext >= m_inboxCount) return std::nullopt;
        const std::vector<uint8_t>& d = m_inbox[m_inboxNext++];
        return apply(d.data(), d.size());
    }
    int maxBacklog() const { return static_cast<int>(m_inbox.size()); }

    const FrameParams& params() const { return m_params; }
    const LiveCounts& counts() const { return m_counts; }
    /// The frame number of the last applied frame, as the sender numbered it.
    int32_t lastAppliedNumber() const { return m_lastApplied; }
    const std::string& lastRejection() const { return m_lastRejection; }
    long unknownLabels() const { return m_capture.unknownLabels(); }
    long heldSamples() const { return m_capture.heldSamples(); }
    long heldPoseFrames() const { return m_capture.heldPoseFrames(); }
    LiveCleaningCounts cleaning() const { return m_capture.cleaning(); }

private:
    /// accept() of a datagram already counted as received.
    Outcome apply(const uint8_t* data, size_t size);
    /// A decoded frame, counted as received: late, duplicate, waiting, rejected or applied.
    Outcome applyFrame(const MarkerFrame& frame);
    /// One datagram of receive()'s, counted as received.
    void take(std::span<const uint8_t> datagram);
    /// Behind: `datagram` kept in slot 0 if it is a frame newer than the one there.
    void keepIfNewest(std::span<const uint8_t> datagram);
    /// A frame numbered `number` that a newer one superseded.
    void countSkipped(int32_t number);

    LiveCapture m_capture;
    FrameSolver m_solver;
    LiveFrame m_frame;
    Eigen::MatrixX3d m_target;
    FrameParams m_params;
    bool m_anyApplied = false;
    int32_t m_lastApplied = 0;
    LiveCounts m_counts;
    std::string m_lastRejection;
    std::vector<std::vector<uint8_t>> m_inbox;  // maxBacklog datagrams, each reserved for a datagram's most
    int m_inboxCount = 0, m_inboxNext = 0;
    bool m_behind = false;  // more waited than maxBacklog: the inbox holds the newest frame alone
    int32_t m_newest = 0;   // behind: that frame's number
    bool m_newestIsFrame = false;
    LiveFrame m_scratch;  // waiting frames, decoded to compare their numbers
};

}  // namespace fd::live
