#pragma once
/// \file gpu_batch.h
/// Many faces recorded together: one deform dispatch per method the faces use (one for a
/// crowd of one method) and one normals dispatch for the whole batch, one barrier before
/// them and one after, whatever the faces' meshes and feature counts. Each face writes
/// into its own output.

#include <cstdint>
#include <memory>
#include <vector>

#include <facedrive/vulkan/gpu_rig.h>

namespace fd::vk {

/// Sizes fixed at creation.
struct GpuBatchLimits {
    uint32_t framesInFlight = 2;  ///< slots; each face's rig has at least as many
    uint32_t maxFaces = 256;
    /// Vertices of all faces together, and entries of their fan tables (about 8 per
    /// vertex): the batch gathers each face's packed positions and fans for the normals
    /// pass into buffers of its own, per slot (52 bytes per vertex and slot).
    uint32_t maxVertices = 1u << 18;
    uint32_t maxFanEntries = 8u << 18;
};

/// The faces of a batch and the slots' face records (host-coherent). Needs a device
/// with buffer device addresses (DeviceEvaluator::supportsBatches), and outputs in
/// buffers created with VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT.
class GpuBatch {
public:
    /// On failure returns an error and leaves nothing allocated. `evaluator` must
    /// outlive the batch.
    static Result<std::unique_ptr<GpuBatch>> create(const DeviceEvaluator& evaluator, const GpuBatchLimits& limits = {});

    /// Adds the face `rig` writing into its output `output`, from the next record() on.
    /// Refused: a full batch (faces, vertices or fan entries), a rig already in it with that output, a rig of another
    /// device evaluator or with fewer frame slots, an output buffer without a device
    /// address, and an output that overlaps the output of a face already in the batch.
    /// The rig must stay alive while it is in the batch.
    Result<void> add(GpuRig& rig, OutputId output);

    /// Takes the face out, from the next record() on; false when it was not in.
    bool remove(const GpuRig& rig, OutputId output);

    /// Contract: records into `cmd` the batch's frame of slot `slot`: a barrier from the
    /// outputs' consumers to compute, the deform dispatches (one per method variant in
    /// use: the method, GRBF kernel and biharmonic table format), a compute-to-
    /// compute barrier and the normals dispatch (when a face has normals), a barrier from
    /// compute to the consumers; after faces were added or removed, first the copies of
    /// their fan tables into the slot's buffers. Each face evaluates the latest parameters its rig was
    /// given (GpuRig::update; a face not updated this frame keeps its pose); a face never
    /// updated is left out. Writes the slot's face records, so the caller guarantees the
    /// GPU is not reading slot `slot`. No allocation, submission or wait.
    void record(VkCommandBuffer cmd, uint32_t slot);

    uint32_t faceCount() const { return static_cast<uint32_t>(m_faces.size()); }
    uint32_t framesInFlight() const { return m_limits.framesInFlight; }

    ~GpuBatch();
    GpuBatch(const GpuBatch&) = delete;
    GpuBatch& operator=(const GpuBatch&) = delete;

private:
    explicit GpuBatch(const DeviceEvaluator& evaluator) : m_evaluator(evaluator) {}
    struct Face {
        GpuRig* rig = nullptr;
        OutputId output = 0;
        VkDeviceAddress outputAddress = 0;
        uint32_t vertexBase = 0, fanOffsetBase = 0, fanRingBase = 0;  // in the batch's own buffers
    };
    /// Places the faces one after the other in the batch's buffers; every slot's fans are then stale.
    void layOut();
    const DeviceEvaluator& m_evaluator;
    GpuBatchLimits m_limits;
    std::vector<Face> m_faces;   // reserved to maxFaces: add() does not reallocate
    GpuBuffer m_records;         // per slot, maxFaces face records
    VkDeviceSize m_recordStride = 0;
    GpuBuffer m_fanOffsets, m_fanRing, m_deformed;  // per slot, the normals pass's inputs
    VkDeviceSize m_fanOffsetsStride = 0, m_fanRingStride = 0, m_deformedStride = 0;
    VkDescriptorPool m_pool = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> m_sets;      // per slot
    uint64_t m_layout = 1;                    // bumped by every add and remove
    std::vector<uint64_t> m_slotLayout;       // per slot: the layout its fan buffers hold (0: none)
};

}  // namespace fd::vk
