#pragma once
/// \file latency_samples.h
/// Latencies kept for their percentiles without allocating per sample: storage for a
/// fixed number is made up front; beyond it each new sample replaces a random kept one
/// (reservoir sampling), so that the percentiles stay those of the whole run.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fd::live {

class LatencySamples {
public:
    explicit LatencySamples(size_t capacity = size_t(1) << 18);

    void add(double milliseconds);

    /// The p-quantile (0..1) of the samples kept; 0 without any.
    double percentile(double p) const;
    /// Samples added so far (more than are kept after `capacity`).
    uint64_t count() const { return m_count; }

private:
    std::vector<float> m_kept;
    size_t m_capacity;
    uint64_t m_count = 0;
    uint64_t m_random = 0x9E3779B97F4A7C15ull;  // xorshift state: deterministic runs
};

}  // namespace fd::live
