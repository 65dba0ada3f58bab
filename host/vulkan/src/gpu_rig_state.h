#pragma once
/// \file gpu_rig_state.h
/// What a GpuRig holds: its tables on the device, its frame ring and its outputs. A
/// GpuBatch reads it to record the face with others. Internal.

#include <memory>
#include <utility>
#include <vector>

#include <facedrive/vulkan/gpu_rig.h>

#include "device_evaluator_state.h"
#include "gpu_buffer.h"

namespace fd::vk {

/// The rig's tables on the device (FD_TABLE_BINDING_COUNT, checked in gpu_rig.cpp).
constexpr int GpuTableCount = 11;

/// What a face knows of its rig's tables on the device: all that faces sharing the tables
/// (GpuRig::createSharingTables) have in common, copied as a whole.
struct GpuRigTables {
    struct Range {
        VkDeviceSize offset = 0, size = 0;
    };
    uint32_t vertexCount = 0, featureCount = 0, fanRingEntries = 0;
    RadialKernel grbfKernel = RadialKernel::Multiquadric;
    GpuBuffer tables;
    std::shared_ptr<GpuBuffer> tablesOwner;  // frees `tables` with the last face sharing them
    Range ranges[GpuTableCount];             // the rig tables inside `tables`, by binding
    std::vector<float> globalCenters;        // n x 4: m_j, r_j^2 of the global multiquadric
    std::vector<float> grbfRadiusSquared;
    bool hasGrbf = false, hasBiharmonic = false, compactBiharmonic = false;
    uint32_t shapeCount = 0;       // blendshapes
    float biharmonicScale = 0.0f;  // one step of the compact weights
};

struct GpuRig::State : GpuRigTables {
    State(const DeviceEvaluator& e) : device(e), evaluator(e.state()), vk(evaluator.vk), ctx(evaluator.ctx) {}

    struct Output {
        OutputBinding binding;
        uint32_t baseFloats = 0;
        std::vector<VkDescriptorSet> sets;  // per slot
    };

    const DeviceEvaluator& device;
    const DeviceEvaluator::State& evaluator;
    const Functions& vk;
    const DeviceContext& ctx;
    GpuRigLimits limits;
    GpuBuffer staging, frames, kernels, deformed;  // the face's own (staging: the tables' upload)
    VkDeviceSize frameStride = 0;                  // bytes per slot in `frames` (uniform)
    VkDeviceSize kernelStride = 0;                 // bytes per slot in `kernels` (uniform)
    VkDeviceSize deformedStride = 0;               // bytes per slot in `deformed` (storage, device-local)
    VkDescriptorPool pool = VK_NULL_HANDLE;
    std::vector<Output> outputs;
    std::vector<float> frameScratch, kernelScratch;      // reused by update()
    std::vector<std::pair<uint32_t, float>> slotMethod;  // method code and alpha per slot
    uint64_t updates = 0;                                // update() calls so far
    std::vector<uint64_t> slotUpdate;                    // per slot: the update it holds (0: none)
    uint32_t latestSlot = 0;

    /// The face's own part: its frame ring, deformed positions and descriptor pool.
    Result<void> createFrameRing(const GpuRigLimits& limits);
    /// Makes slot `slot` hold the latest parameters (a batch records every face each frame,
    /// updated or not). Only after a first update().
    void carryLatestInto(uint32_t slot);
    ~State();
};

}  // namespace fd::vk
