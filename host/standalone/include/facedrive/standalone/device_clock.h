#pragma once
/// \file device_clock.h
/// A device's timestamps, read on the host's steady clock where the device can calibrate
/// them against it (VK_EXT_calibrated_timestamps with CLOCK_MONOTONIC, std::chrono's
/// steady_clock on Linux): how the live path times "the vertices written".

#include <chrono>
#include <cstdint>
#include <optional>

#include <facedrive/standalone/standalone_device.h>

namespace fd::standalone {

class DeviceClock {
public:
    /// The clock of `device`'s queue; nothing when the queue writes no timestamps.
    static std::optional<DeviceClock> of(const StandaloneDevice& device);

    /// Both clocks can be read together: toHost() works.
    bool calibrated() const { return m_calibrated != nullptr; }
    /// Device milliseconds between two timestamps of the queue.
    double millisecondsBetween(uint64_t earlier, uint64_t later) const;
    /// The host time of a timestamp the device wrote (a moment ago: the two clocks are
    /// read together now and the difference taken). Only where calibrated().
    Result<std::chrono::steady_clock::time_point> toHost(uint64_t ticks) const;

private:
    DeviceClock() = default;
    VkDevice m_device = VK_NULL_HANDLE;
    double m_nsPerTick = 0;
    uint64_t m_mask = 0;  // the queue's valid timestamp bits
    PFN_vkGetCalibratedTimestampsEXT m_calibrated = nullptr;
};

}  // namespace fd::standalone
