#include <facedrive/vulkan/gpu_rig.h>

#include <cstddef>
#include <cstring>
#include <string>

#include "shared_layout.h"

#include <facedrive/runtime/rig_runtime.h>

static_assert(fd::kMaxGpuFeatures == FD_MAX_FEATURES, "the engine states the shaders' feature limit");

static_assert(FD_BIHARMONIC_WEIGHTS == fd::kBiharmonicWeightsPerVertex, "shaders/shared_layout.h and facedrive/precompute/biharmonic_weights.h disagree");
static_assert(FD_TABLE_BINDING_COUNT == 8, "GpuRig::m_ranges holds one range per rig table");

namespace fd::vk {
namespace {


VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) { return (value + alignment - 1) / alignment * alignment; }

/// The push constants both passes read: the sizes and where the output's vertices go.
gpu::FdPushConstants outputConstants(uint32_t vertexCount, uint32_t featureCount, const OutputBinding& o, uint32_t baseFloats) {
    gpu::FdPushConstants pc{};
    pc.vertexCount = vertexCount;
    pc.featureCount = featureCount;
    pc.outStride = o.strideFloats;
    pc.outPosition = o.positionOffsetFloats;
    pc.outNormal = o.normalOffsetFloats >= 0 ? static_cast<uint32_t>(o.normalOffsetFloats) : FD_NO_NORMALS;
    pc.outBase = baseFloats;
    return pc;
}

uint32_t methodCode(DeformationMethod m) {
    switch (m) {
        case DeformationMethod::Pbw: return FD_METHOD_PBW;
        case DeformationMethod::Rbf: return FD_METHOD_RBF;
        case DeformationMethod::Grbf: return FD_METHOD_GRBF;
        case DeformationMethod::Biharmonic: return FD_METHOD_BIHARMONIC;
        case DeformationMethod::Hybrid: break;
    }
    return FD_METHOD_HYBRID;
}

}  // namespace

VkDeviceSize outputEnd(const OutputBinding& o, uint32_t vertexCount) {
    const uint32_t last = std::max<uint32_t>(o.positionOffsetFloats + 3, o.normalOffsetFloats >= 0 ? static_cast<uint32_t>(o.normalOffsetFloats) + 3 : 0);
    return o.offsetBytes + 4ull * (static_cast<VkDeviceSize>(std::max<uint32_t>(vertexCount, 1) - 1) * o.strideFloats + last);
}

