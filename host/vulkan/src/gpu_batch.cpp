#include <facedrive/vulkan/gpu_batch.h>

#include "gpu_rig_state.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "shared_layout.h"

namespace fd::vk {

struct GpuBatch::State {
    explicit State(const DeviceEvaluator& e) : evaluator(e.state()) {}
    struct Face {
        GpuRig* rig = nullptr;
        OutputId output = 0;
        VkDeviceAddress outputAddress = 0;
        uint32_t vertexBase = 0, fanOffsetBase = 0, fanRingBase = 0;  // in the batch's own buffers
    };
    /// Places the faces one after the other in the batch's buffers; every slot's fans are then stale.
    void layOut();
    ~State();

    const DeviceEvaluator::State& evaluator;
    GpuBatchLimits limits;
    std::vector<Face> faces;  // reserved to maxFaces: add() does not reallocate
    GpuBuffer records;        // per slot, maxFaces face records
    VkDeviceSize recordStride = 0;
    GpuBuffer fanOffsets, fanRing, deformed;  // per slot, the normals pass's inputs
    VkDeviceSize fanOffsetsStride = 0, fanRingStride = 0, deformedStride = 0;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> sets;  // per slot
    uint64_t layout = 1;                // bumped by every add and remove
    std::vector<uint64_t> slotLayout;   // per slot: the layout its fan buffers hold (0: none)
};

namespace {

void setAddress(gpu::FdFaceRecord& record, uint32_t which, VkDeviceAddress address) {
    record.address[2 * which] = static_cast<uint32_t>(address);
    record.address[2 * which + 1] = static_cast<uint32_t>(address >> 32);
}

}  // namespace

Result<std::unique_ptr<GpuBatch>> GpuBatch::create(const DeviceEvaluator& evaluator, const GpuBatchLimits& limits) {
    if (evaluator.deviceLost()) return evaluator.state().lostError("GpuBatch::create");
    if (!evaluator.supportsBatches())
        return makeError(ErrorCode::Unsupported,
                         "GpuBatch: the device has no buffer device addresses (enable Vulkan 1.2's bufferDeviceAddress "
                         "feature and say so in DeviceContext::bufferDeviceAddress)");
    if (limits.framesInFlight == 0 || limits.maxFaces == 0)
        return makeError(ErrorCode::InvalidInput, "GpuBatch: framesInFlight and maxFaces must be at least 1");
    std::unique_ptr<GpuBatch> batch(new GpuBatch(evaluator));
    State* b = batch->m_state.get();
    b->limits = limits;
    b->faces.reserve(limits.maxFaces);
    b->recordStride = sizeof(gpu::FdFaceRecord) * static_cast<VkDeviceSize>(limits.maxFaces);
    const Functions& vk = evaluator.state().vk;
    const DeviceContext& ctx = evaluator.state().ctx;
    const uint32_t slots = limits.framesInFlight;
    auto records = createBuffer(vk, ctx, b->recordStride * slots, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (!records) return records.error();
    b->records = *records;
    // The normals pass's inputs, per slot at aligned offsets of three buffers.
    const VkDeviceSize align = std::max<VkDeviceSize>(16, evaluator.state().limits.minStorageBufferOffsetAlignment);
    const auto alignUp = [&](VkDeviceSize bytes) { return (bytes + align - 1) / align * align; };
    b->fanOffsetsStride = alignUp(4ull * (static_cast<VkDeviceSize>(limits.maxVertices) + limits.maxFaces));
    b->fanRingStride = alignUp(4ull * std::max<uint32_t>(limits.maxFanEntries, 1));
    b->deformedStride = alignUp(16ull * std::max<uint32_t>(limits.maxVertices, 1));
    const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    for (auto [buffer, stride] :
         {std::pair{&b->fanOffsets, b->fanOffsetsStride}, std::pair{&b->fanRing, b->fanRingStride}, std::pair{&b->deformed, b->deformedStride}}) {
        auto made = createBuffer(vk, ctx, stride * slots, usage, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        if (!made) return made.error();
        *buffer = *made;
    }
    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, slots * FD_BATCH_BINDING_COUNT};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = slots;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &poolSize;
    if (VkResult r = vk.vkCreateDescriptorPool(ctx.device, &poolInfo, ctx.allocator, &b->pool); r != VK_SUCCESS)
        return vulkanError("vkCreateDescriptorPool", r);
    const std::vector<VkDescriptorSetLayout> layouts(slots, evaluator.state().batchSetLayout);
    b->sets.resize(slots);
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = b->pool;
    alloc.descriptorSetCount = slots;
    alloc.pSetLayouts = layouts.data();
    if (VkResult r = vk.vkAllocateDescriptorSets(ctx.device, &alloc, b->sets.data()); r != VK_SUCCESS) return vulkanError("vkAllocateDescriptorSets", r);
    for (uint32_t slot = 0; slot < slots; ++slot) {
        const VkDescriptorBufferInfo infos[FD_BATCH_BINDING_COUNT] = {{b->fanOffsets.buffer, slot * b->fanOffsetsStride, b->fanOffsetsStride},
                                                                      {b->fanRing.buffer, slot * b->fanRingStride, b->fanRingStride},
                                                                      {b->deformed.buffer, slot * b->deformedStride, b->deformedStride}};
        VkWriteDescriptorSet writes[FD_BATCH_BINDING_COUNT];
        for (uint32_t k = 0; k < FD_BATCH_BINDING_COUNT; ++k) {
            writes[k] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            writes[k].dstSet = b->sets[slot];
            writes[k].dstBinding = k;
            writes[k].descriptorCount = 1;
            writes[k].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            writes[k].pBufferInfo = &infos[k];
        }
        vk.vkUpdateDescriptorSets(ctx.device, FD_BATCH_BINDING_COUNT, writes, 0, nullptr);
    }
    b->slotLayout.assign(slots, 0);
    return batch;
}

GpuBatch::GpuBatch(const DeviceEvaluator& evaluator) : m_state(std::make_unique<State>(evaluator)) {}
GpuBatch::~GpuBatch() = default;
uint32_t GpuBatch::faceCount() const { return static_cast<uint32_t>(m_state->faces.size()); }
uint32_t GpuBatch::framesInFlight() const { return m_state->limits.framesInFlight; }

void GpuBatch::State::layOut() {
    uint32_t vertices = 0, offsets = 0, ring = 0;
    for (State::Face& f : faces) {
        f.vertexBase = vertices, f.fanOffsetBase = offsets, f.fanRingBase = ring;
        vertices += f.rig->vertexCount();
        offsets += f.rig->vertexCount() + 1;
        ring += f.rig->state().fanRingEntries;
    }
    ++layout;
}

Result<void> GpuBatch::add(GpuRig& rig, OutputId output) {
    State& st = *m_state;
    if (st.evaluator.lost) return st.evaluator.lostError("GpuBatch::add");
    if (&rig.state().evaluator != &st.evaluator) return makeError(ErrorCode::InvalidInput, "GpuBatch::add: the rig was made against another DeviceEvaluator");
    if (output >= rig.outputCount())
        return makeError(ErrorCode::InvalidInput, "GpuBatch::add: output " + std::to_string(output) + " is not registered with the rig");
    if (rig.framesInFlight() < st.limits.framesInFlight)
        return makeError(ErrorCode::InvalidInput, "GpuBatch::add: the rig has " + std::to_string(rig.framesInFlight()) + " frame slots, the batch " +
                                                      std::to_string(st.limits.framesInFlight));
    if (st.faces.size() >= st.limits.maxFaces)
        return makeError(ErrorCode::InvalidInput,
                         "GpuBatch::add: all " + std::to_string(st.limits.maxFaces) + " faces are in the batch (raise GpuBatchLimits::maxFaces)");
    uint64_t vertices = rig.vertexCount(), ring = rig.state().fanRingEntries;
    for (const State::Face& f : st.faces) vertices += f.rig->vertexCount(), ring += f.rig->state().fanRingEntries;
    // Every face in one dispatch: their workgroups together within the device's limit.
    const DispatchShape shape = st.evaluator.shape;
    const uint64_t groups = (vertices + shape.workgroupSize - 1) / shape.workgroupSize + st.faces.size() + 1;
    if (groups > st.evaluator.limits.maxComputeWorkGroupCount[0])
        return makeError(ErrorCode::Unsupported, "GpuBatch::add: " + std::to_string(vertices) + " vertices need up to " + std::to_string(groups) +
                                                     " workgroups in one dispatch, the device takes " +
                                                     std::to_string(st.evaluator.limits.maxComputeWorkGroupCount[0]) + " (use two batches)");
    if (vertices > st.limits.maxVertices || ring > st.limits.maxFanEntries)
        return makeError(ErrorCode::InvalidInput, "GpuBatch::add: the faces would have " + std::to_string(vertices) + " vertices and " + std::to_string(ring) +
                                                      " fan entries, the batch holds " + std::to_string(st.limits.maxVertices) + " and " +
                                                      std::to_string(st.limits.maxFanEntries) + " (raise GpuBatchLimits::maxVertices and maxFanEntries)");
    const OutputBinding& o = rig.output(output);
    const VkDeviceSize begin = o.offsetBytes, end = outputEnd(o, rig.vertexCount());
    for (size_t i = 0; i < st.faces.size(); ++i) {
        const State::Face& f = st.faces[i];
        if (f.rig == &rig && f.output == output) return makeError(ErrorCode::InvalidInput, "GpuBatch::add: the face is in the batch already");
        const OutputBinding& other = f.rig->output(f.output);
        if (other.buffer == o.buffer && begin < outputEnd(other, f.rig->vertexCount()) && other.offsetBytes < end)
            return makeError(ErrorCode::InvalidInput, "GpuBatch::add: the output (bytes " + std::to_string(begin) + " to " + std::to_string(end) +
                                                          ") overlaps that of face " + std::to_string(i) + " (bytes " + std::to_string(other.offsetBytes) +
                                                          " to " + std::to_string(outputEnd(other, f.rig->vertexCount())) + ") in the same buffer");
    }
    VkBufferDeviceAddressInfo info{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
    info.buffer = o.buffer;
    const VkDeviceAddress address = st.evaluator.vk.vkGetBufferDeviceAddress(st.evaluator.ctx.device, &info);
    if (address == 0)
        return makeError(ErrorCode::InvalidInput, "GpuBatch::add: the output buffer has no device address (create it with SHADER_DEVICE_ADDRESS usage)");
    st.faces.push_back({&rig, output, address + o.offsetBytes});
    st.layOut();
    return {};
}

bool GpuBatch::remove(const GpuRig& rig, OutputId output) {
    State& st = *m_state;
    const auto it = std::find_if(st.faces.begin(), st.faces.end(), [&](const State::Face& f) { return f.rig == &rig && f.output == output; });
    if (it == st.faces.end()) return false;
    st.faces.erase(it);
    st.layOut();
    return true;
}

void GpuBatch::record(VkCommandBuffer cmd, uint32_t slot) {
    State& st = *m_state;
    if (st.evaluator.lost) return;
    const Functions& vk = st.evaluator.vk;
    const DispatchShape shape = st.evaluator.shape;
    const uint32_t perDeformGroup = shape.workgroupSize * shape.verticesPerInvocation;
    auto* records = reinterpret_cast<gpu::FdFaceRecord*>(static_cast<char*>(st.records.mapped) + slot * st.recordStride);
    // The records grouped by deform variant (the pipeline's specialisation), a dispatch each.
    constexpr uint32_t kVariants = DeviceEvaluator::State::kVariantCount;
    uint32_t firstRecord[kVariants + 1] = {}, deformGroups[kVariants] = {};
    uint32_t count = 0, normalsGroups = 0;
    VkPipelineStageFlags consumerStages = 0;
    VkAccessFlags consumerAccess = 0;
    for (uint32_t variant = 0; variant < kVariants; ++variant) {
        firstRecord[variant] = count;
        for (const State::Face& f : st.faces) {
            GpuRig& rig = *f.rig;
            GpuRig::State& rs = rig.state();
            const uint32_t method = rs.slotMethod[rs.latestSlot].first;
            if (rs.updates == 0 || DeviceEvaluator::State::deformVariant(method, rs.grbfKernel, rs.compactBiharmonic) != variant) continue;
            rs.carryLatestInto(slot);
            const OutputBinding& o = rig.output(f.output);
            gpu::FdFaceRecord r{};
            r.firstDeformGroup = deformGroups[variant];
            r.firstNormalsGroup = normalsGroups;
            r.vertexCount = rs.vertexCount;
            r.featureCount = rs.featureCount;
            r.alpha = rs.slotMethod[slot].second;
            r.biharmonicScale = rs.biharmonicScale;
            r.shapeCount = rs.shapeCount;
            r.outStride = o.strideFloats;
            r.outPosition = o.positionOffsetFloats;
            r.outNormal = o.normalOffsetFloats >= 0 ? static_cast<uint32_t>(o.normalOffsetFloats) : FD_NO_NORMALS;
            for (uint32_t t = 0; t < FD_TABLE_BINDING_COUNT; ++t) setAddress(r, t, rs.tables.address + rs.ranges[t].offset);
            setAddress(r, FD_ADDRESS_FRAME, rs.frames.address + slot * rs.frameStride);
            setAddress(r, FD_ADDRESS_KERNEL, rs.kernels.address + slot * rs.kernelStride);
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
    if (st.slotLayout[slot] != st.layout) {
        // Faces came or went: the slot's fan buffers get every face's fans, then the barrier
        // covers the copies too.
        for (const State::Face& f : st.faces) {
            const GpuRig::State& rs = f.rig->state();
            const VkBufferCopy offsets{rs.ranges[FD_BINDING_FAN_OFFSETS].offset, slot * st.fanOffsetsStride + 4ull * f.fanOffsetBase,
                                       4ull * (rs.vertexCount + 1)};
            const VkBufferCopy ring{rs.ranges[FD_BINDING_FAN_RING].offset, slot * st.fanRingStride + 4ull * f.fanRingBase, 4ull * rs.fanRingEntries};
            vk.vkCmdCopyBuffer(cmd, rs.tables.buffer, st.fanOffsets.buffer, 1, &offsets);
            if (ring.size) vk.vkCmdCopyBuffer(cmd, rs.tables.buffer, st.fanRing.buffer, 1, &ring);
        }
        st.slotLayout[slot] = st.layout;
        consumerStages |= VK_PIPELINE_STAGE_TRANSFER_BIT;
        barrier.srcAccessMask |= VK_ACCESS_TRANSFER_WRITE_BIT;
    }
    vk.vkCmdPipelineBarrier(cmd, consumerStages, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &barrier, 0, nullptr, 0, nullptr);
    consumerStages &= ~VK_PIPELINE_STAGE_TRANSFER_BIT;
    const VkPipelineLayout layout = st.evaluator.batchLayout;
    vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &st.sets[slot], 0, nullptr);
    const VkDeviceAddress recordsAddress = st.records.address + slot * st.recordStride;
    const auto push = [&](uint32_t first, uint32_t faces) {
        const VkDeviceAddress address = recordsAddress + sizeof(gpu::FdFaceRecord) * static_cast<VkDeviceAddress>(first);
        const gpu::FdBatchPushConstants pc{static_cast<uint32_t>(address), static_cast<uint32_t>(address >> 32), faces, 0};
        vk.vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(pc), &pc);
    };
    for (uint32_t variant = 0; variant < kVariants; ++variant) {
        const uint32_t faces = firstRecord[variant + 1] - firstRecord[variant];
        if (faces == 0) continue;
        push(firstRecord[variant], faces);
        vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, st.evaluator.batchDeform[variant]);
        vk.vkCmdDispatch(cmd, deformGroups[variant], 1, 1);
    }
    if (normalsGroups > 0) {
        VkMemoryBarrier packed{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        packed.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
        packed.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
        vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &packed, 0, nullptr, 0, nullptr);
        push(0, count);
        vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, st.evaluator.batchNormals);
        vk.vkCmdDispatch(cmd, normalsGroups, 1, 1);
    }
    barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    barrier.dstAccessMask = consumerAccess;
    vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, consumerStages, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

GpuBatch::State::~State() {
    const Functions& vk = evaluator.vk;
    const DeviceContext& ctx = evaluator.ctx;
    if (pool) vk.vkDestroyDescriptorPool(ctx.device, pool, ctx.allocator);
    for (GpuBuffer* b : {&records, &fanOffsets, &fanRing, &deformed}) destroyBuffer(vk, ctx, *b);
}

}  // namespace fd::vk
