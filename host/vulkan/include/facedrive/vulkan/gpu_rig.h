#pragma once
/// \file gpu_rig.h
/// One face on the device: a rig's tables, its frame ring and its outputs, made against
/// the device's DeviceEvaluator (which holds the pipelines). Embeddable in a renderer's
/// frame: it records into the caller's command buffers and writes into the caller's
/// vertex buffers, and never submits, waits or allocates while recording. Many faces
/// are recorded together by a GpuBatch (facedrive/vulkan/gpu_batch.h).

#include <cstdint>
#include <memory>
#include <vector>

#include <facedrive/runtime/frame_params.h>
#include <facedrive/runtime/rig_tables.h>
#include <facedrive/vulkan/device_evaluator.h>
#include <facedrive/vulkan/gpu_buffer.h>

namespace fd::vk {

/// Where a rig's deformed vertices go inside a buffer the caller owns (created with
/// VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, and VERTEX_BUFFER_BIT to draw from it).
struct OutputBinding {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize bufferSize = 0;      ///< the buffer's size in bytes: the vertices must fit
    VkDeviceSize offsetBytes = 0;     ///< where vertex 0 starts (a multiple of 4)
    uint32_t strideFloats = 3;        ///< floats per interleaved vertex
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

    uint32_t vertexCount() const { return m_vertexCount; }
    uint32_t featureCount() const { return m_featureCount; }
    /// The workgroup size and vertices per invocation in use (the evaluator's).
    DispatchShape dispatchShape() const { return m_evaluator.dispatchShape(); }
    uint32_t framesInFlight() const { return m_limits.framesInFlight; }
    const OutputBinding& output(OutputId id) const { return m_outputs[id].binding; }
    uint32_t outputCount() const { return static_cast<uint32_t>(m_outputs.size()); }

    ~GpuRig();
    GpuRig(const GpuRig&) = delete;
    GpuRig& operator=(const GpuRig&) = delete;

private:
    friend class GpuBatch;  // reads the tables' addresses and the slots' state
    explicit GpuRig(const DeviceEvaluator& evaluator) : m_evaluator(evaluator), m_vk(evaluator.functions()), m_ctx(evaluator.context()) {}
    /// Makes slot `slot` hold the latest parameters (a batch records every face each frame,
    /// updated or not). Only after a first update().
    void carryLatestInto(uint32_t slot);
    struct Range {
        VkDeviceSize offset = 0, size = 0;
    };
    const DeviceEvaluator& m_evaluator;
    const Functions& m_vk;
    DeviceContext m_ctx;
    GpuRigLimits m_limits;
    uint32_t m_vertexCount = 0, m_featureCount = 0, m_fanRingEntries = 0;
    RadialKernel m_grbfKernel = RadialKernel::Multiquadric;
    GpuBuffer m_tables, m_staging, m_frames, m_kernels, m_deformed;
    Range m_ranges[8];               // the rig tables inside m_tables, by binding (FD_TABLE_BINDING_COUNT, checked in gpu_rig.cpp)
    VkDeviceSize m_frameStride = 0;  // bytes per slot in m_frames (uniform)
    VkDeviceSize m_kernelStride = 0; // bytes per slot in m_kernels (uniform)
    VkDeviceSize m_deformedStride = 0;  // bytes per slot in m_deformed (storage, device-local)
    std::vector<float> m_globalCentres;  // n x 4: m_j, r_j^2 of the global multiquadric
    std::vector<float> m_grbfRadiusSquared;
    bool m_hasGrbf = false, m_hasBiharmonic = false, m_compactBiharmonic = false;
    float m_biharmonicScale = 0.0f;  // one step of the compact weights
    VkDescriptorPool m_pool = VK_NULL_HANDLE;
    struct Output {
        OutputBinding binding;
        uint32_t baseFloats = 0;
        std::vector<VkDescriptorSet> sets;  // per slot
    };
    std::vector<Output> m_outputs;
    std::vector<float> m_frameScratch, m_kernelScratch;  // reused by update()
    std::vector<std::pair<uint32_t, float>> m_slotMethod;  // method code and alpha per slot
    uint64_t m_updates = 0;                // update() calls so far
    std::vector<uint64_t> m_slotUpdate;    // per slot: the update it holds (0: none)
    uint32_t m_latestSlot = 0;
};

}  // namespace fd::vk
