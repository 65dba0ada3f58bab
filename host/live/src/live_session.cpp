#include <facedrive/live/live_session.h>

namespace fd::live {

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
    if (m_anyApplied && m_frame.number < m_lastApplied) {
        ++m_counts.dropped;
        return Outcome::Late;
    }
    if (m_anyApplied && m_frame.number == m_lastApplied) {
        ++m_counts.duplicated;
        return Outcome::Duplicate;
    }
    auto target = m_capture.apply(m_frame, m_target);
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
    m_lastApplied = m_frame.number;
    return Outcome::Applied;
}

void LiveSession::countSkipped(int32_t number) {
    if (m_anyApplied && number < m_lastApplied) ++m_counts.dropped;
    else if (m_anyApplied && number == m_lastApplied) ++m_counts.duplicated;
    else ++m_counts.stale;
}

}  // namespace fd::live
