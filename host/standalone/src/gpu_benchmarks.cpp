#include <facedrive/standalone/gpu_benchmarks.h>

#include <volk.h>

#include <chrono>
#include <memory>

#include <facedrive/standalone/device_buffer.h>
#include <facedrive/standalone/timestamp_queries.h>
#include <facedrive/vulkan/gpu_batch.h>

namespace fd::standalone {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/// Records `work` between the two timestamps of `queries` into `cmd`, submits, waits and
/// reads them: the device's milliseconds.
Result<double> timeOnDevice(StandaloneDevice& device, VkCommandBuffer cmd, const TimestampQueries& queries, const std::function<void(VkCommandBuffer)>& work) {
    const VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    vkResetCommandBuffer(cmd, 0);
    vkBeginCommandBuffer(cmd, &begin);
    queries.reset(cmd, 0, 2);
    queries.write(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0);
    work(cmd);
    queries.write(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 1);
    vkEndCommandBuffer(cmd);
    if (auto done = device.submitAndWait(cmd); !done) return done.error();
    uint64_t stamps[2] = {0, 0};
    if (auto read = queries.read(0, 2, stamps, true); !read) return read.error();
    return queries.millisecondsBetween(stamps[0], stamps[1]);
}

/// Records `record` into `cmd` once, submits and waits.
Result<void> runOnce(StandaloneDevice& device, VkCommandBuffer cmd, const std::function<void(VkCommandBuffer)>& record) {
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkResetCommandBuffer(cmd, 0);
    vkBeginCommandBuffer(cmd, &begin);
    record(cmd);
    vkEndCommandBuffer(cmd);
    return device.submitAndWait(cmd);
}

}  // namespace

Result<GpuFrameTimes> benchmarkGpuRig(StandaloneDevice& device, const RigTables& rig, const std::vector<FrameParams>& frames, bool normals, int frameCount,
                                      int warmup) {
    auto evaluator = vk::DeviceEvaluator::create(device.context());
    if (!evaluator) return evaluator.error();
    auto gpu = vk::GpuRig::create(**evaluator, rig, {1, 1});
    if (!gpu) return gpu.error();
    auto out = DeviceBuffer::create(device, 24ull * rig.vertexCount, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, 0,
                                    VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!out) return out.error();
    auto id = (*gpu)->registerOutput({out->buffer(), out->size(), 0, 6, 0, normals ? 3 : -1});
    if (!id) return id.error();
    auto queries = TimestampQueries::create(device, 2);
    if (!queries) return queries.error();
    auto cmd = device.allocateCommandBuffer();
    if (!cmd) return cmd.error();
    if (auto done = runOnce(device, *cmd, [&](VkCommandBuffer c) { (*gpu)->recordUpload(c); }); !done) return done.error();
    (*gpu)->releaseUploadBuffers();
    GpuFrameTimes times;
    times.shape = (*gpu)->dispatchShape();
    for (int k = 0; k < frameCount + warmup; ++k) {
        const auto t0 = Clock::now();
        if (auto updated = (*gpu)->update(0, frames[k % frames.size()]); !updated) return updated.error();
        auto onDevice = timeOnDevice(device, *cmd, *queries, [&](VkCommandBuffer c) { (*gpu)->record(c, 0, *id); });
        if (!onDevice) return onDevice.error();
        if (k < warmup) continue;
        times.host.push_back(msSince(t0));
        times.device.push_back(*onDevice);
    }
    return times;
}

Result<GpuFrameTimes> benchmarkGpuFaces(StandaloneDevice& device, const RigRuntime& rig, int faces, bool batched, bool normals,
                                        const std::function<std::vector<FrameRequest>(int frame)>& requests, int frameCount, int warmup) {
    auto cmd = device.allocateCommandBuffer();
    if (!cmd) return cmd.error();
    auto queries = TimestampQueries::create(device, 2);
    if (!queries) return queries.error();
    GpuFrameTimes times;
    // The faces on the device: one evaluator, N rigs writing into one vertex buffer, and
    // (batched) the batch; timed from the evaluator's creation to the tables' upload done.
    const auto t0 = Clock::now();
    auto evaluator = vk::DeviceEvaluator::create(device.context());
    if (!evaluator) return evaluator.error();
    times.evaluatorMs = msSince(t0);
    std::vector<std::unique_ptr<vk::GpuRig>> rigs;  // before the batch: destroyed after it
    std::vector<vk::OutputId> outputs;
    std::unique_ptr<vk::GpuBatch> batch;
    const uint32_t n = static_cast<uint32_t>(faces);
    auto mark = Clock::now();
    if (batched) {
        auto made = vk::GpuBatch::create(
            **evaluator, {1, n, n * static_cast<uint32_t>(rig.mesh.vertexCount()), n * static_cast<uint32_t>(rig.tables.vertexFans.ring.size())});
        if (!made) return made.error();
        batch = std::move(*made);
    }
    const VkDeviceSize perFace = 24ull * rig.mesh.vertexCount();
    auto vertices = DeviceBuffer::create(device, perFace * faces, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, 0,
                                         VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!vertices) return vertices.error();
    times.batchMs = msSince(mark);
    for (int f = 0; f < faces; ++f) {
        mark = Clock::now();
        // A batch is a crowd of this one head: its faces share the first one's tables.
        auto gpu = batched && f > 0 ? vk::GpuRig::createSharingTables(*rigs[0], {1, 1}) : vk::GpuRig::create(**evaluator, rig.tables, {1, 1});
        if (!gpu) return gpu.error();
        auto output = (*gpu)->registerOutput({vertices->buffer(), vertices->size(), perFace * f, 6, 0, normals ? 3 : -1});
        if (!output) return output.error();
        times.facesMs += msSince(mark);
        mark = Clock::now();
        if (batch)
            if (auto added = batch->add(**gpu, *output); !added) return added.error();
        times.batchMs += msSince(mark);
        rigs.push_back(std::move(*gpu));
        outputs.push_back(*output);
    }
    mark = Clock::now();
    if (auto done = runOnce(device, *cmd,
                            [&](VkCommandBuffer c) {
                                for (auto& gpu : rigs) gpu->recordUpload(c);
                            });
        !done)
        return done.error();
    for (auto& gpu : rigs) gpu->releaseUploadBuffers();
    times.uploadMs = msSince(mark);
    times.createMs = msSince(t0);
    times.shape = (*evaluator)->dispatchShape();

    std::vector<FrameParams> frames;
    for (int k = 0; k < frameCount + warmup; ++k) {
        const auto f0 = Clock::now();
        if (auto ok = prepareFrames(requests(k), frames); !ok) return ok.error();
        const double prepared = msSince(f0);
        for (int f = 0; f < faces; ++f)
            if (auto updated = rigs[f]->update(0, frames[f]); !updated) return updated.error();
        auto onDevice = timeOnDevice(device, *cmd, *queries, [&](VkCommandBuffer c) {
            if (batch) batch->record(c, 0);
            else
                for (int f = 0; f < faces; ++f) rigs[f]->record(c, 0, outputs[f]);
        });
        if (!onDevice) return onDevice.error();
        if (k < warmup) continue;
        times.host.push_back(msSince(f0));
        times.prepare.push_back(prepared);
        times.device.push_back(*onDevice);
    }
    return times;
}

}  // namespace fd::standalone
