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

/// The most datagrams acceptNewest() takes at once: a flood cannot hold the caller longer.
constexpr int kMaxBurst = 1024;

class LiveSession {
public:
    LiveSession(LiveCapture capture, FrameSolver solver) : m_capture(std::move(capture)), m_solver(std::move(solver)) { m_held.reserve(kMaxDatagramBytes); }

    /// One datagram. Applied: params() holds the frame to deform. Rejected: the chain
    /// refused this frame (lastRejection() says why); the last good pose stays.
    Outcome accept(const uint8_t* data, size_t size);

    /// The newest of the datagrams that wait together (a burst, a sender faster than the
    /// face): `first`, then what `next()` gives (an empty optional when nothing more
    /// waits), at most kMaxBurst. The frame with the highest number among them is applied
    /// as accept() applies it; the others are counted (stale, or late, duplicate and
    /// malformed as accept() counts them) and never applied, so that a frame is never
    /// older than what already waits. Allocates nothing per call.
    template <class Next>
    Outcome acceptNewest(std::span<const uint8_t> first, Next&& next) {
        ++m_counts.received;
        m_held.assign(first.begin(), first.end());
        bool heldIsFrame = decodeFrame(m_held.data(), m_held.size(), m_scratch).ok();
        int32_t heldNumber = m_scratch.number;
        for (int i = 1; i < kMaxBurst; ++i) {
            const std::optional<std::span<const uint8_t>> more = next();
            if (!more) break;
            ++m_counts.received;
            if (!decodeFrame(more->data(), more->size(), m_scratch).ok()) {
                ++m_counts.malformed;
                continue;
            }
            if (heldIsFrame && m_scratch.number <= heldNumber) {
                countSkipped(m_scratch.number);
                continue;
            }
            if (heldIsFrame) countSkipped(heldNumber);
            else ++m_counts.malformed;
            m_held.assign(more->begin(), more->end());
            heldIsFrame = true, heldNumber = m_scratch.number;
        }
        return apply(m_held.data(), m_held.size());
    }

    const FrameParams& params() const { return m_params; }
    const LiveCounts& counts() const { return m_counts; }
    /// The frame number of the last applied frame, as the sender numbered it.
    int32_t lastAppliedNumber() const { return m_lastApplied; }
    const std::string& lastRejection() const { return m_lastRejection; }
    long unknownLabels() const { return m_capture.unknownLabels(); }
    long heldSamples() const { return m_capture.heldSamples(); }
    LiveCleaningCounts cleaning() const { return m_capture.cleaning(); }

private:
    /// accept() of a datagram already counted as received.
    Outcome apply(const uint8_t* data, size_t size);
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
    std::vector<uint8_t> m_held;  // the newest datagram of a burst (reserved: a datagram's most)
    LiveFrame m_scratch;          // a burst's frames, decoded to compare their numbers
};

}  // namespace fd::live
