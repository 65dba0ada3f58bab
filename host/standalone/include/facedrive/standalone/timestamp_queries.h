#pragma once
/// \file timestamp_queries.h
/// Device timestamps, written into command buffers and read back, with the device's clock
/// (facedrive/standalone/device_clock.h) to turn them into time: how the benchmarks, the
/// evaluator's read-back and the live window time work on the device.

#include <cstdint>

#include <facedrive/standalone/device_clock.h>
#include <facedrive/standalone/standalone_device.h>

namespace fd::standalone {

class TimestampQueries {
public:
    /// `count` timestamp queries on `device`'s queue; fails where its queue writes none.
    static Result<TimestampQueries> create(const StandaloneDevice& device, uint32_t count);

    TimestampQueries(TimestampQueries&& other) noexcept;
    TimestampQueries& operator=(TimestampQueries&&) = delete;
    TimestampQueries(const TimestampQueries&) = delete;
    ~TimestampQueries();

    /// Contract: records the reset of queries [first, first + count) into `cmd`.
    void reset(VkCommandBuffer cmd, uint32_t first, uint32_t count) const;
    /// Contract: records a timestamp into query `query` when the commands before it reach `stage`.
    void write(VkCommandBuffer cmd, VkPipelineStageFlagBits stage, uint32_t query) const;
    /// The ticks of queries [first, first + count) into `ticks`, waiting for them when
    /// `wait` (else they must be available: their submission has completed).
    Result<void> read(uint32_t first, uint32_t count, uint64_t* ticks, bool wait) const;

    /// The clock of the ticks: their length, and the host's time of one where calibrated.
    const DeviceClock& clock() const { return m_clock; }
    /// Device milliseconds between two timestamps read.
    double millisecondsBetween(uint64_t earlier, uint64_t later) const { return m_clock.millisecondsBetween(earlier, later); }

private:
    TimestampQueries(VkDevice device, VkQueryPool pool, DeviceClock clock) : m_device(device), m_pool(pool), m_clock(clock) {}
    VkDevice m_device = VK_NULL_HANDLE;
    VkQueryPool m_pool = VK_NULL_HANDLE;
    DeviceClock m_clock;
};

}  // namespace fd::standalone
