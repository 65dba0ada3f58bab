#pragma once
/// \file gpu_rig.h
/// The Vulkan compute evaluator of one rig, embeddable in a renderer's frame: it
/// records into the caller's command buffers and writes into the caller's vertex
/// buffers, and never submits, waits or allocates while recording.

#include <cstdint>
#include <memory>
#include <vector>

#include <facedrive/deform/frame_params.h>
#include <facedrive/deform/rig_tables.h>
#include <facedrive/vulkan/device_context.h>
#include <facedrive/vulkan/dispatch_shape.h>
#include <facedrive/vulkan/gpu_buffer.h>

namespace fd::vk {

/// Where a rig's deformed vertices go inside a buffer the caller owns (created with
/// VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, and VERTEX_BUFFER_BIT to draw from it).
struct OutputBinding {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize offsetBytes = 0;     ///< where vertex 0 starts (a multiple of 4)
    uint32_t strideFloats = 3;        ///< floats per interleaved vertex
    uint32_t positionOffsetFloats = 0;
    int32_t normalOffsetFloats = -1;  ///< -1: no normals
    /// Who reads the results after record(): made visible to this stage and access.
    VkPipelineStageFlags consumerStage = VK_PIPELINE_STAGE_VERTEX_INPUT_BIT;
    VkAccessFlags consumerAccess = VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT;
};

/// Handle of a registered output.
using OutputId = uint32_t;

/// Sizes fixed at creation.
struct GpuRigLimits {
    uint32_t framesInFlight = 2;  ///< ring of frame-parameter slots
    uint32_t maxOutputs = 4;      ///< outputs that may be registered
    /// Vertices each deform invocation handles and invocations per workgroup; 0: chosen
    /// from the device (chooseDispatchShape, facedrive/vulkan/dispatch_shape.h).
    uint32_t verticesPerInvocation = 0;
    uint32_t workgroupSize = 0;
};

/// A rig's tables on the device, its pipelines and its frame ring.
class GpuRig {
public:
    /// Creates buffers (rig tables staged for upload), pipelines and descriptor pools.
    /// On failure returns an error and leaves nothing allocated.
    static Result<std::unique_ptr<GpuRig>> create(const DeviceContext& context, const RigTables& rig, const GpuRigLimits& limits = {});

    /// Contract: records the one-time copy of the rig tables (transfer, then a barrier
    /// to compute reads) into `cmd`; call once, before the first record().
    void recordUpload(VkCommandBuffer cmd) const;

    /// Frees the staging memory; call once the upload's submission has completed.
    void releaseUploadBuffers();

    /// Registers an output; allocates its descriptor sets (one per frame slot). Fails if
    /// the offset is not a multiple of 4 or maxOutputs are registered already.
    Result<OutputId> registerOutput(const OutputBinding& output);

    /// Contract: copies one frame's parameters into ring slot `slot` (host-coherent
    /// memory). The caller guarantees the GPU is not reading that slot (its fence).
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
    /// The workgroup size and vertices per invocation in use.
    DispatchShape dispatchShape() const { return m_shape; }
    uint32_t framesInFlight() const { return m_limits.framesInFlight; }

    ~GpuRig();
    GpuRig(const GpuRig&) = delete;
    GpuRig& operator=(const GpuRig&) = delete;

private:
    GpuRig() = default;
    struct Range {
        VkDeviceSize offset = 0, size = 0;
    };
    Functions m_vk;
    DeviceContext m_ctx;
    GpuRigLimits m_limits;
    uint32_t m_vertexCount = 0, m_featureCount = 0, m_grbfKernel = 0;
    DispatchShape m_shape;
    GpuBuffer m_tables, m_staging, m_frames, m_kernels, m_deformed;
    Range m_ranges[8];               // the rig tables inside m_tables, by binding (FD_TABLE_BINDING_COUNT, checked in gpu_rig.cpp)
    VkDeviceSize m_frameStride = 0;  // bytes per slot in m_frames (uniform)
    VkDeviceSize m_kernelStride = 0; // bytes per slot in m_kernels (uniform)
    VkDeviceSize m_deformedStride = 0;  // bytes per slot in m_deformed (storage, device-local)
    std::vector<float> m_globalCentres;  // n x 4: m_j, r_j^2 of the global multiquadric
    std::vector<float> m_grbfRadiusSquared;
    bool m_hasGrbf = false, m_hasBiharmonic = false, m_compactBiharmonic = false;
    float m_biharmonicScale = 0.0f;  // one step of the compact weights
    VkDescriptorSetLayout m_setLayout = VK_NULL_HANDLE;
    VkPipelineLayout m_pipelineLayout = VK_NULL_HANDLE;
    VkPipeline m_deform[5] = {};  // by FD_METHOD_* code (FD_METHOD_COUNT, checked in gpu_rig.cpp); none for a method without its table
    VkPipeline m_normals = VK_NULL_HANDLE;
    VkDescriptorPool m_pool = VK_NULL_HANDLE;
    struct Output {
        OutputBinding binding;
        uint32_t baseFloats = 0;
        std::vector<VkDescriptorSet> sets;  // per slot
    };
    std::vector<Output> m_outputs;
    std::vector<float> m_frameScratch, m_kernelScratch;  // reused by update()
    std::vector<std::pair<uint32_t, float>> m_slotMethod;  // method code and alpha per slot
};

}  // namespace fd::vk
