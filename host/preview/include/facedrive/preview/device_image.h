#pragma once
/// \file device_image.h
/// A 2D image with its own memory and a view: the preview's colour and depth targets
/// and a window's depth buffer.

#include <facedrive/core/result.h>
#include <facedrive/vulkan/device_context.h>

namespace fd::preview {

struct DeviceImage {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
};

/// A width x height single-sample image of `format` in device-local memory (any memory
/// where there is none), with a view of `aspect`. On failure nothing stays allocated.
Result<DeviceImage> createDeviceImage(const vk::DeviceContext& ctx, VkFormat format, uint32_t width, uint32_t height, VkImageUsageFlags usage,
                                      VkImageAspectFlags aspect);

/// Releases what createDeviceImage made (safe on an empty DeviceImage).
void destroyDeviceImage(VkDevice device, DeviceImage& image);

}  // namespace fd::preview
