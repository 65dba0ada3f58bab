#include <facedrive/vulkan/gpu_batch.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "shared_layout.h"

namespace fd::vk {
namespace {

void setAddress(gpu::FdFaceRecord& record, uint32_t which, VkDeviceAddress address) {
    record.address[2 * which] = static_cast<uint32_t>(address);
    record.address[2 * which + 1] = static_cast<uint32_t>(address >> 32);
}

}  // namespace

Result<std::unique_ptr<GpuBatch>> GpuBatch::create(const DeviceEvaluator& evaluator, const GpuBatchLimits& limits) {
    if (!evaluator.supportsBatches())
        return makeError(ErrorCode::Unsupported, "GpuBatch: the device has no buffer device addresses (enable Vulkan 1.2's bufferDeviceAddress "
                                                 "feature and say so in DeviceContext::bufferDeviceAddress)");
    if (limits.framesInFlight == 0 || limits.maxFaces == 0) return makeError(ErrorCode::InvalidInput, "GpuBatch: framesInFlight and maxFaces must be at least 1");
    std::unique_ptr<GpuBatch> b(new GpuBatch(evaluator));
    b->m_limits = limits;
    b->m_faces.reserve(limits.maxFaces);
    b->m_recordStride = sizeof(gpu::FdFaceRecord) * static_cast<VkDeviceSize>(limits.maxFaces);
    const Functions& vk = evaluator.functions();
    const DeviceContext& ctx = evaluator.context();
    const uint32_t slots = limits.framesInFlight;
    auto records = createBuffer(vk, ctx, b->m_recordStride * slots, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (!records) return records.error();
    b->m_records = *records;
    // The normals pass's inputs, per slot at aligned offsets of three buffers.
    const VkDeviceSize align = std::max<VkDeviceSize>(16, evaluator.limits().minStorageBufferOffsetAlignment);
    const auto alignUp = [&](VkDeviceSize bytes) { return (bytes + align - 1) / align * align; };
    b->m_fanOffsetsStride = alignUp(4ull * (static_cast<VkDeviceSize>(limits.maxVertices) + limits.maxFaces));
    b->m_fanRingStride = alignUp(4ull * std::max<uint32_t>(limits.maxFanEntries, 1));
    b->m_deformedStride = alignUp(16ull * std::max<uint32_t>(limits.maxVertices, 1));
    const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    for (auto [buffer, stride] : {std::pair{&b->m_fanOffsets, b->m_fanOffsetsStride}, std::pair{&b->m_fanRing, b->m_fanRingStride},
                                  std::pair{&b->m_deformed, b->m_deformedStride}}) {
        auto made = createBuffer(vk, ctx, stride * slots, usage, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        if (!made) return made.error();
        *buffer = *made;
    }
    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, slots * FD_BATCH_BINDING_COUNT};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = slots;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &poolSize;
    if (VkResult r = vk.vkCreateDescriptorPool(ctx.device, &poolInfo, ctx.allocator, &b->m_pool); r != VK_SUCCESS) return vulkanError("vkCreateDescriptorPool", r);
    const std::vector<VkDescriptorSetLayout> layouts(slots, evaluator.batchSetLayout());
    b->m_sets.resize(slots);
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = b->m_pool;
    alloc.descriptorSetCount = slots;
    alloc.pSetLayouts = layouts.data();
    if (VkResult r = vk.vkAllocateDescriptorSets(ctx.device, &alloc, b->m_sets.data()); r != VK_SUCCESS) return vulkanError("vkAllocateDescriptorSets", r);
    for (uint32_t slot = 0; slot < slots; ++slot) {
        const VkDescriptorBufferInfo infos[FD_BATCH_BINDING_COUNT] = {{b->m_fanOffsets.buffer, slot * b->m_fanOffsetsStride, b->m_fanOffsetsStride},
                                                                      {b->m_fanRing.buffer, slot * b->m_fanRingStride, b->m_fanRingStride},
                                                                      {b->m_deformed.buffer, slot * b->m_deformedStride, b->m_deformedStride}};
        VkWriteDescriptorSet writes[FD_BATCH_BINDING_COUNT];
        for (uint32_t k = 0; k < FD_BATCH_BINDING_COUNT; ++k) {
            writes[k] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            writes[k].dstSet = b->m_sets[slot];
            writes[k].dstBinding = k;
            writes[k].descriptorCount = 1;
            writes[k].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            writes[k].pBufferInfo = &infos[k];
        }
        vk.vkUpdateDescriptorSets(ctx.device, FD_BATCH_BINDING_COUNT, writes, 0, nullptr);
    }
    b->m_slotLayout.assign(slots, 0);
    return b;
}

void GpuBatch::layOut() {
    uint32_t vertices = 0, offsets = 0, ring = 0;
    for (Face& f : m_faces) {
        f.vertexBase = vertices, f.fanOffsetBase = offsets, f.fanRingBase = ring;
        vertices += f.rig->vertexCount();
        offsets += f.rig->vertexCount() + 1;
        ring += f.rig->m_fanRingEntries;
    }
    ++m_layout;
}

Result<void> GpuBatch::add(GpuRig& rig, OutputId output) {
    if (&rig.m_evaluator != &m_evaluator) return makeError(ErrorCode::InvalidInput, "GpuBatch::add: the rig was made against another DeviceEvaluator");
    if (output >= rig.outputCount()) return makeError(ErrorCode::InvalidInput, "GpuBatch::add: output " + std::to_string(output) + " is not registered with the rig");
    if (rig.framesInFlight() < m_limits.framesInFlight)
        return makeError(ErrorCode::InvalidInput, "GpuBatch::add: the rig has " + std::to_string(rig.framesInFlight()) + " frame slots, the batch " +
                                                      std::to_string(m_limits.framesInFlight));
    if (m_faces.size() >= m_limits.maxFaces)
        return makeError(ErrorCode::InvalidInput, "GpuBatch::add: all " + std::to_string(m_limits.maxFaces) + " faces are in the batch (raise GpuBatchLimits::maxFaces)");
    uint64_t vertices = rig.vertexCount(), ring = rig.m_fanRingEntries;
    for (const Face& f : m_faces) vertices += f.rig->vertexCount(), ring += f.rig->m_fanRingEntries;
    // Every face in one dispatch: their workgroups together within the device's limit.
    const DispatchShape shape = m_evaluator.dispatchShape();
    const uint64_t groups = (vertices + shape.workgroupSize - 1) / shape.workgroupSize + m_faces.size() + 1;
    if (groups > m_evaluator.limits().maxComputeWorkGroupCount[0])
        return makeError(ErrorCode::Unsupported, "GpuBatch::add: " + std::to_string(vertices) + " vertices need up to " + std::to_string(groups) +
                                                     " workgroups in one dispatch, the device takes " +
                                                     std::to_string(m_evaluator.limits().maxComputeWorkGroupCount[0]) + " (use two batches)");
    if (vertices > m_limits.maxVertices || ring > m_limits.maxFanEntries)
        return makeError(ErrorCode::InvalidInput, "GpuBatch::add: the faces would have " + std::to_string(vertices) + " vertices and " + std::to_string(ring) +
                                                      " fan entries, the batch holds " + std::to_string(m_limits.maxVertices) + " and " +
                                                      std::to_string(m_limits.maxFanEntries) + " (raise GpuBatchLimits::maxVertices and maxFanEntries)");
    const OutputBinding& o = rig.output(output);
    const VkDeviceSize begin = o.offsetBytes, end = outputEnd(o, rig.vertexCount());
    for (size_t i = 0; i < m_faces.size(); ++i) {
        const Face& f = m_faces[i];
        if (f.rig == &rig && f.output == output) return makeError(ErrorCode::InvalidInput, "GpuBatch::add: the face is in the batch already");
        const OutputBinding& other = f.rig->output(f.output);
        if (other.buffer == o.buffer && begin < outputEnd(other, f.rig->vertexCount()) && other.offsetBytes < end)
            return makeError(ErrorCode::InvalidInput, "GpuBatch::add: the output (bytes " + std::to_string(begin) + " to " + std::to_string(end) +
                                                          ") overlaps that of face " + std::to_string(i) + " (bytes " + std::to_string(other.offsetBytes) +
                                                          " to " + std::to_string(outputEnd(other, f.rig->vertexCount())) + ") in the same buffer");
    }
    VkBufferDeviceAddressInfo info{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
    info.buffer = o.buffer;
    const VkDeviceAddress address = m_evaluator.functions().vkGetBufferDeviceAddress(m_evaluator.context().device, &info);
    if (address == 0) return makeError(ErrorCode::InvalidInput, "GpuBatch::add: the output buffer has no device address (create it with SHADER_DEVICE_ADDRESS usage)");
    m_faces.push_back({&rig, output, address + o.offsetBytes});
    layOut();
    return {};
}

bool GpuBatch::remove(const GpuRig& rig, OutputId output) {
    const auto it = std::find_if(m_faces.begin(), m_faces.end(), [&](const Face& f) { return f.rig == &rig && f.output == output; });
    if (it == m_faces.end()) return false;
    m_faces.erase(it);
    layOut();
    return true;
}

void GpuBatch::record(VkCommandBuffer cmd, uint32_t slot) {
    const Functions& vk = m_evaluator.functions();
    const DispatchShape shape = m_evaluator.dispatchShape();
    const uint32_t perDeformGroup = shape.workgroupSize * shape.verticesPerInvocation;
    auto* records = reinterpret_cast<gpu::FdFaceRecord*>(static_cast<char*>(m_records.mapped) + slot * m_recordStride);
    // The records grouped by deform variant (the pipeline's specialisation), a dispatch each.
    constexpr uint32_t kVariants = DeviceEvaluator::deformVariants();
    uint32_t firstRecord[kVariants + 1] = {}, deformGroups[kVariants] = {};
    uint32_t count = 0, normalsGroups = 0;
    VkPipelineStageFlags consumerStages = 0;
    VkAccessFlags consumerAccess = 0;
    for (uint32_t variant = 0; variant < kVariants; ++variant) {
        firstRecord[variant] = count;
        for (const Face& f : m_faces) {
            GpuRig& rig = *f.rig;
            const uint32_t method = rig.m_slotMethod[rig.m_latestSlot].first;
            if (rig.m_updates == 0 || DeviceEvaluator::deformVariant(method, rig.m_grbfKernel, rig.m_compactBiharmonic) != variant) continue;
            rig.carryLatestInto(slot);
            const OutputBinding& o = rig.output(f.output);
            gpu::FdFaceRecord r{};
            r.firstDeformGroup = deformGroups[variant];
            r.firstNormalsGroup = normalsGroups;
            r.vertexCount = rig.m_vertexCount;
            r.featureCount = rig.m_featureCount;
            r.alpha = rig.m_slotMethod[slot].second;
            r.biharmonicScale = rig.m_biharmonicScale;
            r.outStride = o.strideFloats;
            r.outPosition = o.positionOffsetFloats;
            r.outNormal = o.normalOffsetFloats >= 0 ? static_cast<uint32_t>(o.normalOffsetFloats) : FD_NO_NORMALS;
            for (uint32_t t = 0; t < FD_TABLE_BINDING_COUNT; ++t) setAddress(r, t, rig.m_tables.address + rig.m_ranges[t].offset);
            setAddress(r, FD_ADDRESS_FRAME, rig.m_frames.address + slot * rig.m_frameStride);
            setAddress(r, FD_ADDRESS_KERNEL, rig.m_kernels.address + slot * rig.m_kernelStride);
            setAddress(r, FD_ADDRESS_OUTPUT, f.outputAddress);
            r.vertexBase = f.vertexBase, r.fanOffsetBase = f.fanOffsetBase, r.fanRingBase = f.fanRingBase;
            records[count++] = r;
            deformGroups[variant] += (r.vertexCount + perDeformGroup - 1) / perDeformGroup;
            if (r.outNormal != FD_NO_NORMALS) normalsGroups += (r.vertexCount + shape.workgroupSize - 1) / shape.workgroupSize;
            consumerStages |= o.consumerStage;
            consumerAccess |= o.consumerAccess;
        }
    }
    firstRecord[kVariants] = count;
    if (count == 0) return;
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    // The consumers of the previous frame must be done before the writes (write after read).
    barrier.srcAccessMask = consumerAccess;
    barrier.dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_SHADER_READ_BIT;
    if (m_slotLayout[slot] != m_layout) {
        // Faces came or went: the slot's fan buffers get every face's fans, then the barrier
        // covers the copies too.
        for (const Face& f : m_faces) {
            const GpuRig& rig = *f.rig;
            const VkBufferCopy offsets{rig.m_ranges[FD_BINDING_FAN_OFFSETS].offset, slot * m_fanOffsetsStride + 4ull * f.fanOffsetBase, 4ull * (rig.m_vertexCount + 1)};
            const VkBufferCopy ring{rig.m_ranges[FD_BINDING_FAN_RING].offset, slot * m_fanRingStride + 4ull * f.fanRingBase, 4ull * rig.m_fanRingEntries};
            vk.vkCmdCopyBuffer(cmd, rig.m_tables.buffer, m_fanOffsets.buffer, 1, &offsets);
            if (ring.size) vk.vkCmdCopyBuffer(cmd, rig.m_tables.buffer, m_fanRing.buffer, 1, &ring);
        }
        m_slotLayout[slot] = m_layout;
        consumerStages |= VK_PIPELINE_STAGE_TRANSFER_BIT;
        barrier.srcAccessMask |= VK_ACCESS_TRANSFER_WRITE_BIT;
    }
    vk.vkCmdPipelineBarrier(cmd, consumerStages, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &barrier, 0, nullptr, 0, nullptr);
    consumerStages &= ~VK_PIPELINE_STAGE_TRANSFER_BIT;
    const VkPipelineLayout layout = m_evaluator.batchPipelineLayout();
    vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &m_sets[slot], 0, nullptr);
    const VkDeviceAddress recordsAddress = m_records.address + slot * m_recordStride;
    const auto push = [&](uint32_t first, uint32_t faces) {
        const VkDeviceAddress address = recordsAddress + sizeof(gpu::FdFaceRecord) * static_cast<VkDeviceAddress>(first);
        const gpu::FdBatchPushConstants pc{static_cast<uint32_t>(address), static_cast<uint32_t>(address >> 32), faces, 0};
        vk.vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(pc), &pc);
    };
    for (uint32_t variant = 0; variant < kVariants; ++variant) {
        const uint32_t faces = firstRecord[variant + 1] - firstRecord[variant];
        if (faces == 0) continue;
        push(firstRecord[variant], faces);
        vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, m_evaluator.batchDeformPipeline(variant));
        vk.vkCmdDispatch(cmd, deformGroups[variant], 1, 1);
    }
    if (normalsGroups > 0) {
        VkMemoryBarrier packed{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        packed.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
        packed.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
        vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &packed, 0, nullptr, 0, nullptr);
        push(0, count);
        vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, m_evaluator.batchNormalsPipeline());
        vk.vkCmdDispatch(cmd, normalsGroups, 1, 1);
    }
    barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    barrier.dstAccessMask = consumerAccess;
    vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, consumerStages, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

GpuBatch::~GpuBatch() {
    const Functions& vk = m_evaluator.functions();
    const DeviceContext& ctx = m_evaluator.context();
    if (m_pool) vk.vkDestroyDescriptorPool(ctx.device, m_pool, ctx.allocator);
    for (GpuBuffer* b : {&m_records, &m_fanOffsets, &m_fanRing, &m_deformed}) destroyBuffer(vk, ctx, *b);
}

}  // namespace fd::vk
