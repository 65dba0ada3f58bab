#include <facedrive/standalone/gpu_evaluator.h>

#include <volk.h>

#include <facedrive/vulkan/vulkan_result.h>

#include <algorithm>

namespace fd::standalone {

Result<std::unique_ptr<GpuEvaluator>> GpuEvaluator::create(StandaloneDevice& device, const RigTables& rig, vk::DispatchShape shape) {
    std::unique_ptr<GpuEvaluator> e(new GpuEvaluator(device));
    const vk::DeviceContext ctx = device.context();
    vk::DeviceEvaluatorOptions options;
    options.verticesPerInvocation = shape.verticesPerInvocation;
    options.workgroupSize = shape.workgroupSize;
    auto evaluator = vk::DeviceEvaluator::create(ctx, options);
    if (!evaluator) return evaluator.error();
    e->m_evaluator = std::move(*evaluator);
    auto gpuRig = vk::GpuRig::create(*e->m_evaluator, rig, {1, 1});
    if (!gpuRig) return gpuRig.error();
    e->m_rig = std::move(*gpuRig);
    auto output = DeviceBuffer::create(device, std::max<VkDeviceSize>(16, 24ull * rig.vertexCount), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
    if (!output) return output.error();
    e->m_output = std::move(*output);
    vk::OutputBinding binding;
    binding.buffer = e->m_output.buffer();
    binding.bufferSize = e->m_output.size();
    binding.strideFloats = 6;
    binding.positionOffsetFloats = 0;
    binding.normalOffsetFloats = 3;
    binding.consumerStage = VK_PIPELINE_STAGE_HOST_BIT;
    binding.consumerAccess = VK_ACCESS_HOST_READ_BIT;
    auto id = e->m_rig->registerOutput(binding);
    if (!id) return id.error();
    e->m_outputId = *id;
    auto cmd = device.allocateCommandBuffer();
    if (!cmd) return cmd.error();
    e->m_cmd = *cmd;

    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkBeginCommandBuffer(e->m_cmd, &begin);
    e->m_rig->recordUpload(e->m_cmd);
    vkEndCommandBuffer(e->m_cmd);
    if (auto done = device.submitAndWait(e->m_cmd); !done) return done.error();
    e->m_rig->releaseUploadBuffers();
    return e;
}

Result<bool> GpuEvaluator::timeVertexWrites() {
    if (m_query) return true;
    auto clock = DeviceClock::of(m_device);
    if (!clock || !clock->calibrated()) return false;
    auto queries = TimestampQueries::create(m_device, 1);
    if (!queries) return queries.error();
    m_query.emplace(std::move(*queries));
    return true;
}

void GpuEvaluator::fillOutput(float value) {
    float* out = static_cast<float*>(m_output.mapped());
    std::fill(out, out + m_output.size() / sizeof(float), value);
}

Result<void> GpuEvaluator::submit() {
    auto done = m_device.submitAndWait(m_cmd);
    if (!done && done.error().vkResult == VK_ERROR_DEVICE_LOST) m_evaluator->markDeviceLost();
    return done;
}

Result<void> GpuEvaluator::evaluate(const FrameParams& frame, float* positions, float* normals) {
    if (auto updated = m_rig->update(0, frame); !updated) return updated.error();
    vkResetCommandBuffer(m_cmd, 0);
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkBeginCommandBuffer(m_cmd, &begin);
    if (m_query) m_query->reset(m_cmd, 0, 1);
    m_rig->record(m_cmd, 0, m_outputId);
    if (m_query) m_query->write(m_cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0);
    vkEndCommandBuffer(m_cmd);
    if (auto done = submit(); !done) return done.error();
    m_written.reset();
    if (m_query) {
        uint64_t ticks = 0;
        if (auto read = m_query->read(0, 1, &ticks, false); !read) return read.error();
        auto written = m_query->clock().toHost(ticks);
        if (!written) return written.error();
        m_written = *written;
    }
    const float* out = mappedOutput();
    for (uint32_t v = 0; v < m_rig->vertexCount(); ++v)
        for (int c = 0; c < 3; ++c) {
            positions[3 * v + c] = out[6 * v + c];
            if (normals) normals[3 * v + c] = out[6 * v + 3 + c];
        }
    return {};
}

Result<void> GpuEvaluator::normalsOf(const float* positions, float* normals) {
    const uint32_t nv = m_rig->vertexCount();
    if (!m_positions.buffer()) {
        auto buffer = DeviceBuffer::create(m_device, std::max<VkDeviceSize>(16, 16ull * nv), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        if (!buffer) return buffer.error();
        m_positions = std::move(*buffer);
    }
    auto* packed = static_cast<float*>(m_positions.mapped());
    for (uint32_t v = 0; v < nv; ++v) packed[4 * v] = positions[3 * v], packed[4 * v + 1] = positions[3 * v + 1], packed[4 * v + 2] = positions[3 * v + 2];
    vkResetCommandBuffer(m_cmd, 0);
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkBeginCommandBuffer(m_cmd, &begin);
    m_rig->recordNormalsOf(m_cmd, 0, m_outputId, m_positions.buffer());
    vkEndCommandBuffer(m_cmd);
    if (auto done = submit(); !done) return done.error();
    const float* out = mappedOutput();
    for (uint32_t v = 0; v < nv; ++v)
        for (int c = 0; c < 3; ++c) normals[3 * v + c] = out[6 * v + 3 + c];
    return {};
}

std::string GpuEvaluator::description() const {
    const vk::DispatchShape shape = m_rig->dispatchShape();
    return "vulkan: " + m_device.deviceName() + (m_device.isCpu() ? " (a CPU device)" : "") + ", workgroups of " + std::to_string(shape.workgroupSize) + " x " +
           std::to_string(shape.verticesPerInvocation) + " vertices";
}

GpuEvaluator::~GpuEvaluator() {
    m_rig.reset();  // before the evaluator it was made against
    m_evaluator.reset();
}

}  // namespace fd::standalone
