#pragma once
/// \file device_evaluator.h
/// What facedrive's compute evaluation owns per VkDevice: the function table, the
/// descriptor and pipeline layouts and every pipeline, compiled once when it is made.
/// Faces (GpuRig) and batches (GpuBatch) are made against it and compile nothing.

#include <cstdint>
#include <memory>

#include <facedrive/runtime/rbf_kernels.h>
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
    // Hybrid, PBW, RBF; GRBF with each kernel; biharmonic with each table format.
    enum Variant : uint32_t { kHybrid, kPbw, kRbf, kGrbfMultiquadric, kGrbfInverse, kBiharmonic, kBiharmonicCompact, kVariantCount };

public:
    /// On failure returns an error and leaves nothing alive.
    static Result<std::unique_ptr<DeviceEvaluator>> create(const DeviceContext& context, const DeviceEvaluatorOptions& options = {});

    const Functions& functions() const { return m_vk; }
    const DeviceContext& context() const { return m_ctx; }
    const VkPhysicalDeviceLimits& limits() const { return m_limits; }
    /// The workgroup size and vertices per invocation in use.
    DispatchShape dispatchShape() const { return m_shape; }
    /// Whether GpuBatch can be made (the device has buffer device addresses enabled).
    bool supportsBatches() const { return m_batchNormals != VK_NULL_HANDLE; }

    /// The one-face passes' layouts and pipelines (GpuRig's).
    VkDescriptorSetLayout setLayout() const { return m_setLayout; }
    /// The type of binding `binding` of setLayout(): the per-frame blocks are uniform
    /// buffers, everything else storage.
    static VkDescriptorType descriptorType(uint32_t binding);
    VkPipelineLayout pipelineLayout() const { return m_pipelineLayout; }
    /// The deform pipeline of an FD_METHOD_* code (shaders/shared_layout.h).
    VkPipeline deformPipeline(uint32_t methodCode, RadialKernel grbfKernel, bool compactBiharmonic) const;
    VkPipeline normalsPipeline() const { return m_normals; }
    /// The batch passes (GpuBatch's): push constants, the batch's three buffers of the
    /// normals pass as set 0 (FD_BATCH_BINDING_*), everything else by address.
    VkDescriptorSetLayout batchSetLayout() const { return m_batchSetLayout; }
    VkPipelineLayout batchPipelineLayout() const { return m_batchLayout; }
    /// The batch deform pipeline of a variant (deformVariant()).
    VkPipeline batchDeformPipeline(uint32_t variant) const { return m_batchDeform[variant]; }
    VkPipeline batchNormalsPipeline() const { return m_batchNormals; }
    /// Which of the deform variants a face's frame takes (0 .. deformVariants() - 1).
    static uint32_t deformVariant(uint32_t methodCode, RadialKernel grbfKernel, bool compactBiharmonic);
    static constexpr uint32_t deformVariants() { return kVariantCount; }

    ~DeviceEvaluator();
    DeviceEvaluator(const DeviceEvaluator&) = delete;
    DeviceEvaluator& operator=(const DeviceEvaluator&) = delete;

private:
    DeviceEvaluator() = default;
    Result<void> createPipelines(VkPipelineCache cache);
    Functions m_vk;
    DeviceContext m_ctx;
    VkPhysicalDeviceLimits m_limits{};
    DispatchShape m_shape;
    VkDescriptorSetLayout m_setLayout = VK_NULL_HANDLE, m_batchSetLayout = VK_NULL_HANDLE;
    VkPipelineLayout m_pipelineLayout = VK_NULL_HANDLE, m_batchLayout = VK_NULL_HANDLE;
    VkPipeline m_deform[kVariantCount] = {}, m_batchDeform[kVariantCount] = {};
    VkPipeline m_normals = VK_NULL_HANDLE, m_batchNormals = VK_NULL_HANDLE;
};

}  // namespace fd::vk
