#include <facedrive/live/live_session.h>

namespace fd::live {

LiveSession::LiveSession(LiveCapture capture, FrameSolver solver, int maxBacklog)
    : m_capture(std::move(capture)), m_solver(std::move(solver)), m_inbox(static_cast<size_t>(std::max(1, maxBacklog))) {
    for (auto& d : m_inbox) d.reserve(kMaxDatagramBytes);
}

void LiveSession::take(std::span<const uint8_t> datagram) {
    ++m_counts.received;
    if (!m_behind && m_inboxCount < maxBacklog()) {
        m_inbox[m_inboxCount++].assign(datagram.begin(), datagram.end());
        return;
    }
    if (!m_behind) {  // fallen behind: of what waits, the newest frame alone is kept, in slot 0
        m_behind = true;
        m_newestIsFrame = false;
        int newest = -1;
        for (int i = 0; i < m_inboxCount; ++i) {
            if (!decodeFrame(m_inbox[i].data(), m_inbox[i].size(), m_scratch).ok()) {
                ++m_counts.malformed;
                continue;
            }
            if (newest >= 0 && m_scratch.number <= m_newest) {
                countSkipped(m_scratch.number);
                continue;
            }
            if (newest >= 0) countSkipped(m_newest);
            newest = i, m_newest = m_scratch.number, m_newestIsFrame = true;
        }
        if (newest >= 0) std::swap(m_inbox[0], m_inbox[newest]);
        m_inboxCount = newest >= 0 ? 1 : 0;
    }
    keepIfNewest(datagram);
}

void LiveSession::keepIfNewest(std::span<const uint8_t> datagram) {
    if (!decodeFrame(datagram.data(), datagram.size(), m_scratch).ok()) {
        ++m_counts.malformed;
        return;
    }
    if (m_newestIsFrame && m_scratch.number <= m_newest) {
        countSkipped(m_scratch.number);
        return;
    }
    if (m_newestIsFrame) countSkipped(m_newest);
    m_newest = m_scratch.number, m_newestIsFrame = true;
    m_inbox[0].assign(datagram.begin(), datagram.end());
    m_inboxCount = 1;
}

Outcome LiveSession::accept(const uint8_t* data, size_t size) {
    ++m_counts.received;
    return apply(data, size);
}

Outcome LiveSession::apply(const uint8_t* data, size_t size) {
    if (!decodeFrame(data, size, m_frame)) {
        ++m_counts.malformed;
        return Outcome::Malformed;
    }
    m_counts.skippedMessages += m_frame.skippedMessages;
    return applyFrame(m_frame);
}

Outcome LiveSession::applyFrame(const MarkerFrame& frame) {
    if (m_anyApplied && frame.number < m_lastApplied) {
        ++m_counts.dropped;
        return Outcome::Late;
    }
    if (m_anyApplied && frame.number == m_lastApplied) {
        ++m_counts.duplicated;
        return Outcome::Duplicate;
    }
    auto target = m_capture.apply(frame, m_target);
    if (target && !*target) {
        ++m_counts.waiting;
        return Outcome::WaitingForNeutral;
    }
    Result<void> prepared = target ? m_solver.solve(m_target, m_params) : Result<void>(target.error());
    if (!prepared) {
        ++m_counts.rejected;  // this frame only
        m_lastRejection = prepared.error().message;
        return Outcome::Rejected;
    }
    ++m_counts.applied;
    m_anyApplied = true;
    m_lastApplied = frame.number;
    return Outcome::Applied;
}

void LiveSession::countSkipped(int32_t number) {
    if (m_anyApplied && number < m_lastApplied) ++m_counts.dropped;
    else if (m_anyApplied && number == m_lastApplied) ++m_counts.duplicated;
    else ++m_counts.stale;
}

}  // namespace fd::live
