#include <facedrive/standalone/standalone_device.h>

#include <facedrive/standalone/extension_functions.h>

#include <facedrive/vulkan/vulkan_result.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <mutex>
#include <facedrive/core/quoted_text.h>

namespace fd::standalone {
namespace {

Result<void> initializeLoader() {
    static std::once_flag once;
    static VkResult result = VK_SUCCESS;
    std::call_once(once, [] { result = volkInitialize(); });
    if (result != VK_SUCCESS) return makeError(ErrorCode::Device, "no Vulkan loader found (install libvulkan1 and a driver, e.g. mesa-vulkan-drivers)");
    return {};
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

const char* typeName(VkPhysicalDeviceType t) {
    switch (t) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
        default: return "other";
    }
}

bool hasLayer(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) { return std::string(l.layerName) == name; });
}

bool hasDeviceExtension(VkPhysicalDevice device, const char* name) {
    uint32_t count = 0;
    vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> extensions(count);
    vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data());
    return std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) { return std::string(e.extensionName) == name; });
}

Result<VkInstance> createInstance(bool validation, const std::vector<std::string>& extraExtensions = {}) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "facedrive";
    app.apiVersion = VK_API_VERSION_1_2;  // the highest facedrive uses (batches); a 1.1 device still works
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    const char* layer = "VK_LAYER_KHRONOS_validation";
    std::vector<const char*> extensions;
    for (const std::string& e : extraExtensions) extensions.push_back(e.c_str());
    if (validation) {
        if (!hasLayer(layer))
            return makeError(ErrorCode::Device, "validation requested but VK_LAYER_KHRONOS_validation is not installed (vulkan-validationlayers)");
        info.enabledLayerCount = 1;
        info.ppEnabledLayerNames = &layer;
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VkInstance instance = VK_NULL_HANDLE;
    if (VkResult r = vkCreateInstance(&info, nullptr, &instance); r != VK_SUCCESS) return vk::vulkanError("vkCreateInstance", r);
    // Every core entry point through the loader's trampolines, which dispatch on the
    // handle: a process may hold several StandaloneDevices (a window's and a renderer's).
    volkLoadInstance(instance);
    return instance;
}

}  // namespace

Result<std::vector<PhysicalDeviceInfo>> StandaloneDevice::listDevices() {
    if (auto ok = initializeLoader(); !ok) return ok.error();
    auto instance = createInstance(false);
    if (!instance) return instance.error();
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(*instance, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(*instance, &count, devices.data());
    std::vector<PhysicalDeviceInfo> result;
    for (VkPhysicalDevice d : devices) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        result.push_back({p.deviceName, typeName(p.deviceType), p.apiVersion});
    }
    vkDestroyInstance(*instance, nullptr);
    return result;
}

