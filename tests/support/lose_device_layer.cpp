// A Vulkan layer for the tests: it loses the device. After the number of queue submits
// FACEDRIVE_LOSE_DEVICE_AFTER_SUBMITS says, every submit and every wait returns
// VK_ERROR_DEVICE_LOST, as a driver's do once the GPU has hung or gone. It sits in the
// real loader's chain (its manifest is written beside it at build time), so a whole
// process, `facedrive live` included, meets the failure where a user's would.
#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <unordered_map>

namespace {

struct Instance {
    PFN_vkGetInstanceProcAddr next = nullptr;
    PFN_vkDestroyInstance destroy = nullptr;
};
struct Device {
    PFN_vkGetDeviceProcAddr next = nullptr;
    PFN_vkDestroyDevice destroy = nullptr;
    PFN_vkQueueSubmit submit = nullptr;
    PFN_vkWaitForFences waitForFences = nullptr;
    PFN_vkQueueWaitIdle queueWaitIdle = nullptr;
    PFN_vkDeviceWaitIdle deviceWaitIdle = nullptr;
};

std::mutex lock;
std::unordered_map<void*, Instance> instances;  // by the loader's dispatch key
std::unordered_map<void*, Device> devices;      // a device's queues share its key
std::atomic<long> submits{0};

void* keyOf(const void* dispatchable) { return *static_cast<void* const*>(dispatchable); }

long loseAfter() {
    static const long after = [] {
        const char* text = std::getenv("FACEDRIVE_LOSE_DEVICE_AFTER_SUBMITS");
        return text ? std::atol(text) : -1;
    }();
    return after;
}
bool lost() { return loseAfter() >= 0 && submits.load() >= loseAfter(); }

template <class Entry>
Entry entryOf(std::unordered_map<void*, Entry>& map, const void* dispatchable) {
    std::lock_guard<std::mutex> guard(lock);
    return map[keyOf(dispatchable)];
}
Instance instanceOf(const void* dispatchable) { return entryOf(instances, dispatchable); }
Device deviceOf(const void* dispatchable) { return entryOf(devices, dispatchable); }
/// The entry of an object being destroyed, no longer in the map.
template <class Entry>
Entry removed(std::unordered_map<void*, Entry>& map, const void* dispatchable) {
    std::lock_guard<std::mutex> guard(lock);
    const Entry entry = map[keyOf(dispatchable)];
    map.erase(keyOf(dispatchable));
    return entry;
}

/// The loader's link for this layer in a create info's chain (`Info`: the instance's or
/// the device's layer create info), or null.
template <class Info>
Info* layerLink(const void* next, VkStructureType type) {
    auto* link = static_cast<Info*>(const_cast<void*>(next));
    while (link && !(link->sType == type && link->function == VK_LAYER_LINK_INFO)) link = static_cast<Info*>(const_cast<void*>(link->pNext));
    return link;
}

VKAPI_ATTR VkResult VKAPI_CALL createInstance(const VkInstanceCreateInfo* info, const VkAllocationCallbacks* allocator, VkInstance* out) {
    auto* link = layerLink<VkLayerInstanceCreateInfo>(info->pNext, VK_STRUCTURE_TYPE_LOADER_INSTANCE_CREATE_INFO);
    if (!link) return VK_ERROR_INITIALIZATION_FAILED;
    const PFN_vkGetInstanceProcAddr next = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
    link->u.pLayerInfo = link->u.pLayerInfo->pNext;  // the next layer finds its own link
    const auto create = reinterpret_cast<PFN_vkCreateInstance>(next(VK_NULL_HANDLE, "vkCreateInstance"));
    const VkResult result = create(info, allocator, out);
    if (result != VK_SUCCESS) return result;
    std::lock_guard<std::mutex> guard(lock);
    instances[keyOf(*out)] = {next, reinterpret_cast<PFN_vkDestroyInstance>(next(*out, "vkDestroyInstance"))};
    return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL destroyInstance(VkInstance instance, const VkAllocationCallbacks* allocator) {
    const Instance i = removed(instances, instance);
    if (i.destroy) i.destroy(instance, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL createDevice(VkPhysicalDevice physical, const VkDeviceCreateInfo* info, const VkAllocationCallbacks* allocator, VkDevice* out) {
    auto* link = layerLink<VkLayerDeviceCreateInfo>(info->pNext, VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO);
    if (!link) return VK_ERROR_INITIALIZATION_FAILED;
    const PFN_vkGetInstanceProcAddr nextInstance = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
    const PFN_vkGetDeviceProcAddr next = link->u.pLayerInfo->pfnNextGetDeviceProcAddr;
    link->u.pLayerInfo = link->u.pLayerInfo->pNext;
    const auto create = reinterpret_cast<PFN_vkCreateDevice>(nextInstance(VK_NULL_HANDLE, "vkCreateDevice"));
    const VkResult result = create(physical, info, allocator, out);
    if (result != VK_SUCCESS) return result;
    Device d;
    d.next = next;
    d.destroy = reinterpret_cast<PFN_vkDestroyDevice>(next(*out, "vkDestroyDevice"));
    d.submit = reinterpret_cast<PFN_vkQueueSubmit>(next(*out, "vkQueueSubmit"));
    d.waitForFences = reinterpret_cast<PFN_vkWaitForFences>(next(*out, "vkWaitForFences"));
    d.queueWaitIdle = reinterpret_cast<PFN_vkQueueWaitIdle>(next(*out, "vkQueueWaitIdle"));
    d.deviceWaitIdle = reinterpret_cast<PFN_vkDeviceWaitIdle>(next(*out, "vkDeviceWaitIdle"));
    std::lock_guard<std::mutex> guard(lock);
    devices[keyOf(*out)] = d;
    return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL destroyDevice(VkDevice device, const VkAllocationCallbacks* allocator) {
    const Device d = removed(devices, device);
    if (d.destroy) d.destroy(device, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL queueSubmit(VkQueue queue, uint32_t count, const VkSubmitInfo* submitsInfo, VkFence fence) {
    if (lost()) return VK_ERROR_DEVICE_LOST;
    ++submits;
    return deviceOf(queue).submit(queue, count, submitsInfo, fence);
}

VKAPI_ATTR VkResult VKAPI_CALL waitForFences(VkDevice device, uint32_t count, const VkFence* fences, VkBool32 all, uint64_t timeout) {
    const VkResult result = deviceOf(device).waitForFences(device, count, fences, all, timeout);
    return lost() ? VK_ERROR_DEVICE_LOST : result;
}

VKAPI_ATTR VkResult VKAPI_CALL queueWaitIdle(VkQueue queue) {
    const VkResult result = deviceOf(queue).queueWaitIdle(queue);
    return lost() ? VK_ERROR_DEVICE_LOST : result;
}

VKAPI_ATTR VkResult VKAPI_CALL deviceWaitIdle(VkDevice device) {
    const VkResult result = deviceOf(device).deviceWaitIdle(device);
    return lost() ? VK_ERROR_DEVICE_LOST : result;
}

PFN_vkVoidFunction deviceFunction(const char* name) {
    if (!std::strcmp(name, "vkDestroyDevice")) return reinterpret_cast<PFN_vkVoidFunction>(&destroyDevice);
    if (!std::strcmp(name, "vkQueueSubmit")) return reinterpret_cast<PFN_vkVoidFunction>(&queueSubmit);
    if (!std::strcmp(name, "vkWaitForFences")) return reinterpret_cast<PFN_vkVoidFunction>(&waitForFences);
    if (!std::strcmp(name, "vkQueueWaitIdle")) return reinterpret_cast<PFN_vkVoidFunction>(&queueWaitIdle);
    if (!std::strcmp(name, "vkDeviceWaitIdle")) return reinterpret_cast<PFN_vkVoidFunction>(&deviceWaitIdle);
    return nullptr;
}

}  // namespace

extern "C" {

VK_LAYER_EXPORT VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL vkGetDeviceProcAddr(VkDevice device, const char* name);

VK_LAYER_EXPORT VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL vkGetInstanceProcAddr(VkInstance instance, const char* name) {
    if (!std::strcmp(name, "vkGetInstanceProcAddr")) return reinterpret_cast<PFN_vkVoidFunction>(&vkGetInstanceProcAddr);
    if (!std::strcmp(name, "vkGetDeviceProcAddr")) return reinterpret_cast<PFN_vkVoidFunction>(&vkGetDeviceProcAddr);
    if (!std::strcmp(name, "vkCreateInstance")) return reinterpret_cast<PFN_vkVoidFunction>(&createInstance);
    if (!std::strcmp(name, "vkDestroyInstance")) return reinterpret_cast<PFN_vkVoidFunction>(&destroyInstance);
    if (!std::strcmp(name, "vkCreateDevice")) return reinterpret_cast<PFN_vkVoidFunction>(&createDevice);
    if (PFN_vkVoidFunction own = deviceFunction(name)) return own;
    if (!instance) return nullptr;
    const Instance i = instanceOf(instance);
    return i.next ? i.next(instance, name) : nullptr;
}

VK_LAYER_EXPORT VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL vkGetDeviceProcAddr(VkDevice device, const char* name) {
    if (!std::strcmp(name, "vkGetDeviceProcAddr")) return reinterpret_cast<PFN_vkVoidFunction>(&vkGetDeviceProcAddr);
    if (PFN_vkVoidFunction own = deviceFunction(name)) return own;
    const Device d = deviceOf(device);
    return d.next ? d.next(device, name) : nullptr;
}

}  // extern "C"
