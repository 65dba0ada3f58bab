#pragma once
/// \file device_buffer.h
/// A buffer with its own memory on a StandaloneDevice (volk), freed with the object: what
/// the tools' own Vulkan code (evaluator read-back, previews, the window, benchmarks)
/// allocates. The embeddable runtime allocates its own, through its own function table.

#include <facedrive/standalone/standalone_device.h>

namespace fd::standalone {

class DeviceBuffer {
public:
    /// A buffer in the first memory type with `required` properties (and `preferred` ones
    /// where a type has them), mapped when host-visible, with a device address where the
    /// device has them. On failure nothing stays allocated.
    static Result<DeviceBuffer> create(const StandaloneDevice& device, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags required,
                                       VkMemoryPropertyFlags preferred = 0);

    DeviceBuffer() = default;
    DeviceBuffer(DeviceBuffer&& other) noexcept { *this = std::move(other); }
    DeviceBuffer& operator=(DeviceBuffer&& other) noexcept;
    DeviceBuffer(const DeviceBuffer&) = delete;
    DeviceBuffer& operator=(const DeviceBuffer&) = delete;
    ~DeviceBuffer() { reset(); }

    /// Frees the buffer now (nothing when it holds none).
    void reset();

    VkBuffer buffer() const { return m_buffer; }
    VkDeviceSize size() const { return m_size; }
    /// The host mapping of host-visible memory, else null.
    void* mapped() const { return m_mapped; }
    /// 0 where the device has no buffer device addresses.
    VkDeviceAddress address() const { return m_address; }

private:
    VkDevice m_device = VK_NULL_HANDLE;
    VkBuffer m_buffer = VK_NULL_HANDLE;
    VkDeviceMemory m_memory = VK_NULL_HANDLE;
    VkDeviceSize m_size = 0;
    void* m_mapped = nullptr;
    VkDeviceAddress m_address = 0;
};

}  // namespace fd::standalone
