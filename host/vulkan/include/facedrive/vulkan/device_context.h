#pragma once
/// \file device_context.h
/// The Vulkan objects a renderer lends to facedrive.

// Only types are used: this works with or without the Vulkan prototypes.
#include <vulkan/vulkan.h>

namespace fd::vk {

/// Borrowed handles: facedrive never creates or destroys any of them. Vulkan 1.1 core
/// is all one face needs (storage buffers, compute pipelines, push constants); a batch of
/// faces (GpuBatch) needs Vulkan 1.2's bufferDeviceAddress feature enabled on the device.
struct DeviceContext {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;  ///< the family whose queues will run facedrive's commands
    PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
    const VkAllocationCallbacks* allocator = nullptr;  ///< passed to every create/destroy
    /// The device was created with VkPhysicalDeviceVulkan12Features::bufferDeviceAddress:
    /// facedrive's buffers then carry device addresses and GpuBatch can be made.
    bool bufferDeviceAddress = false;
};

}  // namespace fd::vk
