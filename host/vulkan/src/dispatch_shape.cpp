#include <facedrive/vulkan/dispatch_shape.h>

#include <algorithm>

namespace fd::vk {

DispatchShape chooseDispatchShape(VkPhysicalDeviceType type, uint32_t subgroupSize, uint32_t maxWorkgroupSize) {
    const uint32_t subgroup = subgroupSize ? subgroupSize : 32u;
    DispatchShape shape;
    if (type == VK_PHYSICAL_DEVICE_TYPE_CPU) {
        shape.verticesPerInvocation = 8;
        shape.workgroupSize = std::max(64u, subgroup);
    } else {
        shape.verticesPerInvocation = 1;
        shape.workgroupSize = std::clamp(2u * subgroup, 64u, 256u);
    }
    const uint32_t limit = std::max(1u, maxWorkgroupSize);
    if (shape.workgroupSize > limit) shape.workgroupSize = limit >= subgroup ? limit / subgroup * subgroup : limit;
    return shape;
}

}  // namespace fd::vk
