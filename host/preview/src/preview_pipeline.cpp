#include <facedrive/preview/preview_pipeline.h>

#include <volk.h>

#include <facedrive/vulkan/vulkan_result.h>

#include <cstring>

#include <facedrive/preview/preview_renderer.h>
#include "preview_frag_spv.h"
#include "preview_vert_spv.h"

namespace fd::preview {
namespace {

struct PushConstants {
    float viewProjection[16];  // column-major, as GLSL reads it
    float eye[4];
    float light[4];
};

}  // namespace

Result<std::unique_ptr<PreviewPipeline>> PreviewPipeline::create(VkDevice device, VkFormat colorFormat, VkImageLayout finalColorLayout) {
    std::unique_ptr<PreviewPipeline> p(new PreviewPipeline(device));
    if (auto made = p->createRenderPass(colorFormat, finalColorLayout); !made) return made.error();
    if (auto made = p->createPipeline(p->m_renderPass, VK_SAMPLE_COUNT_1_BIT); !made) return made.error();
    return p;
}

Result<std::unique_ptr<PreviewPipeline>> PreviewPipeline::createFor(VkDevice device, VkRenderPass renderPass, VkSampleCountFlagBits samples) {
    std::unique_ptr<PreviewPipeline> p(new PreviewPipeline(device));
    if (auto made = p->createPipeline(renderPass, samples); !made) return made.error();
    return p;
}

Result<void> PreviewPipeline::createRenderPass(VkFormat colorFormat, VkImageLayout finalColorLayout) {
    VkAttachmentDescription attachments[2] = {};
    attachments[0].format = colorFormat;
    attachments[0].samples = VK_SAMPLE_COUNT_1_BIT;
    attachments[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    attachments[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachments[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachments[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    attachments[0].finalLayout = finalColorLayout;
    attachments[1] = attachments[0];
    attachments[1].format = kPreviewDepthFormat;
    attachments[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    const VkAttachmentReference colorRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}, depthRef{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &colorRef;
    subpass.pDepthStencilAttachment = &depthRef;
    VkSubpassDependency dependencies[2] = {};
    // Before: the previous frame's use of the targets (a window's image is acquired with a
    // semaphore waited on at colour output; one depth buffer serves every frame).
    dependencies[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    dependencies[0].dstSubpass = 0;
    dependencies[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    dependencies[0].srcAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    dependencies[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT;
    dependencies[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    // After: a copy of the colour (the read-back) waits for its writes.
    dependencies[1].srcSubpass = 0;
    dependencies[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    dependencies[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependencies[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    dependencies[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    dependencies[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    VkRenderPassCreateInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    pass.attachmentCount = 2;
    pass.pAttachments = attachments;
    pass.subpassCount = 1;
    pass.pSubpasses = &subpass;
    pass.dependencyCount = 2;
    pass.pDependencies = dependencies;
    if (VkResult r = vkCreateRenderPass(m_device, &pass, nullptr, &m_renderPass); r != VK_SUCCESS) return vk::vulkanError("vkCreateRenderPass", r);
    return {};
}

Result<void> PreviewPipeline::createPipeline(VkRenderPass renderPass, VkSampleCountFlagBits samples) {
    VkShaderModule modules[2] = {VK_NULL_HANDLE, VK_NULL_HANDLE};
    const std::pair<const uint32_t*, size_t> code[2] = {{fd_spirv_preview_vert, sizeof fd_spirv_preview_vert},
                                                        {fd_spirv_preview_frag, sizeof fd_spirv_preview_frag}};
    Result<void> result;
    for (int s = 0; s < 2 && result; ++s) {
        VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        info.codeSize = code[s].second;
        info.pCode = code[s].first;
        if (VkResult r = vkCreateShaderModule(m_device, &info, nullptr, &modules[s]); r != VK_SUCCESS) result = vk::vulkanError("vkCreateShaderModule", r);
    }
    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(PushConstants)};
    VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout.pushConstantRangeCount = 1;
    layout.pPushConstantRanges = &push;
    if (result)
        if (VkResult r = vkCreatePipelineLayout(m_device, &layout, nullptr, &m_layout); r != VK_SUCCESS) result = vk::vulkanError("vkCreatePipelineLayout", r);
    if (result) {
        VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                                     {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
        stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT, stages[0].module = modules[0], stages[0].pName = "main";
        stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT, stages[1].module = modules[1], stages[1].pName = "main";
        const VkVertexInputBindingDescription binding{0, 4 * kPreviewFloatsPerVertex, VK_VERTEX_INPUT_RATE_VERTEX};
        const VkVertexInputAttributeDescription attributes[3] = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                                                 {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 4 * kPreviewNormalOffset},
                                                                 {2, 0, VK_FORMAT_R32G32B32_SFLOAT, 4 * kPreviewColorOffset}};
        VkPipelineVertexInputStateCreateInfo input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
        input.vertexBindingDescriptionCount = 1;
        input.pVertexBindingDescriptions = &binding;
        input.vertexAttributeDescriptionCount = 3;
        input.pVertexAttributeDescriptions = attributes;
        VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
        assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
        VkPipelineViewportStateCreateInfo viewportState{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
        viewportState.viewportCount = viewportState.scissorCount = 1;
        const VkDynamicState dynamic[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
        VkPipelineDynamicStateCreateInfo dynamicState{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
        dynamicState.dynamicStateCount = 2;
        dynamicState.pDynamicStates = dynamic;
        VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
        raster.polygonMode = VK_POLYGON_MODE_FILL;
        raster.cullMode = VK_CULL_MODE_NONE;  // open meshes: the inside of the mouth shows through
        raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
        raster.lineWidth = 1.0f;
        VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
        multisample.rasterizationSamples = samples;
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
        info.pDynamicState = &dynamicState;
        info.layout = m_layout;
        info.renderPass = renderPass;
        if (VkResult r = vkCreateGraphicsPipelines(m_device, VK_NULL_HANDLE, 1, &info, nullptr, &m_pipeline); r != VK_SUCCESS)
            result = vk::vulkanError("vkCreateGraphicsPipelines", r);
    }
    for (VkShaderModule m : modules) vkDestroyShaderModule(m_device, m, nullptr);
    return result;
}

void PreviewPipeline::record(VkCommandBuffer cmd, VkFramebuffer framebuffer, VkExtent2D extent, VkBuffer vertices, VkBuffer indices, uint32_t indexCount,
                             const PreviewCamera& camera, const Eigen::Vector3f& background) const {
    VkClearValue clears[2];
    clears[0].color = {{background.x(), background.y(), background.z(), 1.0f}};
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    pass.renderPass = m_renderPass;
    pass.framebuffer = framebuffer;
    pass.renderArea = {{0, 0}, extent};
    pass.clearValueCount = 2;
    pass.pClearValues = clears;
    vkCmdBeginRenderPass(cmd, &pass, VK_SUBPASS_CONTENTS_INLINE);
    recordDraw(cmd, {{0, 0}, extent}, vertices, indices, indexCount, camera);
    vkCmdEndRenderPass(cmd);
}

void PreviewPipeline::recordDraw(VkCommandBuffer cmd, VkRect2D area, VkBuffer vertices, VkBuffer indices, uint32_t indexCount,
                                 const PreviewCamera& camera) const {
    PushConstants push{};
    std::memcpy(push.viewProjection, camera.viewProjection.data(), sizeof push.viewProjection);  // Eigen is column-major too
    for (int c = 0; c < 3; ++c) push.eye[c] = camera.eye[c], push.light[c] = camera.lightDirection[c];
    push.light[3] = camera.ambient;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, m_pipeline);
    const VkViewport viewport{float(area.offset.x), float(area.offset.y), float(area.extent.width), float(area.extent.height), 0, 1};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &area);
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(cmd, indices, 0, VK_INDEX_TYPE_UINT32);
    vkCmdPushConstants(cmd, m_layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
    vkCmdDrawIndexed(cmd, indexCount, 1, 0, 0, 0);
}

PreviewPipeline::~PreviewPipeline() {
    if (m_pipeline) vkDestroyPipeline(m_device, m_pipeline, nullptr);
    if (m_layout) vkDestroyPipelineLayout(m_device, m_layout, nullptr);
    if (m_renderPass) vkDestroyRenderPass(m_device, m_renderPass, nullptr);
}

}  // namespace fd::preview
