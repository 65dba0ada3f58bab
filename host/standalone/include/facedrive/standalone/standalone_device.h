#pragma once
/// \file standalone_device.h
/// facedrive's own Vulkan instance and device, for the command line, benchmarks and
/// tests (an embedding renderer brings its own and uses DeviceContext directly). Loads
/// Vulkan through volk: the process-wide core function pointers are the loader's, valid
/// for every device, so several StandaloneDevices can live side by side (extension entry
/// points are each instance's own: fetch them from it).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <facedrive/core/result.h>
#include <facedrive/vulkan/device_context.h>

namespace fd::standalone {

/// How to pick and set up the device.
struct StandaloneDeviceOptions {
    /// Pick the first device whose name contains this (case-insensitive); empty: the
    /// environment variable FACEDRIVE_VULKAN_DEVICE, else the first discrete or
    /// integrated GPU, else the first device (lavapipe on a machine without a GPU).
    std::string deviceName;
    bool validation = false;  ///< enable VK_LAYER_KHRONOS_validation and count its messages
    /// Instance extensions to enable besides facedrive's own (a window system's surface ones).
    std::vector<std::string> instanceExtensions;
    /// For a window: the queue family must also pass this test (it can present to the
    /// window system), and VK_KHR_swapchain is enabled.
    std::function<bool(VkInstance, VkPhysicalDevice, uint32_t family)> canPresent;
};

/// One physical device as listed by `facedrive info --vulkan`.
struct PhysicalDeviceInfo {
    std::string name;
    std::string type;  ///< "discrete GPU", "integrated GPU", "CPU", ...
    uint32_t apiVersion = 0;
};

/// An instance, a device with one compute-capable queue (and buffer device addresses and
/// calibrated timestamps where it has them), a command pool, and a fence.
class StandaloneDevice {
public:
    static Result<std::unique_ptr<StandaloneDevice>> create(const StandaloneDeviceOptions& options = {});

    /// Every physical device the loader sees.
    static Result<std::vector<PhysicalDeviceInfo>> listDevices();

    /// The borrowed-handle view that GpuRig takes.
    vk::DeviceContext context() const;
    VkDevice device() const { return m_device; }
    VkQueue queue() const { return m_queue; }
    const std::string& deviceName() const { return m_deviceName; }
    bool isCpu() const { return m_isCpu; }
    /// VK_EXT_calibrated_timestamps is enabled: device timestamps can be put on the host's clock.
    bool calibratedTimestamps() const { return m_calibratedTimestamps; }

    /// A primary command buffer from the device's pool (freed with the device).
    Result<VkCommandBuffer> allocateCommandBuffer();

    /// Submits one command buffer and waits for it to finish.
    Result<void> submitAndWait(VkCommandBuffer cmd);

    /// Validation-layer warnings and errors received so far (with validation on).
    const std::vector<std::string>& validationMessages() const { return m_messages; }
    void clearValidationMessages() { m_messages.clear(); }

    /// Destroys device and instance now and returns every validation message, including
    /// those raised by the destruction itself (objects left undestroyed). Idempotent.
    std::vector<std::string> shutdown();

    ~StandaloneDevice();
    StandaloneDevice(const StandaloneDevice&) = delete;
    StandaloneDevice& operator=(const StandaloneDevice&) = delete;

private:
    StandaloneDevice() = default;
    static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
                                                    const VkDebugUtilsMessengerCallbackDataEXT* data, void* self);
    VkInstance m_instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT m_messenger = VK_NULL_HANDLE;
    PFN_vkDestroyDebugUtilsMessengerEXT m_destroyMessenger = nullptr;
    VkPhysicalDevice m_physical = VK_NULL_HANDLE;
    VkDevice m_device = VK_NULL_HANDLE;
    VkQueue m_queue = VK_NULL_HANDLE;
    uint32_t m_queueFamily = 0;
    VkCommandPool m_pool = VK_NULL_HANDLE;
    VkFence m_fence = VK_NULL_HANDLE;
    std::string m_deviceName;
    bool m_isCpu = false;
    bool m_bufferDeviceAddress = false;  // enabled on the device (Vulkan 1.2): batches
    bool m_calibratedTimestamps = false;
    std::vector<std::string> m_messages;
};

}  // namespace fd::standalone
