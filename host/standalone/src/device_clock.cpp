#include <facedrive/standalone/device_clock.h>

#include <facedrive/standalone/extension_functions.h>

#include <facedrive/vulkan/vulkan_result.h>

#include <algorithm>
#include <vector>

namespace fd::standalone {

std::optional<DeviceClock> DeviceClock::of(const StandaloneDevice& device) {
    const vk::DeviceContext ctx = device.context();
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice, &count, families.data());
    const uint32_t bits = ctx.queueFamily < count ? families[ctx.queueFamily].timestampValidBits : 0;
    if (bits == 0) return std::nullopt;
    DeviceClock clock;
    clock.m_device = ctx.device;
    clock.m_mask = bits >= 64 ? ~0ull : (1ull << bits) - 1;
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(ctx.physicalDevice, &properties);
    clock.m_nsPerTick = properties.limits.timestampPeriod;
    if (!device.calibratedTimestamps()) return clock;
    auto domainsOf = instanceFunction<PFN_vkGetPhysicalDeviceCalibrateableTimeDomainsEXT>(ctx.instance, "vkGetPhysicalDeviceCalibrateableTimeDomainsEXT");
    auto read = deviceFunction<PFN_vkGetCalibratedTimestampsEXT>(ctx.device, "vkGetCalibratedTimestampsEXT");
    if (!domainsOf || !read) return clock;
    domainsOf(ctx.physicalDevice, &count, nullptr);
    std::vector<VkTimeDomainEXT> domains(count);
    domainsOf(ctx.physicalDevice, &count, domains.data());
    auto has = [&](VkTimeDomainEXT d) { return std::find(domains.begin(), domains.end(), d) != domains.end(); };
    if (has(VK_TIME_DOMAIN_DEVICE_EXT) && has(VK_TIME_DOMAIN_CLOCK_MONOTONIC_EXT)) clock.m_calibrated = read;
    return clock;
}

double DeviceClock::millisecondsBetween(uint64_t earlier, uint64_t later) const { return static_cast<double>((later - earlier) & m_mask) * m_nsPerTick * 1e-6; }

Result<std::chrono::steady_clock::time_point> DeviceClock::toHost(uint64_t ticks) const {
    if (!m_calibrated) return makeError(ErrorCode::Unsupported, "this device's timestamps cannot be put on the host's clock");
    VkCalibratedTimestampInfoEXT domains[2] = {{VK_STRUCTURE_TYPE_CALIBRATED_TIMESTAMP_INFO_EXT}, {VK_STRUCTURE_TYPE_CALIBRATED_TIMESTAMP_INFO_EXT}};
    domains[0].timeDomain = VK_TIME_DOMAIN_DEVICE_EXT;
    domains[1].timeDomain = VK_TIME_DOMAIN_CLOCK_MONOTONIC_EXT;
    uint64_t now[2] = {0, 0}, deviation = 0;
    if (VkResult r = m_calibrated(m_device, 2, domains, now, &deviation); r != VK_SUCCESS) return vk::vulkanError("vkGetCalibratedTimestampsEXT", r);
    const auto ago = std::chrono::nanoseconds(static_cast<int64_t>(static_cast<double>((now[0] - ticks) & m_mask) * m_nsPerTick));
    return std::chrono::steady_clock::time_point(std::chrono::nanoseconds(static_cast<int64_t>(now[1]))) - ago;
}

}  // namespace fd::standalone