Result<std::unique_ptr<GpuRig>> GpuRig::create(const DeviceEvaluator& evaluator, const RigTables& rig, const GpuRigLimits& limits) {
    if (limits.framesInFlight == 0 || limits.maxOutputs == 0) return makeError(ErrorCode::InvalidInput, "GpuRig: framesInFlight and maxOutputs must be at least 1");
    if (rig.featureCount > FD_MAX_FEATURES)
        return makeError(ErrorCode::Unsupported, "GpuRig: " + std::to_string(rig.featureCount) + " features, the GPU evaluator takes at most " +
                                                     std::to_string(FD_MAX_FEATURES));
    std::unique_ptr<GpuRig> g(new GpuRig(evaluator));  // its destructor frees whatever was made if a step fails
    const DeviceContext& context = g->m_ctx;
    const Functions& vk = g->m_vk;
    g->m_limits = limits;
    g->m_vertexCount = static_cast<uint32_t>(rig.vertexCount);
    g->m_featureCount = static_cast<uint32_t>(rig.featureCount);
    g->m_grbfKernel = rig.grbfKernel;
    const VkPhysicalDeviceLimits& deviceLimits = evaluator.limits();
    const VkDeviceSize align = std::max<VkDeviceSize>(16, deviceLimits.minStorageBufferOffsetAlignment);

    // Rig tables, one after the other in one buffer, each at an aligned offset.
    std::pair<const void*, size_t> tables[FD_TABLE_BINDING_COUNT] = {
        {rig.restPositions.data(), rig.restPositions.size() * 4}, {rig.pbwFeature.data(), rig.pbwFeature.size() * 4},
        {rig.pbwWeight.data(), rig.pbwWeight.size() * 4},         {rig.grbfDistance.data(), rig.grbfDistance.size() * 4},
        {rig.vertexFans.offsets.data(), rig.vertexFans.offsets.size() * 4}, {rig.vertexFans.ring.data(), rig.vertexFans.ring.size() * 4},
        {rig.biharmonicFeature.data(), rig.biharmonicFeature.size() * 4}, {rig.biharmonicWeight.data(), rig.biharmonicWeight.size() * 4},
    };
    // Compact biharmonic tables take the feature binding, packed, and leave the weights' empty.
    const bool compact = !rig.biharmonicCompact.empty();
    if (compact) {
        tables[FD_BINDING_BIHARMONIC_FEATURE] = {rig.biharmonicCompact.data(), rig.biharmonicCompact.size() * 4};
        tables[FD_BINDING_BIHARMONIC_WEIGHT] = {nullptr, 0};
    }
    g->m_compactBiharmonic = compact;
    g->m_fanRingEntries = static_cast<uint32_t>(rig.vertexFans.ring.size());
    g->m_biharmonicScale = rig.biharmonicWeightScale;
    VkDeviceSize total = 0;
    for (int b = 0; b < FD_TABLE_BINDING_COUNT; ++b) {
        g->m_ranges[b].offset = total;
        g->m_ranges[b].size = std::max<VkDeviceSize>(16, tables[b].second);  // an absent GRBF or biharmonic table still binds
        total = alignUp(total + g->m_ranges[b].size, align);
    }
    auto staging = createBuffer(vk, context, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (!staging) return staging.error();
    g->m_staging = *staging;
    for (int b = 0; b < FD_TABLE_BINDING_COUNT; ++b)
        if (tables[b].second) std::memcpy(static_cast<char*>(g->m_staging.mapped) + g->m_ranges[b].offset, tables[b].first, tables[b].second);
    // TRANSFER_SRC: a batch copies the fan tables into its own buffers.
    auto device = createBuffer(vk, context, total, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, 0,
                               VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!device) return device.error();
    g->m_tables = *device;

    // Frame ring: per slot the frame block and the kernel block (both uniform).
    const VkDeviceSize uniformAlign = std::max<VkDeviceSize>(16, deviceLimits.minUniformBufferOffsetAlignment);
    g->m_frameStride = alignUp(FD_FRAME_BLOCK_FLOATS * 4, uniformAlign);
    auto frames = createBuffer(vk, context, g->m_frameStride * limits.framesInFlight, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                               VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (!frames) return frames.error();
    g->m_frames = *frames;
    std::memset(g->m_frames.mapped, 0, g->m_frames.size);
    g->m_kernelStride = alignUp(FD_KERNEL_BLOCK_FLOATS * 4, uniformAlign);
    auto kernels = createBuffer(vk, context, g->m_kernelStride * limits.framesInFlight, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (!kernels) return kernels.error();
    g->m_kernels = *kernels;
    std::memset(g->m_kernels.mapped, 0, g->m_kernels.size);
    g->m_deformedStride = alignUp(16ull * rig.vertexCount, align);
    auto deformed = createBuffer(vk, context, g->m_deformedStride * limits.framesInFlight, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, 0,
                                 VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!deformed) return deformed.error();
    g->m_deformed = *deformed;
    g->m_frameScratch.resize(static_cast<size_t>(rig.featureCount) * 8);
    g->m_kernelScratch.assign(FD_KERNEL_BLOCK_FLOATS, 0.0f);
    g->m_slotMethod.assign(limits.framesInFlight, {FD_METHOD_HYBRID, 0.5f});
    g->m_slotUpdate.assign(limits.framesInFlight, 0);
    g->m_globalCentres.resize(static_cast<size_t>(rig.featureCount) * 4);
    for (int j = 0; j < rig.featureCount; ++j) {
        for (int c = 0; c < 3; ++c) g->m_globalCentres[4 * j + c] = rig.featureRest[3 * j + c];
        g->m_globalCentres[4 * j + 3] = rig.globalRadiusSquared[j];
    }
    g->m_grbfRadiusSquared = rig.grbfRadiusSquared;
    g->m_hasGrbf = !rig.grbfDistance.empty();
    g->m_hasBiharmonic = !rig.biharmonicWeight.empty() || compact;

    const uint32_t sets = limits.framesInFlight * limits.maxOutputs;
    const VkDescriptorPoolSize poolSizes[2] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, sets * (FD_BINDING_COUNT - 2)},  // all but the frame and kernel blocks
                                               {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, sets * 2}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = sets;
    poolInfo.poolSizeCount = 2;
    poolInfo.pPoolSizes = poolSizes;
    if (VkResult r = vk.vkCreateDescriptorPool(context.device, &poolInfo, context.allocator, &g->m_pool); r != VK_SUCCESS)
        return vulkanError("vkCreateDescriptorPool", r);
    return g;
}

void GpuRig::recordUpload(VkCommandBuffer cmd) const {
    if (!m_staging.buffer) return;
    VkBufferCopy copy{0, 0, m_tables.size};
    m_vk.vkCmdCopyBuffer(cmd, m_staging.buffer, m_tables.buffer, 1, &copy);
    VkBufferMemoryBarrier barrier{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT;  // and a batch's copies of the fans
    barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.buffer = m_tables.buffer;
    barrier.size = VK_WHOLE_SIZE;
    m_vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 1,
                              &barrier, 0, nullptr);
}

void GpuRig::releaseUploadBuffers() { destroyBuffer(m_vk, m_ctx, m_staging); }

Result<OutputId> GpuRig::registerOutput(const OutputBinding& output) {
    if (m_outputs.size() >= m_limits.maxOutputs)
        return makeError(ErrorCode::InvalidInput, "GpuRig: all " + std::to_string(m_limits.maxOutputs) + " outputs are registered (raise GpuRigLimits::maxOutputs)");
    if (output.buffer == VK_NULL_HANDLE || output.offsetBytes % 4 != 0 || output.strideFloats < 3 ||
        output.positionOffsetFloats + 3 > output.strideFloats ||
        (output.normalOffsetFloats >= 0 && static_cast<uint32_t>(output.normalOffsetFloats) + 3 > output.strideFloats))
        return makeError(ErrorCode::InvalidInput, "GpuRig: output binding has a null buffer, an offset that is not a multiple of 4, "
                                                  "or position/normal offsets that do not fit in the stride");
    if (outputEnd(output, m_vertexCount) > output.bufferSize)
        return makeError(ErrorCode::InvalidInput, "GpuRig: the output's " + std::to_string(m_vertexCount) + " vertices end at byte " +
                                                      std::to_string(outputEnd(output, m_vertexCount)) + ", past its buffer's " +
                                                      std::to_string(output.bufferSize) + " bytes");
    const VkDeviceSize align = m_evaluator.limits().minStorageBufferOffsetAlignment;
    Output out;
    out.binding = output;
    const VkDeviceSize boundOffset = output.offsetBytes / align * align;
    out.baseFloats = static_cast<uint32_t>((output.offsetBytes - boundOffset) / 4);

    std::vector<VkDescriptorSetLayout> layouts(m_limits.framesInFlight, m_evaluator.setLayout());
    out.sets.resize(m_limits.framesInFlight);
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = m_pool;
    alloc.descriptorSetCount = m_limits.framesInFlight;
    alloc.pSetLayouts = layouts.data();
    if (VkResult r = m_vk.vkAllocateDescriptorSets(m_ctx.device, &alloc, out.sets.data()); r != VK_SUCCESS)
        return vulkanError("vkAllocateDescriptorSets", r);
    for (uint32_t slot = 0; slot < m_limits.framesInFlight; ++slot) {
        VkDescriptorBufferInfo infos[FD_BINDING_COUNT];
        for (int b = 0; b < FD_TABLE_BINDING_COUNT; ++b) infos[b] = {m_tables.buffer, m_ranges[b].offset, m_ranges[b].size};
        infos[FD_BINDING_FRAME] = {m_frames.buffer, slot * m_frameStride, FD_FRAME_BLOCK_FLOATS * 4};
        infos[FD_BINDING_KERNEL] = {m_kernels.buffer, slot * m_kernelStride, FD_KERNEL_BLOCK_FLOATS * 4};
        infos[FD_BINDING_OUTPUT] = {output.buffer, boundOffset, VK_WHOLE_SIZE};
        infos[FD_BINDING_DEFORMED] = {m_deformed.buffer, slot * m_deformedStride, m_deformedStride};
        VkWriteDescriptorSet writes[FD_BINDING_COUNT];
        for (uint32_t b = 0; b < FD_BINDING_COUNT; ++b) {
            writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            writes[b].dstSet = out.sets[slot];
            writes[b].dstBinding = b;
            writes[b].descriptorCount = 1;
            writes[b].descriptorType = DeviceEvaluator::descriptorType(b);
            writes[b].pBufferInfo = &infos[b];
        }
        m_vk.vkUpdateDescriptorSets(m_ctx.device, FD_BINDING_COUNT, writes, 0, nullptr);
    }
    m_outputs.push_back(std::move(out));
    return static_cast<OutputId>(m_outputs.size() - 1);
}

Result<void> GpuRig::update(uint32_t slot, const FrameParams& frame) {
    const size_t n = m_featureCount;
    if (slot >= m_limits.framesInFlight) return makeError(ErrorCode::InvalidInput, "GpuRig::update: slot " + std::to_string(slot) + " out of range");
    if (frame.displacement.size() != 3 * n || frame.present.size() != n)
        return makeError(ErrorCode::InvalidInput, "GpuRig::update: frame parameters are for " + std::to_string(frame.present.size()) +
                                                      " features, the rig has " + std::to_string(n));
    if ((frame.method == DeformationMethod::Grbf && !m_hasGrbf) || (frame.method == DeformationMethod::Biharmonic && !m_hasBiharmonic))
        return makeError(ErrorCode::Unsupported, std::string("GpuRig::update: the rig tables have no ") + methodName(frame.method) + " table");
    float* f = m_frameScratch.data();
    for (size_t i = 0; i < n; ++i) {
        for (int c = 0; c < 3; ++c) {
            f[4 * i + c] = frame.featurePosition[3 * i + c];
            f[4 * (n + i) + c] = frame.displacement[3 * i + c];
        }
        f[4 * i + 3] = frame.present[i];
    }
    std::memcpy(static_cast<char*>(m_frames.mapped) + slot * m_frameStride, f, m_frameScratch.size() * sizeof(float));
    // The kernel block holds the sum the method needs: global multiquadric or GRBF.
    const bool grbf = frame.method == DeformationMethod::Grbf;
    float* centre = m_kernelScratch.data();
    float* coeff = centre + 4 * FD_MAX_FEATURES;
    const std::vector<float>& c = grbf ? frame.grbfCoeff : frame.globalCoeff;
    for (size_t j = 0; j < n; ++j) {
        for (int k = 0; k < 4; ++k) centre[4 * j + k] = grbf ? 0.0f : m_globalCentres[4 * j + k];
        if (grbf) centre[4 * j + 3] = j < m_grbfRadiusSquared.size() ? m_grbfRadiusSquared[j] : 0.0f;
        for (int k = 0; k < 3; ++k) coeff[4 * j + k] = c[3 * j + k];
    }
    std::memcpy(static_cast<char*>(m_kernels.mapped) + slot * m_kernelStride, m_kernelScratch.data(), m_kernelScratch.size() * sizeof(float));
    m_slotMethod[slot] = {methodCode(frame.method), frame.alpha};
    m_slotUpdate[slot] = ++m_updates;
    m_latestSlot = slot;
    return {};
}

void GpuRig::carryLatestInto(uint32_t slot) {
    if (m_updates == 0 || m_slotUpdate[slot] == m_updates) return;
    // The scratch blocks still hold what the latest update() wrote.
    std::memcpy(static_cast<char*>(m_frames.mapped) + slot * m_frameStride, m_frameScratch.data(), m_frameScratch.size() * sizeof(float));
    std::memcpy(static_cast<char*>(m_kernels.mapped) + slot * m_kernelStride, m_kernelScratch.data(), m_kernelScratch.size() * sizeof(float));
    m_slotMethod[slot] = m_slotMethod[m_latestSlot];
    m_slotUpdate[slot] = m_updates;
}

void GpuRig::record(VkCommandBuffer cmd, uint32_t slot, OutputId id) const {
    const Output& out = m_outputs[id];
    const OutputBinding& o = out.binding;
    const Functions& vk = m_vk;
    VkBufferMemoryBarrier barrier{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
    barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.buffer = o.buffer;
    barrier.offset = o.offsetBytes;
    barrier.size = VK_WHOLE_SIZE;
    // The consumer of the previous frame must be done before the writes (write after read).
    barrier.srcAccessMask = o.consumerAccess;
    barrier.dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_SHADER_READ_BIT;
    vk.vkCmdPipelineBarrier(cmd, o.consumerStage, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 1, &barrier, 0, nullptr);

    const auto [method, alpha] = m_slotMethod[slot];
    gpu::FdPushConstants pc = outputConstants(m_vertexCount, m_featureCount, o, out.baseFloats);
    pc.alpha = alpha;
    pc.biharmonicScale = m_biharmonicScale;
    const DispatchShape shape = m_evaluator.dispatchShape();
    const uint32_t perGroup = shape.workgroupSize * shape.verticesPerInvocation;
    const uint32_t groups = (m_vertexCount + shape.workgroupSize - 1) / shape.workgroupSize;
    const VkPipelineLayout layout = m_evaluator.pipelineLayout();
    vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &out.sets[slot], 0, nullptr);
    vk.vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(pc), &pc);
    vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, m_evaluator.deformPipeline(method, m_grbfKernel, m_compactBiharmonic));
    vk.vkCmdDispatch(cmd, (m_vertexCount + perGroup - 1) / perGroup, 1, 1);
    if (o.normalOffsetFloats >= 0) {
        VkBufferMemoryBarrier packed = barrier;
        packed.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
        packed.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
        packed.buffer = m_deformed.buffer;
        packed.offset = slot * m_deformedStride;
        packed.size = m_deformedStride;
        vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 1, &packed, 0, nullptr);
        vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, m_evaluator.normalsPipeline());
        vk.vkCmdDispatch(cmd, groups, 1, 1);
    }
    barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    barrier.dstAccessMask = o.consumerAccess;
    vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, o.consumerStage, 0, 0, nullptr, 1, &barrier, 0, nullptr);
}

