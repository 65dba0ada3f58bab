#pragma once
/// \file face_renderer.h
/// facedrive inside a renderer that owns everything (Qt Quick's Vulkan frame): the
/// evaluator and the face's GpuRig made on the renderer's device, the deformation recorded
/// into the renderer's frame command buffer before its render pass begins, and the face
/// drawn inside that render pass from the vertex buffer the GpuRig wrote, after the
/// barrier GpuRig::record ends with. Nothing here creates a device, a queue, a command
/// buffer or a render pass, or submits, or waits (but at destruction).
#include <memory>

#include <facedrive/preview/preview_pipeline.h>
#include <facedrive/preview/preview_renderer.h>
#include <facedrive/runtime/frame_params.h>
#include <facedrive/runtime/rig_runtime.h>
#include <facedrive/vulkan/device_evaluator.h>
#include <facedrive/vulkan/gpu_rig.h>

namespace fd::qt {

/// What the renderer lends: its device (as facedrive's runtime takes it) and its frame's render pass.
struct BorrowedVulkan {
    vk::DeviceContext context;
    VkRenderPass renderPass = VK_NULL_HANDLE;  ///< the frame's, whose subpass 0 the face is drawn in
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    uint32_t framesInFlight = 2;
};

class FaceRenderer {
public:
    /// Everything the face needs on the device: pipelines, tables (their upload recorded
    /// with the first frame), the vertex buffer (skin colour filled once), the draw pipeline.
    static Result<std::unique_ptr<FaceRenderer>> create(const BorrowedVulkan& vulkan, const RigRuntime& rig);
    /// Frame slot `slot`'s parameters (the renderer has waited for that slot's last use).
    Result<void> update(uint32_t slot, const FrameParams& params);
    /// Before the render pass: the tables' upload the first time, then the deformation.
    void recordDeformation(VkCommandBuffer cmd, uint32_t slot);
    /// Inside the render pass: the face in `area` as `camera` sees it, then the depth
    /// cleared there, so that the 2D scene drawn after it lies on top.
    void recordDraw(VkCommandBuffer cmd, VkRect2D area, const preview::PreviewCamera& camera);
    /// A frame was recorded; once the upload's frame is surely done, its staging goes.
    void frameRecorded();
    /// Waits for the device to finish with what it uses, then frees it.
    ~FaceRenderer();

private:
    FaceRenderer() = default;
    struct HostBuffer {
        VkBuffer buffer = VK_NULL_HANDLE;
        VkDeviceMemory memory = VK_NULL_HANDLE;
        void* mapped = nullptr;
    };
    Result<HostBuffer> makeBuffer(VkDeviceSize size, VkBufferUsageFlags usage);
    void destroy(HostBuffer& b);

    BorrowedVulkan m_vulkan;
    std::unique_ptr<vk::DeviceEvaluator> m_evaluator;
    std::unique_ptr<vk::GpuRig> m_gpu;
    std::unique_ptr<preview::PreviewPipeline> m_pipeline;
    HostBuffer m_vertices, m_indices;
    vk::OutputId m_output = 0;
    uint32_t m_indexCount = 0;
    uint32_t m_framesRecorded = 0;
    bool m_uploaded = false, m_released = false;
};

}  // namespace fd::qt
