#pragma once
// What the Vulkan tests share: random frames, the comparison with the CPU evaluator, and
// a stand-in renderer with its own vertex buffer and command buffer.
#include <gtest/gtest.h>
#include <volk.h>

#include <vector>

#include <facedrive/runtime/frame_params.h>
#include <facedrive/standalone/device_buffer.h>
#include <facedrive/standalone/standalone_device.h>

namespace fd::test {

/// Feature positions moved at random by up to 3% of the bounding-box diagonal (the
/// `missing` ones NaN), through prepareFrame with alpha 0.35.
FrameParams randomFrame(const RigRuntime& rig, DeformationMethod method, unsigned seed, const std::vector<int>& missing = {});

/// Compares positions with the CPU evaluator's (tolerance relative to the bounding-box
/// diagonal), and normals with the CPU normals of the GPU's own positions (so that the
/// normals pass is checked on its own, not through the rounding of the positions).
void expectMatchesCpu(const RigRuntime& rig, const FrameParams& frame, const float* gpuPositions, const float* gpuNormals, size_t strideFloats = 3,
                      size_t normalOffset = 0);

/// Plays a renderer: its own interleaved vertex buffer and its own command buffer.
class Renderer {
public:
    explicit Renderer(standalone::StandaloneDevice& device) : m_device(device), m_ctx(device.context()) {
        VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;  // re-recorded every frame
        poolInfo.queueFamilyIndex = m_ctx.queueFamily;
        vkCreateCommandPool(m_ctx.device, &poolInfo, nullptr, &m_pool);
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = m_pool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        vkAllocateCommandBuffers(m_ctx.device, &alloc, &m_cmd);
    }
    ~Renderer() {
        m_vertices.reset();
        vkDestroyCommandPool(m_ctx.device, m_pool, nullptr);
    }
    float* makeVertexBuffer(VkDeviceSize bytes) {
        auto made = standalone::DeviceBuffer::create(m_device, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                                     VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        m_vertices = std::move(*made);
        return static_cast<float*>(m_vertices.mapped());
    }
    VkBuffer vertexBuffer() const { return m_vertices.buffer(); }
    template <class Record>
    void submit(Record record) {
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        vkBeginCommandBuffer(m_cmd, &begin);
        record(m_cmd);
        // The frame's end: make the vertex writes visible to the host for the checks.
        VkMemoryBarrier toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        toHost.srcAccessMask = VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT;
        toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
        vkCmdPipelineBarrier(m_cmd, VK_PIPELINE_STAGE_VERTEX_INPUT_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &toHost, 0, nullptr, 0, nullptr);
        vkEndCommandBuffer(m_cmd);
        ASSERT_TRUE(m_device.submitAndWait(m_cmd).ok());
    }

private:
    standalone::StandaloneDevice& m_device;
    vk::DeviceContext m_ctx;
    VkCommandPool m_pool = VK_NULL_HANDLE;
    VkCommandBuffer m_cmd = VK_NULL_HANDLE;
    standalone::DeviceBuffer m_vertices;
};

}  // namespace fd::test