Result<std::unique_ptr<StandaloneDevice>> StandaloneDevice::create(const StandaloneDeviceOptions& options) {
    if (auto ok = initializeLoader(); !ok) return ok.error();
    std::unique_ptr<StandaloneDevice> s(new StandaloneDevice());  // the destructor undoes a partial create
    auto instance = createInstance(options.validation, options.instanceExtensions);
    if (!instance) return instance.error();
    s->m_instance = *instance;
    if (options.validation) {
        VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
        info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        info.messageType =
            VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
        info.pfnUserCallback = &StandaloneDevice::onMessage;
        info.pUserData = s.get();
        auto create = instanceFunction<PFN_vkCreateDebugUtilsMessengerEXT>(s->m_instance, "vkCreateDebugUtilsMessengerEXT");
        s->m_destroyMessenger = instanceFunction<PFN_vkDestroyDebugUtilsMessengerEXT>(s->m_instance, "vkDestroyDebugUtilsMessengerEXT");
        if (!create || !s->m_destroyMessenger) return makeError(ErrorCode::Device, "the validation layer has no VK_EXT_debug_utils");
        if (VkResult r = create(s->m_instance, &info, nullptr, &s->m_messenger); r != VK_SUCCESS) return vk::vulkanError("vkCreateDebugUtilsMessengerEXT", r);
    }
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(s->m_instance, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(s->m_instance, &count, devices.data());
    if (devices.empty()) return makeError(ErrorCode::Device, "no Vulkan device found (for a CPU device install mesa-vulkan-drivers: lavapipe)");
    std::string wanted = options.deviceName;
    if (wanted.empty())
        if (const char* env = std::getenv("FACEDRIVE_VULKAN_DEVICE")) wanted = env;
    int chosen = -1;
    for (size_t i = 0; i < devices.size() && chosen < 0; ++i) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(devices[i], &p);
        if (p.apiVersion < VK_API_VERSION_1_1) continue;
        if (!wanted.empty() ? lower(p.deviceName).find(lower(wanted)) != std::string::npos
                            : (p.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU || p.deviceType == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU))
            chosen = static_cast<int>(i);
    }
    if (chosen < 0 && !wanted.empty()) return makeError(ErrorCode::Device, "no Vulkan 1.1 device named like " + quote(wanted) + "");
    if (chosen < 0) chosen = 0;
    s->m_physical = devices[chosen];
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(s->m_physical, &props);
    s->m_deviceName = props.deviceName;
    s->m_isCpu = props.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;

    vkGetPhysicalDeviceQueueFamilyProperties(s->m_physical, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(s->m_physical, &count, families.data());
    const bool window = static_cast<bool>(options.canPresent);
    auto presents = [&](uint32_t i) { return !window || options.canPresent(s->m_instance, s->m_physical, i); };
    int family = -1;
    for (uint32_t i = 0; i < count && family < 0; ++i)  // graphics + compute, so vertex-input barriers are legal
        if ((families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) && (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && presents(i)) family = static_cast<int>(i);
    for (uint32_t i = 0; i < count && family < 0 && !window; ++i)
        if (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) family = static_cast<int>(i);
    if (family < 0)
        return makeError(ErrorCode::Device,
                         s->m_deviceName + (window ? " has no queue that computes, draws and presents to the window" : " has no compute queue"));
    if (window && !hasDeviceExtension(s->m_physical, VK_KHR_SWAPCHAIN_EXTENSION_NAME))
        return makeError(ErrorCode::Device, s->m_deviceName + " cannot present to a window (no VK_KHR_swapchain)");
    s->m_queueFamily = static_cast<uint32_t>(family);
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = s->m_queueFamily;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    // Buffer device addresses where the device has them: what GpuBatch reads through.
    VkPhysicalDeviceVulkan12Features features12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    if (props.apiVersion >= VK_API_VERSION_1_2) {
        VkPhysicalDeviceFeatures2 supported{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features12};
        vkGetPhysicalDeviceFeatures2(s->m_physical, &supported);
    }
    s->m_bufferDeviceAddress = features12.bufferDeviceAddress == VK_TRUE;
    VkPhysicalDeviceVulkan12Features enabled12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    enabled12.bufferDeviceAddress = features12.bufferDeviceAddress;
    std::vector<const char*> extensions;
    if (window) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    s->m_calibratedTimestamps = hasDeviceExtension(s->m_physical, VK_EXT_CALIBRATED_TIMESTAMPS_EXTENSION_NAME);
    if (s->m_calibratedTimestamps) extensions.push_back(VK_EXT_CALIBRATED_TIMESTAMPS_EXTENSION_NAME);
    VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    if (s->m_bufferDeviceAddress) deviceInfo.pNext = &enabled12;
    deviceInfo.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    deviceInfo.ppEnabledExtensionNames = extensions.data();
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    if (VkResult r = vkCreateDevice(s->m_physical, &deviceInfo, nullptr, &s->m_device); r != VK_SUCCESS) return vk::vulkanError("vkCreateDevice", r);
    vkGetDeviceQueue(s->m_device, s->m_queueFamily, 0, &s->m_queue);
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = s->m_queueFamily;
    if (VkResult r = vkCreateCommandPool(s->m_device, &poolInfo, nullptr, &s->m_pool); r != VK_SUCCESS) return vk::vulkanError("vkCreateCommandPool", r);
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    if (VkResult r = vkCreateFence(s->m_device, &fenceInfo, nullptr, &s->m_fence); r != VK_SUCCESS) return vk::vulkanError("vkCreateFence", r);
    return s;
}

vk::DeviceContext StandaloneDevice::context() const {
    vk::DeviceContext c;
    c.instance = m_instance;
    c.physicalDevice = m_physical;
    c.device = m_device;
    c.queueFamily = m_queueFamily;
    c.getInstanceProcAddr = vkGetInstanceProcAddr;
    c.bufferDeviceAddress = m_bufferDeviceAddress;
    return c;
}

Result<VkCommandBuffer> StandaloneDevice::allocateCommandBuffer() {
    VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    info.commandPool = m_pool;
    info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    info.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    if (VkResult r = vkAllocateCommandBuffers(m_device, &info, &cmd); r != VK_SUCCESS) return vk::vulkanError("vkAllocateCommandBuffers", r);
    return cmd;
}

Result<void> StandaloneDevice::submitAndWait(VkCommandBuffer cmd) {
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    if (VkResult r = vkQueueSubmit(m_queue, 1, &submit, m_fence); r != VK_SUCCESS) return vk::vulkanError("vkQueueSubmit", r);
    if (VkResult r = vkWaitForFences(m_device, 1, &m_fence, VK_TRUE, UINT64_MAX); r != VK_SUCCESS) return vk::vulkanError("vkWaitForFences", r);
    vkResetFences(m_device, 1, &m_fence);
    return {};
}

VKAPI_ATTR VkBool32 VKAPI_CALL StandaloneDevice::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                                           const VkDebugUtilsMessengerCallbackDataEXT* data, void* self) {
    static_cast<StandaloneDevice*>(self)->m_messages.emplace_back(data && data->pMessage ? data->pMessage : "(no message)");
    return VK_FALSE;
}

std::vector<std::string> StandaloneDevice::shutdown() {
    if (m_device) {
        vkDeviceWaitIdle(m_device);
        if (m_fence) vkDestroyFence(m_device, m_fence, nullptr);
        if (m_pool) vkDestroyCommandPool(m_device, m_pool, nullptr);
        vkDestroyDevice(m_device, nullptr);
    }
    if (m_messenger) m_destroyMessenger(m_instance, m_messenger, nullptr);
    if (m_instance) vkDestroyInstance(m_instance, nullptr);
    m_device = VK_NULL_HANDLE;
    m_fence = VK_NULL_HANDLE;
    m_pool = VK_NULL_HANDLE;
    m_messenger = VK_NULL_HANDLE;
    m_instance = VK_NULL_HANDLE;
    return std::move(m_messages);
}

StandaloneDevice::~StandaloneDevice() { shutdown(); }

}  // namespace fd::standalone
