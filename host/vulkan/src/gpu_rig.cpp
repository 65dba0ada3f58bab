#include "gpu_rig_state.h"

#include <cstddef>
#include <cstring>
#include <string>

#include "shared_layout.h"

#include <facedrive/runtime/rig_runtime.h>

static_assert(fd::kMaxGpuFeatures == FD_MAX_FEATURES, "the engine states the shaders' feature limit");

static_assert(FD_BIHARMONIC_WEIGHTS == fd::kBiharmonicWeightsPerVertex, "shaders/shared_layout.h and facedrive/precompute/biharmonic_weights.h disagree");
static_assert(FD_TABLE_BINDING_COUNT == fd::vk::GpuTableCount, "GpuRig::State::ranges holds one range per rig table");
static_assert(FD_BLENDSHAPE_BLOCK == fd::kBlendshapeBlock, "shaders/shared_layout.h and facedrive/runtime/rig_tables.h disagree");
static_assert(FD_MAX_SHAPES <= 4 * FD_MAX_FEATURES, "the weights fit in the kernel block's centers");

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
        case DeformationMethod::Blendshapes: return FD_METHOD_BLENDSHAPES;
        case DeformationMethod::BlendshapesOnly: return FD_METHOD_BLENDSHAPES_ONLY;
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
    if (evaluator.deviceLost()) return evaluator.state().lostError("GpuRig::create");
    if (limits.framesInFlight == 0 || limits.maxOutputs == 0)
        return makeError(ErrorCode::InvalidInput, "GpuRig: framesInFlight and maxOutputs must be at least 1");
    if (rig.featureCount > FD_MAX_FEATURES)
        return makeError(ErrorCode::Unsupported,
                         "GpuRig: " + std::to_string(rig.featureCount) + " features, the GPU evaluator takes at most " + std::to_string(FD_MAX_FEATURES));
    if (rig.blendshapes.shapeCount > FD_MAX_SHAPES)
        return makeError(ErrorCode::Unsupported, "GpuRig: " + std::to_string(rig.blendshapes.shapeCount) + " blendshapes, the GPU evaluator takes at most " +
                                                     std::to_string(FD_MAX_SHAPES));
    std::unique_ptr<GpuRig> rigOnDevice(new GpuRig(evaluator));  // its destructor frees whatever was made if a step fails
    State* g = rigOnDevice->m_state.get();
    const DeviceContext& context = g->ctx;
    const Functions& vk = g->vk;
    g->limits = limits;
    g->vertexCount = static_cast<uint32_t>(rig.vertexCount);
    g->featureCount = static_cast<uint32_t>(rig.featureCount);
    g->grbfKernel = rig.grbfKernel;
    const VkPhysicalDeviceLimits& deviceLimits = evaluator.state().limits;
    const VkDeviceSize align = std::max<VkDeviceSize>(16, deviceLimits.minStorageBufferOffsetAlignment);

    // Rig tables, one after the other in one buffer, each at an aligned offset.
    std::pair<const void*, size_t> tables[FD_TABLE_BINDING_COUNT] = {
        {rig.restPositions.data(), rig.restPositions.size() * 4},
        {rig.pbwFeature.data(), rig.pbwFeature.size() * 4},
        {rig.pbwWeight.data(), rig.pbwWeight.size() * 4},
        {rig.grbfDistance.data(), rig.grbfDistance.size() * 4},
        {rig.vertexFans.offsets.data(), rig.vertexFans.offsets.size() * 4},
        {rig.vertexFans.ring.data(), rig.vertexFans.ring.size() * 4},
        {rig.biharmonicFeature.data(), rig.biharmonicFeature.size() * 4},
        {rig.biharmonicWeight.data(), rig.biharmonicWeight.size() * 4},
        {rig.blendshapes.blockStart.data(), rig.blendshapes.blockStart.size() * 4},
        {rig.blendshapes.entryShape.data(), rig.blendshapes.entryShape.size() * 4},
        {rig.blendshapes.entryDelta.data(), rig.blendshapes.entryDelta.size() * 4},
    };
    // Compact biharmonic tables take the feature binding, packed, and leave the weights' empty.
    const bool compact = !rig.biharmonicCompact.empty();
    if (compact) {
        tables[FD_BINDING_BIHARMONIC_FEATURE] = {rig.biharmonicCompact.data(), rig.biharmonicCompact.size() * 4};
        tables[FD_BINDING_BIHARMONIC_WEIGHT] = {nullptr, 0};
    }
    g->compactBiharmonic = compact;
    g->fanRingEntries = static_cast<uint32_t>(rig.vertexFans.ring.size());
    g->biharmonicScale = rig.biharmonicWeightScale;
    VkDeviceSize total = 0;
    for (int b = 0; b < FD_TABLE_BINDING_COUNT; ++b) {
        g->ranges[b].offset = total;
        g->ranges[b].size = std::max<VkDeviceSize>(16, tables[b].second);  // an absent GRBF or biharmonic table still binds
        total = alignUp(total + g->ranges[b].size, align);
    }
    auto staging =
        createBuffer(vk, context, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (!staging) return staging.error();
    g->staging = *staging;
    for (int b = 0; b < FD_TABLE_BINDING_COUNT; ++b)
        if (tables[b].second) std::memcpy(static_cast<char*>(g->staging.mapped) + g->ranges[b].offset, tables[b].first, tables[b].second);
    // TRANSFER_SRC: a batch copies the fan tables into its own buffers.
    auto device = createBuffer(vk, context, total, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, 0,
                               VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!device) return device.error();
    g->tables = *device;
    g->tablesOwner = std::shared_ptr<GpuBuffer>(new GpuBuffer(*device), [&vk, &context](GpuBuffer* b) {
        destroyBuffer(vk, context, *b);
        delete b;
    });
    g->globalCenters.resize(static_cast<size_t>(rig.featureCount) * 4);
    for (int j = 0; j < rig.featureCount; ++j) {
        for (int c = 0; c < 3; ++c) g->globalCenters[4 * j + c] = rig.featureRest[3 * j + c];
        g->globalCenters[4 * j + 3] = rig.globalRadiusSquared[j];
    }
    g->grbfRadiusSquared = rig.grbfRadiusSquared;
    g->hasGrbf = !rig.grbfDistance.empty();
    g->hasBiharmonic = !rig.biharmonicWeight.empty() || compact;
    g->shapeCount = static_cast<uint32_t>(rig.blendshapes.shapeCount);
    if (auto ring = g->createFrameRing(limits); !ring) return ring.error();
    return rigOnDevice;
}

