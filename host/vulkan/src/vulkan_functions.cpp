#include "vulkan_functions.h"

#include <string>

namespace fd::vk {

Result<Functions> loadFunctions(VkInstance instance, VkDevice device, PFN_vkGetInstanceProcAddr getInstanceProcAddr) {
    if (!getInstanceProcAddr) return makeError(ErrorCode::Device, "vkGetInstanceProcAddr is null");
    Functions f;
#define FD_VK_LOAD_INSTANCE(name)                                                \
    f.name = reinterpret_cast<PFN_##name>(getInstanceProcAddr(instance, #name)); \
    if (!f.name) return makeError(ErrorCode::Device, "Vulkan entry point " #name " not available");
    FD_VK_INSTANCE_FUNCTIONS(FD_VK_LOAD_INSTANCE)
#undef FD_VK_LOAD_INSTANCE
#define FD_VK_LOAD_DEVICE(name)                                                  \
    f.name = reinterpret_cast<PFN_##name>(f.vkGetDeviceProcAddr(device, #name)); \
    if (!f.name) return makeError(ErrorCode::Device, "Vulkan entry point " #name " not available");
    FD_VK_DEVICE_FUNCTIONS(FD_VK_LOAD_DEVICE)
#undef FD_VK_LOAD_DEVICE
#define FD_VK_LOAD_OPTIONAL(name) f.name = reinterpret_cast<PFN_##name>(f.vkGetDeviceProcAddr(device, #name));
    FD_VK_OPTIONAL_DEVICE_FUNCTIONS(FD_VK_LOAD_OPTIONAL)
#undef FD_VK_LOAD_OPTIONAL
    return f;
}

const char* resultName(VkResult result) {
    switch (result) {
        case VK_SUCCESS: return "VK_SUCCESS";
        case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY";
        case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
        case VK_ERROR_INITIALIZATION_FAILED: return "VK_ERROR_INITIALIZATION_FAILED";
        case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST";
        case VK_ERROR_MEMORY_MAP_FAILED: return "VK_ERROR_MEMORY_MAP_FAILED";
        case VK_ERROR_LAYER_NOT_PRESENT: return "VK_ERROR_LAYER_NOT_PRESENT";
        case VK_ERROR_EXTENSION_NOT_PRESENT: return "VK_ERROR_EXTENSION_NOT_PRESENT";
        case VK_ERROR_FEATURE_NOT_PRESENT: return "VK_ERROR_FEATURE_NOT_PRESENT";
        case VK_ERROR_INCOMPATIBLE_DRIVER: return "VK_ERROR_INCOMPATIBLE_DRIVER";
        case VK_ERROR_TOO_MANY_OBJECTS: return "VK_ERROR_TOO_MANY_OBJECTS";
        case VK_ERROR_OUT_OF_POOL_MEMORY: return "VK_ERROR_OUT_OF_POOL_MEMORY";
        default: return "VkResult (other)";
    }
}

Error vulkanError(const std::string& call, VkResult result) {
    Error e = makeError(ErrorCode::Device, call + " failed: " + resultName(result));
    e.vkResult = static_cast<int32_t>(result);
    return e;
}

}  // namespace fd::vk
