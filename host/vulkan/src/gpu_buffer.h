#pragma once
/// \file gpu_buffer.h
/// A VkBuffer with its own memory allocation (facedrive makes a handful per rig). Internal.

#include <facedrive/vulkan/device_context.h>

#include "vulkan_functions.h"

namespace fd::vk {

/// Buffer, memory and, for host-visible memory, its persistent mapping.
struct GpuBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    void* mapped = nullptr;
    VkDeviceAddress address = 0;  ///< where the device has addresses (DeviceContext), else 0
};

/// Creates a buffer in the first memory type with `required` properties (and
/// `preferred` ones when such a type exists); maps it when host-visible. Where the
/// context has buffer device addresses, the buffer gets one. On failure nothing stays
/// allocated.
Result<GpuBuffer> createBuffer(const Functions& vk, const DeviceContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags required,
                               VkMemoryPropertyFlags preferred = 0);

/// Releases what createBuffer made (safe on an empty GpuBuffer).
void destroyBuffer(const Functions& vk, const DeviceContext& ctx, GpuBuffer& buffer);

}  // namespace fd::vk
