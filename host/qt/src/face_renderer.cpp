#include "face_renderer.h"

#include <volk.h>

#include <cstring>

#include <facedrive/preview/preview_colors.h>
#include <facedrive/vulkan/vulkan_result.h>

namespace fd::qt {

Result<std::unique_ptr<FaceRenderer>> FaceRenderer::create(const BorrowedVulkan& vulkan, const RigRuntime& rig) {
    // The draw's Vulkan calls go through volk, loaded from the renderer's own instance and
    // device; facedrive's runtime loads its own table from getInstanceProcAddr.
    if (VkResult r = volkInitialize(); r != VK_SUCCESS) return vk::vulkanError("volkInitialize", r);
    volkLoadInstanceOnly(vulkan.context.instance);
    volkLoadDevice(vulkan.context.device);
    std::unique_ptr<FaceRenderer> f(new FaceRenderer());
    f->m_vulkan = vulkan;
    auto evaluator = vk::DeviceEvaluator::create(vulkan.context);
    if (!evaluator) return evaluator.error();
    f->m_evaluator = std::move(*evaluator);
    auto gpu = vk::GpuRig::create(*f->m_evaluator, rig.tables, {vulkan.framesInFlight, 1});
    if (!gpu) return gpu.error();
    f->m_gpu = std::move(*gpu);

    const size_t v = static_cast<size_t>(rig.mesh.vertexCount());
    const VkDeviceSize vertexBytes = 4ull * preview::kPreviewFloatsPerVertex * v;
    auto vertices = f->makeBuffer(vertexBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    if (!vertices) return vertices.error();
    f->m_vertices = *vertices;
    float* out = static_cast<float*>(f->m_vertices.mapped);
    for (size_t i = 0; i < v; ++i) {
        float* vertex = out + preview::kPreviewFloatsPerVertex * i;
        for (int c = 0; c < 3; ++c) vertex[c] = static_cast<float>(rig.mesh.vertices(static_cast<Eigen::Index>(i), c)), vertex[3 + c] = 0.0f;
        for (int c = 0; c < 3; ++c) vertex[preview::kPreviewColorOffset + c] = preview::kSkin[c];
    }
    f->m_indexCount = static_cast<uint32_t>(3 * rig.mesh.triangleCount());
    auto indices = f->makeBuffer(4ull * f->m_indexCount, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    if (!indices) return indices.error();
    f->m_indices = *indices;
    uint32_t* index = static_cast<uint32_t*>(f->m_indices.mapped);
    for (int t = 0; t < rig.mesh.triangleCount(); ++t)
        for (int c = 0; c < 3; ++c) *index++ = static_cast<uint32_t>(rig.mesh.triangles(t, c));
    vk::OutputBinding binding;
    binding.buffer = f->m_vertices.buffer;
    binding.bufferSize = vertexBytes;
    binding.strideFloats = preview::kPreviewFloatsPerVertex;
    binding.normalOffsetFloats = static_cast<int32_t>(preview::kPreviewNormalOffset);
    auto output = f->m_gpu->registerOutput(binding);  // the consumer: vertex input, the default
    if (!output) return output.error();
    f->m_output = *output;
    auto pipeline = preview::PreviewPipeline::createFor(vulkan.context.device, vulkan.renderPass, vulkan.samples);
    if (!pipeline) return pipeline.error();
    f->m_pipeline = std::move(*pipeline);
    return f;
}

Result<void> FaceRenderer::update(uint32_t slot, const FrameParams& params) { return m_gpu->update(slot, params); }

void FaceRenderer::recordDeformation(VkCommandBuffer cmd, uint32_t slot) {
    if (!m_uploaded) {
        m_gpu->recordUpload(cmd);
        m_uploaded = true;
    }
    m_gpu->record(cmd, slot, m_output);
}

void FaceRenderer::recordDraw(VkCommandBuffer cmd, VkRect2D area, const preview::PreviewCamera& camera) {
    m_pipeline->recordDraw(cmd, area, m_vertices.buffer, m_indices.buffer, m_indexCount, camera);
    VkClearAttachment depth{VK_IMAGE_ASPECT_DEPTH_BIT, 0, {}};
    depth.clearValue.depthStencil = {1.0f, 0};
    const VkClearRect rect{area, 0, 1};
    vkCmdClearAttachments(cmd, 1, &depth, 1, &rect);
}

void FaceRenderer::frameRecorded() {
    // The frame that carried the upload has finished once the renderer reuses its slot.
    if (++m_framesRecorded > m_vulkan.framesInFlight && !m_released) {
        m_gpu->releaseUploadBuffers();
        m_released = true;
    }
}

Result<FaceRenderer::HostBuffer> FaceRenderer::makeBuffer(VkDeviceSize size, VkBufferUsageFlags usage) {
    HostBuffer b;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    if (VkResult r = vkCreateBuffer(m_vulkan.context.device, &info, nullptr, &b.buffer); r != VK_SUCCESS) return vk::vulkanError("vkCreateBuffer", r);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(m_vulkan.context.device, b.buffer, &req);
    VkPhysicalDeviceMemoryProperties props;
    vkGetPhysicalDeviceMemoryProperties(m_vulkan.context.physicalDevice, &props);
    const VkMemoryPropertyFlags want = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    uint32_t type = UINT32_MAX;
    for (uint32_t i = 0; i < props.memoryTypeCount && type == UINT32_MAX; ++i)
        if ((req.memoryTypeBits & (1u << i)) && (props.memoryTypes[i].propertyFlags & want) == want) type = i;
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = type;
    VkResult r = type == UINT32_MAX ? VK_ERROR_FEATURE_NOT_PRESENT : vkAllocateMemory(m_vulkan.context.device, &alloc, nullptr, &b.memory);
    if (r == VK_SUCCESS) r = vkBindBufferMemory(m_vulkan.context.device, b.buffer, b.memory, 0);
    if (r == VK_SUCCESS) r = vkMapMemory(m_vulkan.context.device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped);
    if (r != VK_SUCCESS) {
        destroy(b);
        return vk::vulkanError("a host-visible buffer", r);
    }
    return b;
}

void FaceRenderer::destroy(HostBuffer& b) {
    if (b.buffer) vkDestroyBuffer(m_vulkan.context.device, b.buffer, nullptr);
    if (b.memory) vkFreeMemory(m_vulkan.context.device, b.memory, nullptr);
    b = {};
}

FaceRenderer::~FaceRenderer() {
    if (!m_vulkan.context.device) return;
    vkDeviceWaitIdle(m_vulkan.context.device);  // the frames in flight may still read the buffers
    m_pipeline.reset();
    m_gpu.reset();
    m_evaluator.reset();
    destroy(m_vertices);
    destroy(m_indices);
}

}  // namespace fd::qt
