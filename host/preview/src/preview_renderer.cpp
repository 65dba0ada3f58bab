#include <facedrive/preview/preview_renderer.h>

#include <volk.h>

#include <facedrive/vulkan/vulkan_result.h>

#include <cmath>
#include <cstring>
#include <Eigen/Geometry>

namespace fd::preview {
namespace {

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;

}  // namespace

PreviewCamera lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, float fovY, float aspect, float near, float far) {
    const Eigen::Vector3f forward = (target - eye).normalized();
    Eigen::Vector3f up = Eigen::Vector3f::UnitY();
    if (std::abs(forward.dot(up)) > 0.999f) up = Eigen::Vector3f::UnitZ();
    const Eigen::Vector3f right = forward.cross(up).normalized(), down = forward.cross(right);
    Eigen::Matrix4f view = Eigen::Matrix4f::Identity();  // camera space: x right, y down, z forward (Vulkan's)
    view.block<1, 3>(0, 0) = right.transpose(), view(0, 3) = -right.dot(eye);
    view.block<1, 3>(1, 0) = down.transpose(), view(1, 3) = -down.dot(eye);
    view.block<1, 3>(2, 0) = forward.transpose(), view(2, 3) = -forward.dot(eye);
    const float f = 1.0f / std::tan(fovY / 2);
    Eigen::Matrix4f projection = Eigen::Matrix4f::Zero();
    projection(0, 0) = f / aspect;
    projection(1, 1) = f;
    projection(2, 2) = far / (far - near);
    projection(2, 3) = -far * near / (far - near);
    projection(3, 2) = 1.0f;
    PreviewCamera camera;
    camera.viewProjection = projection * view;
    camera.eye = eye;
    camera.lightDirection = (0.8f * (eye - target).normalized() - 0.5f * down + 0.3f * right).normalized();
    return camera;
}

Result<std::unique_ptr<PreviewRenderer>> PreviewRenderer::create(standalone::StandaloneDevice& device, int width, int height, const Eigen::MatrixX3i& triangles,
                                                                 int vertexCount) {
    if (width < 1 || height < 1 || width > 8192 || height > 8192)
        return makeError(ErrorCode::InvalidInput, "preview size " + std::to_string(width) + "x" + std::to_string(height) + " (1 to 8192 each)");
    std::unique_ptr<PreviewRenderer> r(new PreviewRenderer(device));
    const vk::DeviceContext ctx = device.context();
    r->m_width = width, r->m_height = height, r->m_vertexCount = vertexCount;
    r->m_indexCount = static_cast<uint32_t>(triangles.size());
    constexpr VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    auto vertices = standalone::DeviceBuffer::create(device, std::max<VkDeviceSize>(16, 4ull * kPreviewFloatsPerVertex * vertexCount),
                                                     VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, host);
    if (!vertices) return vertices.error();
    r->m_vertices = std::move(*vertices);
    auto indices = standalone::DeviceBuffer::create(device, std::max<VkDeviceSize>(16, 4ull * r->m_indexCount), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, host);
    if (!indices) return indices.error();
    r->m_indices = std::move(*indices);
    auto* index = static_cast<uint32_t*>(r->m_indices.mapped());
    for (Eigen::Index t = 0; t < triangles.rows(); ++t)
        for (int c = 0; c < 3; ++c) index[3 * t + c] = static_cast<uint32_t>(triangles(t, c));
    auto readback = standalone::DeviceBuffer::create(device, 4ull * width * height, VK_BUFFER_USAGE_TRANSFER_DST_BIT, host);
    if (!readback) return readback.error();
    r->m_readback = std::move(*readback);
    auto pipeline = PreviewPipeline::create(device.device(), kColorFormat, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    if (!pipeline) return pipeline.error();
    r->m_pipeline = std::move(*pipeline);
    if (auto made = r->createTargets(); !made) return made.error();
    auto cmd = device.allocateCommandBuffer();
    if (!cmd) return cmd.error();
    r->m_cmd = *cmd;
    return r;
}

Result<void> PreviewRenderer::createTargets() {
    const vk::DeviceContext ctx = m_device.context();
    const auto w = static_cast<uint32_t>(m_width), h = static_cast<uint32_t>(m_height);
    auto color = createDeviceImage(ctx, kColorFormat, w, h, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
    if (!color) return color.error();
    m_color = *color;
    auto depth = createDeviceImage(ctx, kPreviewDepthFormat, w, h, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
    if (!depth) return depth.error();
    m_depth = *depth;
    const VkImageView views[2] = {m_color.view, m_depth.view};
    VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fb.renderPass = m_pipeline->renderPass();
    fb.attachmentCount = 2;
    fb.pAttachments = views;
    fb.width = w;
    fb.height = h;
    fb.layers = 1;
    if (VkResult r = vkCreateFramebuffer(ctx.device, &fb, nullptr, &m_framebuffer); r != VK_SUCCESS) return vk::vulkanError("vkCreateFramebuffer", r);
    return {};
}

Result<RgbaImage> PreviewRenderer::render(const float* positions, const float* normals, const float* colors, const PreviewCamera& camera,
                                          const Eigen::Vector3f& background) {
    auto* v = static_cast<float*>(m_vertices.mapped());
    for (int p = 0; p < m_vertexCount; ++p) {
        std::memcpy(v + kPreviewFloatsPerVertex * p, positions + 3 * p, 12);
        std::memcpy(v + kPreviewFloatsPerVertex * p + kPreviewNormalOffset, normals + 3 * p, 12);
        std::memcpy(v + kPreviewFloatsPerVertex * p + kPreviewColorOffset, colors + 3 * p, 12);
    }
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    if (VkResult r = vkBeginCommandBuffer(m_cmd, &begin); r != VK_SUCCESS) return vk::vulkanError("vkBeginCommandBuffer", r);
    const VkExtent2D extent{static_cast<uint32_t>(m_width), static_cast<uint32_t>(m_height)};
    m_pipeline->record(m_cmd, m_framebuffer, extent, m_vertices.buffer(), m_indices.buffer(), m_indexCount, camera, background);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {static_cast<uint32_t>(m_width), static_cast<uint32_t>(m_height), 1};
    vkCmdCopyImageToBuffer(m_cmd, m_color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, m_readback.buffer(), 1, &copy);
    VkMemoryBarrier toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(m_cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &toHost, 0, nullptr, 0, nullptr);
    if (VkResult r = vkEndCommandBuffer(m_cmd); r != VK_SUCCESS) return vk::vulkanError("vkEndCommandBuffer", r);
    if (auto done = m_device.submitAndWait(m_cmd); !done) return done.error();
    RgbaImage image;
    image.width = m_width, image.height = m_height;
    image.pixels.resize(4ull * m_width * m_height);
    std::memcpy(image.pixels.data(), m_readback.mapped(), image.pixels.size());
    return image;
}

PreviewRenderer::~PreviewRenderer() {
    const VkDevice dev = m_device.device();
    if (m_framebuffer) vkDestroyFramebuffer(dev, m_framebuffer, nullptr);
    destroyDeviceImage(dev, m_color);
    destroyDeviceImage(dev, m_depth);
}

}  // namespace fd::preview