Result<std::unique_ptr<GpuRig>> GpuRig::createSharingTables(const GpuRig& first, const GpuRigLimits& limits) {
    const State& f = first.state();
    if (f.evaluator.lost) return f.evaluator.lostError("GpuRig::createSharingTables");
    if (limits.framesInFlight == 0 || limits.maxOutputs == 0)
        return makeError(ErrorCode::InvalidInput, "GpuRig: framesInFlight and maxOutputs must be at least 1");
    std::unique_ptr<GpuRig> rigOnDevice(new GpuRig(f.device));
    State* g = rigOnDevice->m_state.get();
    g->limits = limits;
    static_cast<GpuRigTables&>(*g) = f;  // no staging: the first face's upload fills the tables
    if (auto ring = g->createFrameRing(limits); !ring) return ring.error();
    return rigOnDevice;
}

Result<void> GpuRig::State::createFrameRing(const GpuRigLimits& ringLimits) {
    const VkPhysicalDeviceLimits& deviceLimits = evaluator.limits;
    const VkDeviceSize align = std::max<VkDeviceSize>(16, deviceLimits.minStorageBufferOffsetAlignment);
    // Per slot the frame block and the kernel block (both uniform).
    const VkDeviceSize uniformAlign = std::max<VkDeviceSize>(16, deviceLimits.minUniformBufferOffsetAlignment);
    frameStride = alignUp(FD_FRAME_BLOCK_FLOATS * 4, uniformAlign);
    auto frameRing = createBuffer(vk, ctx, frameStride * ringLimits.framesInFlight, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                  VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (!frameRing) return frameRing.error();
    frames = *frameRing;
    std::memset(frames.mapped, 0, frames.size);
    kernelStride = alignUp(FD_KERNEL_BLOCK_FLOATS * 4, uniformAlign);
    auto kernelRing = createBuffer(vk, ctx, kernelStride * ringLimits.framesInFlight, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                   VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (!kernelRing) return kernelRing.error();
    kernels = *kernelRing;
    std::memset(kernels.mapped, 0, kernels.size);
    deformedStride = alignUp(16ull * vertexCount, align);
    auto deformedRing = createBuffer(vk, ctx, deformedStride * ringLimits.framesInFlight, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                     0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!deformedRing) return deformedRing.error();
    deformed = *deformedRing;
    frameScratch.resize(static_cast<size_t>(featureCount) * 8);
    kernelScratch.assign(FD_KERNEL_BLOCK_FLOATS, 0.0f);
    slotMethod.assign(ringLimits.framesInFlight, {FD_METHOD_HYBRID, 0.5f});
    slotUpdate.assign(ringLimits.framesInFlight, 0);

    const uint32_t sets = ringLimits.framesInFlight * ringLimits.maxOutputs;
    const VkDescriptorPoolSize poolSizes[2] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, sets * (FD_BINDING_COUNT - 2)},  // all but the frame and kernel blocks
                                               {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, sets * 2}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = sets;
    poolInfo.poolSizeCount = 2;
    poolInfo.pPoolSizes = poolSizes;
    if (VkResult r = vk.vkCreateDescriptorPool(ctx.device, &poolInfo, ctx.allocator, &pool); r != VK_SUCCESS) return vulkanError("vkCreateDescriptorPool", r);
    return {};
}

GpuRig::GpuRig(const DeviceEvaluator& evaluator) : m_state(std::make_unique<State>(evaluator)) {}
GpuRig::~GpuRig() = default;
uint32_t GpuRig::vertexCount() const { return m_state->vertexCount; }
uint32_t GpuRig::featureCount() const { return m_state->featureCount; }
DispatchShape GpuRig::dispatchShape() const { return m_state->evaluator.shape; }
uint32_t GpuRig::framesInFlight() const { return m_state->limits.framesInFlight; }
const OutputBinding& GpuRig::output(OutputId id) const { return m_state->outputs[id].binding; }
uint32_t GpuRig::outputCount() const { return static_cast<uint32_t>(m_state->outputs.size()); }

void GpuRig::recordUpload(VkCommandBuffer cmd) const {
    const State& st = *m_state;
    if (!st.staging.buffer || st.evaluator.lost) return;
    VkBufferCopy copy{0, 0, st.tables.size};
    st.vk.vkCmdCopyBuffer(cmd, st.staging.buffer, st.tables.buffer, 1, &copy);
    VkBufferMemoryBarrier barrier{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT;  // and a batch's copies of the fans
    barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.buffer = st.tables.buffer;
    barrier.size = VK_WHOLE_SIZE;
    st.vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 1,
                               &barrier, 0, nullptr);
}

void GpuRig::releaseUploadBuffers() { destroyBuffer(m_state->vk, m_state->ctx, m_state->staging); }

Result<OutputId> GpuRig::registerOutput(const OutputBinding& output) {
    State& st = *m_state;
    if (st.evaluator.lost) return st.evaluator.lostError("GpuRig::registerOutput");
    if (st.outputs.size() >= st.limits.maxOutputs)
        return makeError(ErrorCode::InvalidInput,
                         "GpuRig: all " + std::to_string(st.limits.maxOutputs) + " outputs are registered (raise GpuRigLimits::maxOutputs)");
    if (output.buffer == VK_NULL_HANDLE || output.offsetBytes % 4 != 0 || output.strideFloats < 3 || output.positionOffsetFloats + 3 > output.strideFloats ||
        (output.normalOffsetFloats >= 0 && static_cast<uint32_t>(output.normalOffsetFloats) + 3 > output.strideFloats))
        return makeError(ErrorCode::InvalidInput,
                         "GpuRig: output binding has a null buffer, an offset that is not a multiple of 4, "
                         "or position/normal offsets that do not fit in the stride");
    if (outputEnd(output, st.vertexCount) > output.bufferSize)
        return makeError(ErrorCode::InvalidInput, "GpuRig: the output's " + std::to_string(st.vertexCount) + " vertices end at byte " +
                                                      std::to_string(outputEnd(output, st.vertexCount)) + ", past its buffer's " +
                                                      std::to_string(output.bufferSize) + " bytes");
    const VkDeviceSize align = st.evaluator.limits.minStorageBufferOffsetAlignment;
    State::Output out;
    out.binding = output;
    const VkDeviceSize boundOffset = output.offsetBytes / align * align;
    out.baseFloats = static_cast<uint32_t>((output.offsetBytes - boundOffset) / 4);

    std::vector<VkDescriptorSetLayout> layouts(st.limits.framesInFlight, st.evaluator.setLayout);
    out.sets.resize(st.limits.framesInFlight);
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = st.pool;
    alloc.descriptorSetCount = st.limits.framesInFlight;
    alloc.pSetLayouts = layouts.data();
    if (VkResult r = st.vk.vkAllocateDescriptorSets(st.ctx.device, &alloc, out.sets.data()); r != VK_SUCCESS) return vulkanError("vkAllocateDescriptorSets", r);
    for (uint32_t slot = 0; slot < st.limits.framesInFlight; ++slot) {
        VkDescriptorBufferInfo infos[FD_BINDING_COUNT];
        for (int b = 0; b < FD_TABLE_BINDING_COUNT; ++b) infos[b] = {st.tables.buffer, st.ranges[b].offset, st.ranges[b].size};
        infos[FD_BINDING_FRAME] = {st.frames.buffer, slot * st.frameStride, FD_FRAME_BLOCK_FLOATS * 4};
        infos[FD_BINDING_KERNEL] = {st.kernels.buffer, slot * st.kernelStride, FD_KERNEL_BLOCK_FLOATS * 4};
        infos[FD_BINDING_OUTPUT] = {output.buffer, boundOffset, VK_WHOLE_SIZE};
        infos[FD_BINDING_DEFORMED] = {st.deformed.buffer, slot * st.deformedStride, st.deformedStride};
        VkWriteDescriptorSet writes[FD_BINDING_COUNT];
        for (uint32_t b = 0; b < FD_BINDING_COUNT; ++b) {
            writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            writes[b].dstSet = out.sets[slot];
            writes[b].dstBinding = b;
            writes[b].descriptorCount = 1;
            writes[b].descriptorType = DeviceEvaluator::State::descriptorType(b);
            writes[b].pBufferInfo = &infos[b];
        }
        st.vk.vkUpdateDescriptorSets(st.ctx.device, FD_BINDING_COUNT, writes, 0, nullptr);
    }
    st.outputs.push_back(std::move(out));
    return static_cast<OutputId>(st.outputs.size() - 1);
}

Result<void> GpuRig::update(uint32_t slot, const FrameParams& frame) {
    State& st = *m_state;
    if (st.evaluator.lost) return st.evaluator.lostError("GpuRig::update");
    const size_t n = st.featureCount;
    if (slot >= st.limits.framesInFlight) return makeError(ErrorCode::InvalidInput, "GpuRig::update: slot " + std::to_string(slot) + " out of range");
    if (frame.displacement.size() != 3 * n || frame.present.size() != n)
        return makeError(ErrorCode::InvalidInput,
                         "GpuRig::update: frame parameters are for " + std::to_string(frame.present.size()) + " features, the rig has " + std::to_string(n));
    const bool blend = usesBlendshapes(frame.method);
    if ((frame.method == DeformationMethod::Grbf && !st.hasGrbf) ||
        ((frame.method == DeformationMethod::Biharmonic || frame.method == DeformationMethod::Blendshapes) && !st.hasBiharmonic) ||
        (blend && st.shapeCount == 0))
        return makeError(ErrorCode::Unsupported, std::string("GpuRig::update: the rig tables have no ") + methodName(frame.method) + " table");
    if (blend && frame.weights.size() != st.shapeCount)
        return makeError(ErrorCode::InvalidInput, "GpuRig::update: " + std::to_string(frame.weights.size()) + " blendshape weights, the rig has " +
                                                      std::to_string(st.shapeCount) + " shapes");
    float* f = st.frameScratch.data();
    for (size_t i = 0; i < n; ++i) {
        for (int c = 0; c < 3; ++c) {
            f[4 * i + c] = frame.featurePosition[3 * i + c];
            f[4 * (n + i) + c] = frame.displacement[3 * i + c];
        }
        f[4 * i + 3] = frame.present[i];
    }
    std::memcpy(static_cast<char*>(st.frames.mapped) + slot * st.frameStride, f, st.frameScratch.size() * sizeof(float));
    // The kernel block holds what the method sums: the global multiquadric, GRBF, or the
    // blendshapes' weights.
    const bool grbf = frame.method == DeformationMethod::Grbf;
    float* center = st.kernelScratch.data();
    float* coeff = center + 4 * FD_MAX_FEATURES;
    const std::vector<float>& c = grbf ? frame.grbfCoeff : frame.globalCoeff;
    if (blend) {
        std::copy(frame.weights.begin(), frame.weights.end(), center);
    } else {
        for (size_t j = 0; j < n; ++j) {
            for (int k = 0; k < 4; ++k) center[4 * j + k] = grbf ? 0.0f : st.globalCenters[4 * j + k];
            if (grbf) center[4 * j + 3] = j < st.grbfRadiusSquared.size() ? st.grbfRadiusSquared[j] : 0.0f;
            for (int k = 0; k < 3; ++k) coeff[4 * j + k] = c[3 * j + k];
        }
    }
    std::memcpy(static_cast<char*>(st.kernels.mapped) + slot * st.kernelStride, st.kernelScratch.data(), st.kernelScratch.size() * sizeof(float));
    st.slotMethod[slot] = {methodCode(frame.method), frame.alpha};
    st.slotUpdate[slot] = ++st.updates;
    st.latestSlot = slot;
    return {};
}

void GpuRig::State::carryLatestInto(uint32_t slot) {
    if (updates == 0 || slotUpdate[slot] == updates) return;
    // The scratch blocks still hold what the latest update() wrote.
    std::memcpy(static_cast<char*>(frames.mapped) + slot * frameStride, frameScratch.data(), frameScratch.size() * sizeof(float));
    std::memcpy(static_cast<char*>(kernels.mapped) + slot * kernelStride, kernelScratch.data(), kernelScratch.size() * sizeof(float));
    slotMethod[slot] = slotMethod[latestSlot];
    slotUpdate[slot] = updates;
}

void GpuRig::record(VkCommandBuffer cmd, uint32_t slot, OutputId id) const {
    const State& st = *m_state;
    if (st.evaluator.lost) return;
    const State::Output& out = st.outputs[id];
    const OutputBinding& o = out.binding;
    const Functions& vk = st.vk;
    VkBufferMemoryBarrier barrier{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
    barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.buffer = o.buffer;
    barrier.offset = o.offsetBytes;
    barrier.size = VK_WHOLE_SIZE;
    // The consumer of the previous frame must be done before the writes (write after read).
    barrier.srcAccessMask = o.consumerAccess;
    barrier.dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_SHADER_READ_BIT;
    vk.vkCmdPipelineBarrier(cmd, o.consumerStage, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 1, &barrier, 0, nullptr);

    const auto [method, alpha] = st.slotMethod[slot];
    gpu::FdPushConstants pc = outputConstants(st.vertexCount, st.featureCount, o, out.baseFloats);
    pc.alpha = alpha;
    pc.biharmonicScale = st.biharmonicScale;
    const DispatchShape shape = st.evaluator.shape;
    const uint32_t perGroup = shape.workgroupSize * shape.verticesPerInvocation;
    const uint32_t groups = (st.vertexCount + shape.workgroupSize - 1) / shape.workgroupSize;
    const VkPipelineLayout layout = st.evaluator.pipelineLayout;
    vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &out.sets[slot], 0, nullptr);
    vk.vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(pc), &pc);
    vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, st.evaluator.deformPipeline(method, st.grbfKernel, st.compactBiharmonic));
    vk.vkCmdDispatch(cmd, (st.vertexCount + perGroup - 1) / perGroup, 1, 1);
    if (o.normalOffsetFloats >= 0) {
        VkBufferMemoryBarrier packed = barrier;
        packed.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
        packed.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
        packed.buffer = st.deformed.buffer;
        packed.offset = slot * st.deformedStride;
        packed.size = st.deformedStride;
        vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 1, &packed, 0, nullptr);
        vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, st.evaluator.normals);
        vk.vkCmdDispatch(cmd, groups, 1, 1);
    }
    barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    barrier.dstAccessMask = o.consumerAccess;
    vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, o.consumerStage, 0, 0, nullptr, 1, &barrier, 0, nullptr);
}

