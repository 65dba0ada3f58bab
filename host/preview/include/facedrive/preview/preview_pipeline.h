#pragma once
/// \file preview_pipeline.h
/// The preview's shading as a graphics pipeline any colour target can use: a render pass
/// (colour and depth, both cleared) and a pipeline that draws interleaved vertices
/// (position, normal, RGB colour: 9 floats) with two-sided diffuse light from the
/// camera. The headless PreviewRenderer and the live window both draw with it.

#include <memory>

#include <Eigen/Core>

#include <facedrive/core/result.h>
#include <facedrive/vulkan/device_context.h>

namespace fd::preview {

struct PreviewCamera;

/// Floats per vertex the pipeline reads, and where each attribute starts.
inline constexpr uint32_t kPreviewFloatsPerVertex = 9;
inline constexpr uint32_t kPreviewNormalOffset = 3, kPreviewColorOffset = 6;
inline constexpr VkFormat kPreviewDepthFormat = VK_FORMAT_D32_SFLOAT;

class PreviewPipeline {
public:
    /// A render pass whose colour attachment has `colourFormat` and ends in
    /// `finalColourLayout` (TRANSFER_SRC to read back, PRESENT_SRC_KHR to present), with
    /// a kPreviewDepthFormat depth attachment; the pipeline (viewport and scissor dynamic).
    static Result<std::unique_ptr<PreviewPipeline>> create(VkDevice device, VkFormat colorFormat, VkImageLayout finalColorLayout);

    /// The pipeline alone, for subpass 0 of a render pass the caller owns (a renderer's
    /// frame: Qt Quick's), with a colour and a depth attachment and `samples` samples;
    /// recordDraw draws into it. renderPass() is then null.
    static Result<std::unique_ptr<PreviewPipeline>> createFor(VkDevice device, VkRenderPass renderPass, VkSampleCountFlagBits samples);
    VkRenderPass renderPass() const { return m_renderPass; }

    /// Records the render pass into `cmd` on `framebuffer` (made for renderPass()):
    /// clears to `background`, draws `indexCount` uint32 indices of `vertices` as seen by
    /// `camera`.
    void record(VkCommandBuffer cmd, VkFramebuffer framebuffer, VkExtent2D extent, VkBuffer vertices, VkBuffer indices, uint32_t indexCount,
                const PreviewCamera& camera, const Eigen::Vector3f& background) const;
    /// Inside a render pass already begun: draws `indexCount` indices of `vertices` into
    /// `area` (viewport and scissor) as seen by `camera`. Clears nothing.
    void recordDraw(VkCommandBuffer cmd, VkRect2D area, VkBuffer vertices, VkBuffer indices, uint32_t indexCount, const PreviewCamera& camera) const;

    ~PreviewPipeline();
    PreviewPipeline(const PreviewPipeline&) = delete;
    PreviewPipeline& operator=(const PreviewPipeline&) = delete;

private:
    explicit PreviewPipeline(VkDevice device) : m_device(device) {}
    Result<void> createRenderPass(VkFormat colorFormat, VkImageLayout finalColorLayout);
    Result<void> createPipeline(VkRenderPass renderPass, VkSampleCountFlagBits samples);
    VkDevice m_device;
    VkRenderPass m_renderPass = VK_NULL_HANDLE;
    VkPipelineLayout m_layout = VK_NULL_HANDLE;
    VkPipeline m_pipeline = VK_NULL_HANDLE;
};

}  // namespace fd::preview
