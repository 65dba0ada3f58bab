#include "gpu_buffer.h"

#include <string>

namespace fd::vk {
namespace {

int findMemoryType(const VkPhysicalDeviceMemoryProperties& props, uint32_t typeBits, VkMemoryPropertyFlags flags) {
    for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (props.memoryTypes[i].propertyFlags & flags) == flags) return static_cast<int>(i);
    return -1;
}

}  // namespace

Result<GpuBuffer> createBuffer(const Functions& vk, const DeviceContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags required,
                               VkMemoryPropertyFlags preferred) {
    GpuBuffer b;
    b.size = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage | (ctx.bufferDeviceAddress ? VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT : 0);
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    if (VkResult r = vk.vkCreateBuffer(ctx.device, &info, ctx.allocator, &b.buffer); r != VK_SUCCESS) return vulkanError("vkCreateBuffer", r);
    VkMemoryRequirements req;
    vk.vkGetBufferMemoryRequirements(ctx.device, b.buffer, &req);
    VkPhysicalDeviceMemoryProperties props;
    vk.vkGetPhysicalDeviceMemoryProperties(ctx.physicalDevice, &props);
    int type = findMemoryType(props, req.memoryTypeBits, required | preferred);
    if (type < 0) type = findMemoryType(props, req.memoryTypeBits, required);
    if (type < 0) {
        destroyBuffer(vk, ctx, b);
        return makeError(ErrorCode::Device, "no Vulkan memory type with the required properties");
    }
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = static_cast<uint32_t>(type);
    VkMemoryAllocateFlagsInfo flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
    flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
    if (ctx.bufferDeviceAddress) alloc.pNext = &flags;
    if (VkResult r = vk.vkAllocateMemory(ctx.device, &alloc, ctx.allocator, &b.memory); r != VK_SUCCESS) {
        destroyBuffer(vk, ctx, b);
        return vulkanError("vkAllocateMemory of " + std::to_string(req.size) + " bytes", r);
    }
    if (VkResult r = vk.vkBindBufferMemory(ctx.device, b.buffer, b.memory, 0); r != VK_SUCCESS) {
        destroyBuffer(vk, ctx, b);
        return vulkanError("vkBindBufferMemory", r);
    }
    if (ctx.bufferDeviceAddress && vk.vkGetBufferDeviceAddress) {
        VkBufferDeviceAddressInfo addressInfo{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
        addressInfo.buffer = b.buffer;
        b.address = vk.vkGetBufferDeviceAddress(ctx.device, &addressInfo);
    }
    if (props.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
        if (VkResult r = vk.vkMapMemory(ctx.device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped); r != VK_SUCCESS) {
            destroyBuffer(vk, ctx, b);
            return vulkanError("vkMapMemory", r);
        }
    }
    return b;
}

void destroyBuffer(const Functions& vk, const DeviceContext& ctx, GpuBuffer& b) {
    if (b.mapped) vk.vkUnmapMemory(ctx.device, b.memory);
    if (b.buffer) vk.vkDestroyBuffer(ctx.device, b.buffer, ctx.allocator);
    if (b.memory) vk.vkFreeMemory(ctx.device, b.memory, ctx.allocator);
    b = GpuBuffer{};
}

}  // namespace fd::vk
