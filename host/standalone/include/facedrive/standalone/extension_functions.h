#pragma once
/// \file extension_functions.h
/// How the tools' own Vulkan code reaches an extension's entry points: from the instance
/// or device that enabled the extension (volk's globals follow the newest instance, which
/// may not have). Core entry points come from volk's globals.

#include <volk.h>

namespace fd::standalone {

/// `name` (of type `Function`, e.g. PFN_vkDestroySurfaceKHR) from `instance`; null where it has none.
template <class Function>
Function instanceFunction(VkInstance instance, const char* name) {
    return reinterpret_cast<Function>(vkGetInstanceProcAddr(instance, name));
}

/// `name` from `device`; null where it has none.
template <class Function>
Function deviceFunction(VkDevice device, const char* name) {
    return reinterpret_cast<Function>(vkGetDeviceProcAddr(device, name));
}

}  // namespace fd::standalone
