#include <facedrive/preview/preview_renderer.h>

#include <volk.h>

#include <cmath>
#include <cstring>
#include <Eigen/Geometry>

#include "preview_frag_spv.h"
#include "preview_vert_spv.h"

namespace fd::vk {
namespace {

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr uint32_t kFloatsPerVertex = 9;  // position, normal, colour

struct PushConstants {
    float viewProjection[16];  // column-major, as GLSL reads it
    float eye[4];
    float light[4];
};


Result<VkDeviceMemory> allocateImageMemory(const StandaloneDevice& device, VkImage image) {
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device.device(), image, &req);
    VkPhysicalDeviceMemoryProperties props;
    vkGetPhysicalDeviceMemoryProperties(device.context().physicalDevice, &props);
    uint32_t type = UINT32_MAX;
    for (uint32_t i = 0; i < props.memoryTypeCount && type == UINT32_MAX; ++i)
        if ((req.memoryTypeBits & (1u << i)) && (props.memoryTypes[i].propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)) type = i;
    for (uint32_t i = 0; i < props.memoryTypeCount && type == UINT32_MAX; ++i)
        if (req.memoryTypeBits & (1u << i)) type = i;
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = type;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    if (VkResult r = vkAllocateMemory(device.device(), &alloc, nullptr, &memory); r != VK_SUCCESS) return vulkanError("vkAllocateMemory", r);
    if (VkResult r = vkBindImageMemory(device.device(), image, memory, 0); r != VK_SUCCESS) {
        vkFreeMemory(device.device(), memory, nullptr);
        return vulkanError("vkBindImageMemory", r);
    }
    return memory;
}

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

Result<std::unique_ptr<PreviewRenderer>> PreviewRenderer::create(StandaloneDevice& device, int width, int height, const Eigen::MatrixX3i& triangles,
                                                                 int vertexCount) {
    if (width < 1 || height < 1 || width > 8192 || height > 8192)
        return makeError(ErrorCode::InvalidInput, "preview size " + std::to_string(width) + "x" + std::to_string(height) + " (1 to 8192 each)");
    std::unique_ptr<PreviewRenderer> r(new PreviewRenderer(device));
    const DeviceContext ctx = device.context();
    auto vk = loadFunctions(ctx.instance, ctx.device, ctx.getInstanceProcAddr);
    if (!vk) return vk.error();
    r->m_vk = *vk;
    r->m_width = width, r->m_height = height, r->m_vertexCount = vertexCount;
    r->m_indexCount = static_cast<uint32_t>(triangles.size());
    constexpr VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    auto vertices = createBuffer(r->m_vk, ctx, std::max<VkDeviceSize>(16, 4ull * kFloatsPerVertex * vertexCount), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, host);
    if (!vertices) return vertices.error();
    r->m_vertices = *vertices;
    auto indices = createBuffer(r->m_vk, ctx, std::max<VkDeviceSize>(16, 4ull * r->m_indexCount), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, host);
    if (!indices) return indices.error();
    r->m_indices = *indices;
    auto* index = static_cast<uint32_t*>(r->m_indices.mapped);
    for (Eigen::Index t = 0; t < triangles.rows(); ++t)
        for (int c = 0; c < 3; ++c) index[3 * t + c] = static_cast<uint32_t>(triangles(t, c));
    auto readback = createBuffer(r->m_vk, ctx, 4ull * width * height, VK_BUFFER_USAGE_TRANSFER_DST_BIT, host);
    if (!readback) return readback.error();
    r->m_readback = *readback;
    if (auto made = r->createTargets(); !made) return made.error();
    if (auto made = r->createPipeline(); !made) return made.error();
    auto cmd = device.allocateCommandBuffer();
    if (!cmd) return cmd.error();
    r->m_cmd = *cmd;
    return r;
}

Result<void> PreviewRenderer::createTargets() {
    const VkDevice dev = m_device.device();
    for (bool depth : {false, true}) {
        VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
        info.imageType = VK_IMAGE_TYPE_2D;
        info.format = depth ? kDepthFormat : kColorFormat;
        info.extent = {static_cast<uint32_t>(m_width), static_cast<uint32_t>(m_height), 1};
        info.mipLevels = info.arrayLayers = 1;
        info.samples = VK_SAMPLE_COUNT_1_BIT;
        info.tiling = VK_IMAGE_TILING_OPTIMAL;
        info.usage = depth ? VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT : VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        VkImage& image = depth ? m_depth : m_color;
        if (VkResult r = vkCreateImage(dev, &info, nullptr, &image); r != VK_SUCCESS) return vulkanError("vkCreateImage", r);
        auto memory = allocateImageMemory(m_device, image);
        if (!memory) return memory.error();
        (depth ? m_depthMemory : m_colorMemory) = *memory;
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = image;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = info.format;
        view.subresourceRange = {static_cast<VkImageAspectFlags>(depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0, 1, 0, 1};
        if (VkResult r = vkCreateImageView(dev, &view, nullptr, depth ? &m_depthView : &m_colorView); r != VK_SUCCESS)
            return vulkanError("vkCreateImageView", r);
    }
    VkAttachmentDescription attachments[2] = {};
    attachments[0].format = kColorFormat;
    attachments[0].samples = VK_SAMPLE_COUNT_1_BIT;
    attachments[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    attachments[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachments[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachments[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    attachments[0].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    attachments[1] = attachments[0];
    attachments[1].format = kDepthFormat;
    attachments[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    const VkAttachmentReference colorRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}, depthRef{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &colorRef;
    subpass.pDepthStencilAttachment = &depthRef;
    // The copy to the read-back buffer waits for the colour writes.
    VkSubpassDependency after{};
    after.srcSubpass = 0;
    after.dstSubpass = VK_SUBPASS_EXTERNAL;
    after.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    after.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    after.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    after.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    VkRenderPassCreateInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    pass.attachmentCount = 2;
    pass.pAttachments = attachments;
    pass.subpassCount = 1;
    pass.pSubpasses = &subpass;
    pass.dependencyCount = 1;
    pass.pDependencies = &after;
    if (VkResult r = vkCreateRenderPass(dev, &pass, nullptr, &m_renderPass); r != VK_SUCCESS) return vulkanError("vkCreateRenderPass", r);
    const VkImageView views[2] = {m_colorView, m_depthView};
    VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fb.renderPass = m_renderPass;
    fb.attachmentCount = 2;
    fb.pAttachments = views;
    fb.width = static_cast<uint32_t>(m_width);
    fb.height = static_cast<uint32_t>(m_height);
    fb.layers = 1;
    if (VkResult r = vkCreateFramebuffer(dev, &fb, nullptr, &m_framebuffer); r != VK_SUCCESS) return vulkanError("vkCreateFramebuffer", r);
    return {};
}

Result<void> PreviewRenderer::createPipeline() {
    const VkDevice dev = m_device.device();
    VkShaderModule modules[2] = {VK_NULL_HANDLE, VK_NULL_HANDLE};
    const std::pair<const uint32_t*, size_t> code[2] = {{fd_spirv_preview_vert, sizeof fd_spirv_preview_vert},
                                                        {fd_spirv_preview_frag, sizeof fd_spirv_preview_frag}};
    Result<void> result;
    for (int s = 0; s < 2 && result; ++s) {
        VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        info.codeSize = code[s].second;
        info.pCode = code[s].first;
        if (VkResult r = vkCreateShaderModule(dev, &info, nullptr, &modules[s]); r != VK_SUCCESS) result = vulkanError("vkCreateShaderModule", r);
    }
    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(PushConstants)};
    VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout.pushConstantRangeCount = 1;
    layout.pPushConstantRanges = &push;
    if (result)
        if (VkResult r = vkCreatePipelineLayout(dev, &layout, nullptr, &m_layout); r != VK_SUCCESS) result = vulkanError("vkCreatePipelineLayout", r);
    if (result) {
        VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}, {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
        stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT, stages[0].module = modules[0], stages[0].pName = "main";
        stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT, stages[1].module = modules[1], stages[1].pName = "main";
        const VkVertexInputBindingDescription binding{0, 4 * kFloatsPerVertex, VK_VERTEX_INPUT_RATE_VERTEX};
        const VkVertexInputAttributeDescription attributes[3] = {
            {0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12}, {2, 0, VK_FORMAT_R32G32B32_SFLOAT, 24}};
        VkPipelineVertexInputStateCreateInfo input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
        input.vertexBindingDescriptionCount = 1;
        input.pVertexBindingDescriptions = &binding;
        input.vertexAttributeDescriptionCount = 3;
        input.pVertexAttributeDescriptions = attributes;
        VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
        assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
        const VkViewport viewport{0, 0, float(m_width), float(m_height), 0, 1};
        const VkRect2D scissor{{0, 0}, {static_cast<uint32_t>(m_width), static_cast<uint32_t>(m_height)}};
        VkPipelineViewportStateCreateInfo viewportState{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
        viewportState.viewportCount = viewportState.scissorCount = 1;
        viewportState.pViewports = &viewport;
        viewportState.pScissors = &scissor;
        VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
        raster.polygonMode = VK_POLYGON_MODE_FILL;
        raster.cullMode = VK_CULL_MODE_NONE;  // open meshes: the inside of the mouth shows through
        raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
        raster.lineWidth = 1.0f;
        VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
        multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
        VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
        depth.depthTestEnable = depth.depthWriteEnable = VK_TRUE;
        depth.depthCompareOp = VK_COMPARE_OP_LESS;
        VkPipelineColorBlendAttachmentState blendAttachment{};
        blendAttachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
        VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
        blend.attachmentCount = 1;
        blend.pAttachments = &blendAttachment;
        VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
        info.stageCount = 2;
        info.pStages = stages;
        info.pVertexInputState = &input;
        info.pInputAssemblyState = &assembly;
        info.pViewportState = &viewportState;
        info.pRasterizationState = &raster;
        info.pMultisampleState = &multisample;
        info.pDepthStencilState = &depth;
        info.pColorBlendState = &blend;
        info.layout = m_layout;
        info.renderPass = m_renderPass;
        if (VkResult r = vkCreateGraphicsPipelines(dev, VK_NULL_HANDLE, 1, &info, nullptr, &m_pipeline); r != VK_SUCCESS)
            result = vulkanError("vkCreateGraphicsPipelines", r);
    }
    for (VkShaderModule m : modules) vkDestroyShaderModule(dev, m, nullptr);
    return result;
}

Result<RgbaImage> PreviewRenderer::render(const float* positions, const float* normals, const float* colors, const PreviewCamera& camera,
                                          const Eigen::Vector3f& background) {
    auto* v = static_cast<float*>(m_vertices.mapped);
    for (int p = 0; p < m_vertexCount; ++p) {
        std::memcpy(v + kFloatsPerVertex * p, positions + 3 * p, 12);
        std::memcpy(v + kFloatsPerVertex * p + 3, normals + 3 * p, 12);
        std::memcpy(v + kFloatsPerVertex * p + 6, colors + 3 * p, 12);
    }
    PushConstants push{};
    std::memcpy(push.viewProjection, camera.viewProjection.data(), sizeof push.viewProjection);  // Eigen is column-major too
    for (int c = 0; c < 3; ++c) push.eye[c] = camera.eye[c], push.light[c] = camera.lightDirection[c];
    push.light[3] = camera.ambient;

    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    if (VkResult r = vkBeginCommandBuffer(m_cmd, &begin); r != VK_SUCCESS) return vulkanError("vkBeginCommandBuffer", r);
    VkClearValue clears[2];
    clears[0].color = {{background.x(), background.y(), background.z(), 1.0f}};
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    pass.renderPass = m_renderPass;
    pass.framebuffer = m_framebuffer;
    pass.renderArea = {{0, 0}, {static_cast<uint32_t>(m_width), static_cast<uint32_t>(m_height)}};
    pass.clearValueCount = 2;
    pass.pClearValues = clears;
    vkCmdBeginRenderPass(m_cmd, &pass, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(m_cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, m_pipeline);
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(m_cmd, 0, 1, &m_vertices.buffer, &offset);
    vkCmdBindIndexBuffer(m_cmd, m_indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdPushConstants(m_cmd, m_layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
    vkCmdDrawIndexed(m_cmd, m_indexCount, 1, 0, 0, 0);
    vkCmdEndRenderPass(m_cmd);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {static_cast<uint32_t>(m_width), static_cast<uint32_t>(m_height), 1};
    vkCmdCopyImageToBuffer(m_cmd, m_color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, m_readback.buffer, 1, &copy);
    VkMemoryBarrier toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(m_cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &toHost, 0, nullptr, 0, nullptr);
    if (VkResult r = vkEndCommandBuffer(m_cmd); r != VK_SUCCESS) return vulkanError("vkEndCommandBuffer", r);
    if (auto done = m_device.submitAndWait(m_cmd); !done) return done.error();
    RgbaImage image;
    image.width = m_width, image.height = m_height;
    image.pixels.resize(4ull * m_width * m_height);
    std::memcpy(image.pixels.data(), m_readback.mapped, image.pixels.size());
    return image;
}

PreviewRenderer::~PreviewRenderer() {
    const VkDevice dev = m_device.device();
    const DeviceContext ctx = m_device.context();
    if (m_pipeline) vkDestroyPipeline(dev, m_pipeline, nullptr);
    if (m_layout) vkDestroyPipelineLayout(dev, m_layout, nullptr);
    if (m_framebuffer) vkDestroyFramebuffer(dev, m_framebuffer, nullptr);
    if (m_renderPass) vkDestroyRenderPass(dev, m_renderPass, nullptr);
    for (VkImageView view : {m_colorView, m_depthView})
        if (view) vkDestroyImageView(dev, view, nullptr);
    for (VkImage image : {m_color, m_depth})
        if (image) vkDestroyImage(dev, image, nullptr);
    for (VkDeviceMemory memory : {m_colorMemory, m_depthMemory})
        if (memory) vkFreeMemory(dev, memory, nullptr);
    if (m_vk.vkDestroyBuffer) {
        destroyBuffer(m_vk, ctx, m_vertices);
        destroyBuffer(m_vk, ctx, m_indices);
        destroyBuffer(m_vk, ctx, m_readback);
    }
}

}  // namespace fd::vk
