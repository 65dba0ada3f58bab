#pragma once
/// \file gpu_rig.h
/// One face on the device: a rig's tables, its frame ring and its outputs, made against
/// the device's DeviceEvaluator (which holds the pipelines). Embeddable in a renderer's
/// frame: it records into the caller's command buffers and writes into the caller's
/// vertex buffers, and never submits, waits or allocates while recording. Many faces
/// are recorded together by a GpuBatch (facedrive/vulkan/gpu_batch.h).

#include <cstdint>
#include <memory>

#include <facedrive/runtime/frame_params.h>
#include <facedrive/runtime/rig_tables.h>
#include <facedrive/vulkan/device_evaluator.h>

namespace fd::vk {

/// Where a rig's deformed vertices go inside a buffer the caller owns (created with
/// VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, and VERTEX_BUFFER_BIT to draw from it).
struct OutputBinding {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize bufferSize = 0;   ///< the buffer's size in bytes: the vertices must fit
    VkDeviceSize offsetBytes = 0;  ///< where vertex 0 starts (a multiple of 4)
    uint32_t strideFloats = 3;     ///< floats per interleaved vertex
    uint32_t positionOffsetFloats = 0;
    int32_t normalOffsetFloats = -1;  ///< -1: no normals
    /// Who reads the results after record(): made visible to this stage and access.
    VkPipelineStageFlags consumerStage = VK_PIPELINE_STAGE_VERTEX_INPUT_BIT;
    VkAccessFlags consumerAccess = VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT;
};

/// The byte after the last float the output's `vertexCount` vertices take.
VkDeviceSize outputEnd(const OutputBinding& output, uint32_t vertexCount);

/// Handle of a registered output.
using OutputId = uint32_t;

/// Sizes fixed at creation.
struct GpuRigLimits {
    uint32_t framesInFlight = 2;  ///< ring of frame-parameter slots
    uint32_t maxOutputs = 4;      ///< outputs that may be registered
};

/// A rig's tables on the device and its frame ring.
class GpuRig {
public:
    /// Creates buffers (rig tables staged for upload) and a descriptor pool; compiles
    /// nothing. `evaluator` must outlive the rig. On failure returns an error and leaves
    /// nothing allocated.
    static Result<std::unique_ptr<GpuRig>> create(const DeviceEvaluator& evaluator, const RigTables& rig, const GpuRigLimits& limits = {});
    /// Another face of `first`'s rig (a crowd of one head): it shares first's tables on the
    /// device, uploaded once by first's recordUpload (its own records nothing), and has its
    /// own frame ring, outputs and descriptor sets; creating it allocates a few small
    /// buffers and copies nothing to the device. The tables live while any face sharing
    /// them does, so `first` may go before it.
    static Result<std::unique_ptr<GpuRig>> createSharingTables(const GpuRig& first, const GpuRigLimits& limits = {});

    /// Contract: records the one-time copy of the rig tables (transfer, then a barrier
    /// to compute reads and to a batch's copies) into `cmd`; call once, before the first
    /// record() or batch record().
    void recordUpload(VkCommandBuffer cmd) const;

    /// Frees the staging memory; call once the upload's submission has completed.
    void releaseUploadBuffers();

    /// Registers an output; allocates its descriptor sets (one per frame slot). Fails if
    /// the offset is not a multiple of 4, the vertices do not fit in `bufferSize`, or
    /// maxOutputs are registered already.
    Result<OutputId> registerOutput(const OutputBinding& output);

    /// Contract: copies one frame's parameters into ring slot `slot` (host-coherent
    /// memory). The caller guarantees the GPU is not reading that slot (its fence). A
    /// batch carries the latest parameters into the slots they were not written to.
    Result<void> update(uint32_t slot, const FrameParams& frame);

    /// Contract: records into `cmd`: a barrier from the output's consumer to compute, the
    /// deform dispatch, a compute-to-compute barrier and the normals dispatch when the
    /// output has normals, and a barrier from compute to the consumer. No allocation,
    /// submission or wait.
    void record(VkCommandBuffer cmd, uint32_t slot, OutputId output) const;

    /// Contract: records the normals pass alone for poses made elsewhere (a point cache):
    /// copies `positions` (#V vec4, 16 bytes each, TRANSFER_SRC usage) into slot `slot`,
    /// then writes unit normals, and only normals, into the output. No allocation,
    /// submission or wait; the same barriers as record().
    void recordNormalsOf(VkCommandBuffer cmd, uint32_t slot, OutputId output, VkBuffer positions) const;

    uint32_t vertexCount() const;
    uint32_t featureCount() const;
    /// The workgroup size and vertices per invocation in use (the evaluator's).
    DispatchShape dispatchShape() const;
    uint32_t framesInFlight() const;
    const OutputBinding& output(OutputId id) const;
    uint32_t outputCount() const;

    ~GpuRig();
    GpuRig(const GpuRig&) = delete;
    GpuRig& operator=(const GpuRig&) = delete;

    /// Its buffers and frame slots, for the library's batches; defined inside the library.
    struct State;
    State& state() const { return *m_state; }

private:
    explicit GpuRig(const DeviceEvaluator& evaluator);
    std::unique_ptr<State> m_state;
};

}  // namespace fd::vk
