#pragma once
/// \file vulkan_functions.h
/// The Vulkan entry points facedrive's embeddable runtime calls, loaded into a private
/// table from the caller's vkGetInstanceProcAddr (never process-wide globals, so the
/// library coexists with a renderer's own loader or volk). Internal: not installed.

#include <facedrive/vulkan/vulkan_result.h>

namespace fd::vk {

#define FD_VK_INSTANCE_FUNCTIONS(X)   \
    X(vkGetDeviceProcAddr)            \
    X(vkGetPhysicalDeviceProperties)  \
    X(vkGetPhysicalDeviceProperties2) \
    X(vkGetPhysicalDeviceMemoryProperties)

#define FD_VK_DEVICE_FUNCTIONS(X)    \
    X(vkCreateBuffer)                \
    X(vkDestroyBuffer)               \
    X(vkGetBufferMemoryRequirements) \
    X(vkAllocateMemory)              \
    X(vkFreeMemory)                  \
    X(vkBindBufferMemory)            \
    X(vkMapMemory)                   \
    X(vkUnmapMemory)                 \
    X(vkCreateShaderModule)          \
    X(vkDestroyShaderModule)         \
    X(vkCreateDescriptorSetLayout)   \
    X(vkDestroyDescriptorSetLayout)  \
    X(vkCreatePipelineLayout)        \
    X(vkDestroyPipelineLayout)       \
    X(vkCreateComputePipelines)      \
    X(vkDestroyPipeline)             \
    X(vkCreateDescriptorPool)        \
    X(vkDestroyDescriptorPool)       \
    X(vkAllocateDescriptorSets)      \
    X(vkUpdateDescriptorSets)        \
    X(vkCmdBindPipeline)             \
    X(vkCmdBindDescriptorSets)       \
    X(vkCmdPushConstants)            \
    X(vkCmdDispatch)                 \
    X(vkCmdPipelineBarrier)          \
    X(vkCmdCopyBuffer)

/// Vulkan 1.2 entry points, null on a 1.1 device: only batches call them.
#define FD_VK_OPTIONAL_DEVICE_FUNCTIONS(X) X(vkGetBufferDeviceAddress)

/// Function pointers for one VkInstance/VkDevice pair.
struct Functions {
#define FD_VK_DECLARE(name) PFN_##name name = nullptr;
    FD_VK_INSTANCE_FUNCTIONS(FD_VK_DECLARE)
    FD_VK_DEVICE_FUNCTIONS(FD_VK_DECLARE)
    FD_VK_OPTIONAL_DEVICE_FUNCTIONS(FD_VK_DECLARE)
#undef FD_VK_DECLARE
};

/// Loads every entry point; fails naming the first one the driver does not provide.
Result<Functions> loadFunctions(VkInstance instance, VkDevice device, PFN_vkGetInstanceProcAddr getInstanceProcAddr);

}  // namespace fd::vk