void GpuRig::recordNormalsOf(VkCommandBuffer cmd, uint32_t slot, OutputId id, VkBuffer positions) const {
    const State& st = *m_state;
    if (st.evaluator.lost) return;
    const State::Output& out = st.outputs[id];
    const OutputBinding& o = out.binding;
    const VkBufferCopy copy{0, slot * st.deformedStride, 16ull * st.vertexCount};
    st.vk.vkCmdCopyBuffer(cmd, positions, st.deformed.buffer, 1, &copy);
    VkBufferMemoryBarrier barriers[2] = {{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER}, {VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER}};
    for (auto& b : barriers) b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barriers[0].srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT, barriers[0].dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    barriers[0].buffer = st.deformed.buffer, barriers[0].offset = copy.dstOffset, barriers[0].size = copy.size;
    st.vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 1, &barriers[0], 0, nullptr);
    barriers[1].srcAccessMask = o.consumerAccess, barriers[1].dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    barriers[1].buffer = o.buffer, barriers[1].offset = o.offsetBytes, barriers[1].size = VK_WHOLE_SIZE;
    st.vk.vkCmdPipelineBarrier(cmd, o.consumerStage, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 1, &barriers[1], 0, nullptr);
    const gpu::FdPushConstants pc = outputConstants(st.vertexCount, st.featureCount, o, out.baseFloats);
    const VkPipelineLayout layout = st.evaluator.pipelineLayout;
    st.vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &out.sets[slot], 0, nullptr);
    st.vk.vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(pc), &pc);
    st.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, st.evaluator.normals);
    const uint32_t workgroupSize = st.evaluator.shape.workgroupSize;
    st.vk.vkCmdDispatch(cmd, (st.vertexCount + workgroupSize - 1) / workgroupSize, 1, 1);
    barriers[1].srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT, barriers[1].dstAccessMask = o.consumerAccess;
    st.vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, o.consumerStage, 0, 0, nullptr, 1, &barriers[1], 0, nullptr);
}

GpuRig::State::~State() {
    const VkDevice d = ctx.device;
    if (!d) return;
    if (pool) vk.vkDestroyDescriptorPool(d, pool, ctx.allocator);
    destroyBuffer(vk, ctx, frames);
    destroyBuffer(vk, ctx, kernels);
    destroyBuffer(vk, ctx, deformed);
    destroyBuffer(vk, ctx, staging);  // `tables`: by tablesOwner, with the last face sharing them
}

}  // namespace fd::vk