void GpuRig::recordNormalsOf(VkCommandBuffer cmd, uint32_t slot, OutputId id, VkBuffer positions) const {
    const Output& out = m_outputs[id];
    const OutputBinding& o = out.binding;
    const VkBufferCopy copy{0, slot * m_deformedStride, 16ull * m_vertexCount};
    m_vk.vkCmdCopyBuffer(cmd, positions, m_deformed.buffer, 1, &copy);
    VkBufferMemoryBarrier barriers[2] = {{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER}, {VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER}};
    for (auto& b : barriers) b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barriers[0].srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT, barriers[0].dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    barriers[0].buffer = m_deformed.buffer, barriers[0].offset = copy.dstOffset, barriers[0].size = copy.size;
    m_vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 1, &barriers[0], 0, nullptr);
    barriers[1].srcAccessMask = o.consumerAccess, barriers[1].dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    barriers[1].buffer = o.buffer, barriers[1].offset = o.offsetBytes, barriers[1].size = VK_WHOLE_SIZE;
    m_vk.vkCmdPipelineBarrier(cmd, o.consumerStage, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 1, &barriers[1], 0, nullptr);
    const gpu::FdPushConstants pc = outputConstants(m_vertexCount, m_featureCount, o, out.baseFloats);
    const VkPipelineLayout layout = m_evaluator.pipelineLayout();
    m_vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &out.sets[slot], 0, nullptr);
    m_vk.vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(pc), &pc);
    m_vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, m_evaluator.normalsPipeline());
    const uint32_t workgroupSize = m_evaluator.dispatchShape().workgroupSize;
    m_vk.vkCmdDispatch(cmd, (m_vertexCount + workgroupSize - 1) / workgroupSize, 1, 1);
    barriers[1].srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT, barriers[1].dstAccessMask = o.consumerAccess;
    m_vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, o.consumerStage, 0, 0, nullptr, 1, &barriers[1], 0, nullptr);
}

GpuRig::~GpuRig() {
    const VkDevice d = m_ctx.device;
    if (!d) return;
    if (m_pool) m_vk.vkDestroyDescriptorPool(d, m_pool, m_ctx.allocator);
    destroyBuffer(m_vk, m_ctx, m_frames);
    destroyBuffer(m_vk, m_ctx, m_kernels);
    destroyBuffer(m_vk, m_ctx, m_deformed);
    destroyBuffer(m_vk, m_ctx, m_tables);
    destroyBuffer(m_vk, m_ctx, m_staging);
}

}  // namespace fd::vk
