#pragma once
/// \file device_evaluator.h
/// What facedrive's compute evaluation owns per VkDevice: its function table, the
/// descriptor and pipeline layouts and every pipeline, compiled once when it is made.
/// Faces (GpuRig) and batches (GpuBatch) are made against it and compile nothing.

#include <cstdint>
#include <memory>

#include <facedrive/core/result.h>
#include <facedrive/vulkan/device_context.h>
#include <facedrive/vulkan/dispatch_shape.h>

namespace fd::vk {

struct DeviceEvaluatorOptions {
    /// A pipeline cache the caller owns (and saves between runs); VK_NULL_HANDLE: none.
    VkPipelineCache pipelineCache = VK_NULL_HANDLE;
    /// Vertices each deform invocation handles and invocations per workgroup; 0: chosen
    /// from the device (chooseDispatchShape, facedrive/vulkan/dispatch_shape.h).
    uint32_t verticesPerInvocation = 0;
    uint32_t workgroupSize = 0;
};

/// The device's layouts and pipelines: one deform pipeline per method variant (the
/// method, GRBF kernel and biharmonic table format specialised in), the normals pipeline,
/// and, where the device has buffer device addresses (DeviceContext), the same for batches.
/// Outlives every GpuRig and GpuBatch made against it.
class DeviceEvaluator {
public:
    /// On failure returns an error and leaves nothing alive.
    static Result<std::unique_ptr<DeviceEvaluator>> create(const DeviceContext& context, const DeviceEvaluatorOptions& options = {});

    /// The workgroup size and vertices per invocation in use.
    DispatchShape dispatchShape() const;
    /// Whether GpuBatch can be made (the device has buffer device addresses enabled).
    bool supportsBatches() const;

    /// The embedder's word that the device is lost (its submit or wait returned
    /// VK_ERROR_DEVICE_LOST: facedrive never submits, so it cannot see it). From then on
    /// every GpuRig and GpuBatch made against this evaluator refuses work: the calls that
    /// return a Result fail (ErrorCode::Device, vkResult VK_ERROR_DEVICE_LOST), the record
    /// calls record nothing, and new faces and batches cannot be made. Destroying them, and
    /// the evaluator, stays valid and frees everything. Thread-safe.
    void markDeviceLost() const;
    bool deviceLost() const;

    ~DeviceEvaluator();
    DeviceEvaluator(const DeviceEvaluator&) = delete;
    DeviceEvaluator& operator=(const DeviceEvaluator&) = delete;

    /// What its faces and batches record with; defined inside the library.
    struct State;
    const State& state() const { return *m_state; }

private:
    DeviceEvaluator();
    std::unique_ptr<State> m_state;
};

}  // namespace fd::vk
