#pragma once
/// \file gpu_batch.h
/// Many faces recorded together: one deform dispatch per method the faces use (one for a
/// crowd of one method) and one normals dispatch for the whole batch, one barrier before
/// them and one after, whatever the faces' meshes and feature counts. Each face writes
/// into its own output.

#include <cstdint>
#include <memory>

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

    uint32_t faceCount() const;
    uint32_t framesInFlight() const;

    ~GpuBatch();
    GpuBatch(const GpuBatch&) = delete;
    GpuBatch& operator=(const GpuBatch&) = delete;

private:
    struct State;  // its buffers, faces and slots; defined inside the library
    explicit GpuBatch(const DeviceEvaluator& evaluator);
    std::unique_ptr<State> m_state;
};

}  // namespace fd::vk
