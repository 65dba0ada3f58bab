#include <facedrive/standalone/timestamp_queries.h>

#include <volk.h>

#include <utility>

#include <facedrive/vulkan/vulkan_result.h>

namespace fd::standalone {

Result<TimestampQueries> TimestampQueries::create(const StandaloneDevice& device, uint32_t count) {
    auto clock = DeviceClock::of(device);
    if (!clock) return makeError(ErrorCode::Unsupported, device.deviceName() + ": its queue writes no timestamps");
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = count;
    VkQueryPool pool = VK_NULL_HANDLE;
    if (VkResult r = vkCreateQueryPool(device.device(), &info, nullptr, &pool); r != VK_SUCCESS) return vk::vulkanError("vkCreateQueryPool", r);
    return TimestampQueries(device.device(), pool, *clock);
}

TimestampQueries::TimestampQueries(TimestampQueries&& other) noexcept
    : m_device(other.m_device), m_pool(std::exchange(other.m_pool, VK_NULL_HANDLE)), m_clock(other.m_clock) {}

TimestampQueries::~TimestampQueries() {
    if (m_pool) vkDestroyQueryPool(m_device, m_pool, nullptr);
}

void TimestampQueries::reset(VkCommandBuffer cmd, uint32_t first, uint32_t count) const { vkCmdResetQueryPool(cmd, m_pool, first, count); }

void TimestampQueries::write(VkCommandBuffer cmd, VkPipelineStageFlagBits stage, uint32_t query) const { vkCmdWriteTimestamp(cmd, stage, m_pool, query); }

Result<void> TimestampQueries::read(uint32_t first, uint32_t count, uint64_t* ticks, bool wait) const {
    const VkQueryResultFlags flags = VK_QUERY_RESULT_64_BIT | (wait ? VK_QUERY_RESULT_WAIT_BIT : 0);
    if (VkResult r = vkGetQueryPoolResults(m_device, m_pool, first, count, count * sizeof(uint64_t), ticks, sizeof(uint64_t), flags); r != VK_SUCCESS)
        return vk::vulkanError("vkGetQueryPoolResults", r);
    return {};
}

}  // namespace fd::standalone
