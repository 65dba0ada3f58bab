#include <facedrive/standalone/device_buffer.h>

#include <volk.h>

#include <string>
#include <utility>

#include <facedrive/vulkan/vulkan_result.h>

namespace fd::standalone {
namespace {

int findMemoryType(const VkPhysicalDeviceMemoryProperties& props, uint32_t typeBits, VkMemoryPropertyFlags flags) {
    for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (props.memoryTypes[i].propertyFlags & flags) == flags) return static_cast<int>(i);
    return -1;
}

}  // namespace

Result<DeviceBuffer> DeviceBuffer::create(const StandaloneDevice& device, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags required,
                                          VkMemoryPropertyFlags preferred) {
    const vk::DeviceContext ctx = device.context();
    DeviceBuffer b;  // frees what was made on any failure below
    b.m_device = ctx.device;
    b.m_size = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage | (ctx.bufferDeviceAddress ? VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT : 0);
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    if (VkResult r = vkCreateBuffer(ctx.device, &info, nullptr, &b.m_buffer); r != VK_SUCCESS) return vk::vulkanError("vkCreateBuffer", r);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(ctx.device, b.m_buffer, &req);
    VkPhysicalDeviceMemoryProperties props;
    vkGetPhysicalDeviceMemoryProperties(ctx.physicalDevice, &props);
    int type = findMemoryType(props, req.memoryTypeBits, required | preferred);
    if (type < 0) type = findMemoryType(props, req.memoryTypeBits, required);
    if (type < 0) return makeError(ErrorCode::Device, "no Vulkan memory type with the required properties");
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = static_cast<uint32_t>(type);
    VkMemoryAllocateFlagsInfo flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
    flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
    if (ctx.bufferDeviceAddress) alloc.pNext = &flags;
    if (VkResult r = vkAllocateMemory(ctx.device, &alloc, nullptr, &b.m_memory); r != VK_SUCCESS)
        return vk::vulkanError("vkAllocateMemory of " + std::to_string(req.size) + " bytes", r);
    if (VkResult r = vkBindBufferMemory(ctx.device, b.m_buffer, b.m_memory, 0); r != VK_SUCCESS) return vk::vulkanError("vkBindBufferMemory", r);
    if (ctx.bufferDeviceAddress) {
        VkBufferDeviceAddressInfo addressInfo{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
        addressInfo.buffer = b.m_buffer;
        b.m_address = vkGetBufferDeviceAddress(ctx.device, &addressInfo);
    }
    if (props.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
        if (VkResult r = vkMapMemory(ctx.device, b.m_memory, 0, VK_WHOLE_SIZE, 0, &b.m_mapped); r != VK_SUCCESS) return vk::vulkanError("vkMapMemory", r);
    return b;
}

DeviceBuffer& DeviceBuffer::operator=(DeviceBuffer&& other) noexcept {
    if (this != &other) {
        reset();
        m_device = std::exchange(other.m_device, VK_NULL_HANDLE);
        m_buffer = std::exchange(other.m_buffer, VK_NULL_HANDLE);
        m_memory = std::exchange(other.m_memory, VK_NULL_HANDLE);
        m_size = std::exchange(other.m_size, 0);
        m_mapped = std::exchange(other.m_mapped, nullptr);
        m_address = std::exchange(other.m_address, 0);
    }
    return *this;
}

void DeviceBuffer::reset() {
    if (m_mapped) vkUnmapMemory(m_device, m_memory);
    if (m_buffer) vkDestroyBuffer(m_device, m_buffer, nullptr);
    if (m_memory) vkFreeMemory(m_device, m_memory, nullptr);
    m_buffer = VK_NULL_HANDLE, m_memory = VK_NULL_HANDLE, m_mapped = nullptr, m_size = 0, m_address = 0;
}

}  // namespace fd::standalone
