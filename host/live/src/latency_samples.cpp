#include <facedrive/live/latency_samples.h>

#include <algorithm>

namespace fd::live {

LatencySamples::LatencySamples(size_t capacity) : m_capacity(std::max<size_t>(1, capacity)) { m_kept.reserve(m_capacity); }

void LatencySamples::add(double milliseconds) {
    ++m_count;
    if (m_kept.size() < m_capacity) {
        m_kept.push_back(static_cast<float>(milliseconds));
        return;
    }
    m_random ^= m_random << 13, m_random ^= m_random >> 7, m_random ^= m_random << 17;
    const uint64_t slot = m_random % m_count;  // keep the new sample with probability capacity / count
    if (slot < m_capacity) m_kept[slot] = static_cast<float>(milliseconds);
}

double LatencySamples::percentile(double p) const {
    if (m_kept.empty()) return 0;
    std::vector<float> sorted = m_kept;
    std::sort(sorted.begin(), sorted.end());
    return sorted[std::min(sorted.size() - 1, static_cast<size_t>(p * static_cast<double>(sorted.size())))];
}

}  // namespace fd::live
