#pragma once
/// \file vulkan_result.h
/// Vulkan failures as facedrive errors (ErrorCode::Device, the VkResult kept in Error).

// Only types are used: this works with or without the Vulkan prototypes, so a renderer
// may link the loader directly or use volk.
#include <vulkan/vulkan.h>

#include <string>

#include <facedrive/core/result.h>

namespace fd::vk {

/// "VK_ERROR_OUT_OF_DEVICE_MEMORY" etc., for error messages.
const char* resultName(VkResult result);

/// ErrorCode::Device, "<call> failed: <result name>", and the VkResult kept in the Error.
Error vulkanError(const std::string& call, VkResult result);

}  // namespace fd::vk
