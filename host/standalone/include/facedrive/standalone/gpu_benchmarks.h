#pragma once
/// \file gpu_benchmarks.h
/// The Vulkan evaluator timed as `facedrive bench` reports it: each frame updated,
/// recorded between two device timestamps, submitted and waited for. One face (GpuRig),
/// or many (recorded one by one, or as one GpuBatch).

#include <functional>
#include <vector>

#include <facedrive/runtime/frame_params.h>
#include <facedrive/runtime/rig_runtime.h>
#include <facedrive/standalone/standalone_device.h>
#include <facedrive/vulkan/dispatch_shape.h>

namespace fd::standalone {

/// Per timed frame (after the warm-up frames), in milliseconds.
struct GpuFrameTimes {
    std::vector<double> device;   ///< between the timestamps around the recorded work
    std::vector<double> host;     ///< update (and prepare, for faces), record, submit, wait
    std::vector<double> prepare;  ///< prepareFrames (faces only)
    double createMs = 0.0;        ///< faces: from the evaluator's creation to the tables uploaded
    /// Where createMs went: the evaluator (its pipelines), the faces (GpuRig::create and
    /// registerOutput), the batch (GpuBatch::create and add), the upload (record, submit, wait, release).
    double evaluatorMs = 0.0, facesMs = 0.0, batchMs = 0.0, uploadMs = 0.0;
    vk::DispatchShape shape;  ///< what the device chose
};

/// One face of `rig` writing positions (and normals) into a device-local buffer, frame k
/// taking frames[k % frames.size()]; `warmup` frames first, not timed.
Result<GpuFrameTimes> benchmarkGpuRig(StandaloneDevice& device, const RigTables& rig, const std::vector<FrameParams>& frames, bool normals, int frameCount,
                                      int warmup);

/// `faces` faces of one rig, each with its own output in one vertex buffer; every frame's
/// parameters from `requests(k)` (prepareFrames, timed), then recorded face by face
/// (GpuRig::record; each face with its own tables) or as one batch (GpuBatch; a crowd of
/// one head, its faces sharing the first one's tables: GpuRig::createSharingTables).
Result<GpuFrameTimes> benchmarkGpuFaces(StandaloneDevice& device, const RigRuntime& rig, int faces, bool batched, bool normals,
                                        const std::function<std::vector<FrameRequest>(int frame)>& requests, int frameCount, int warmup);

}  // namespace fd::standalone
