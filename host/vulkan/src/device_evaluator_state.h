#pragma once
/// \file device_evaluator_state.h
/// What a DeviceEvaluator holds, for the library's faces and batches. Internal.

#include <atomic>
#include <string>

#include <facedrive/runtime/rbf_kernels.h>
#include <facedrive/vulkan/device_evaluator.h>

#include "vulkan_functions.h"

namespace fd::vk {

struct DeviceEvaluator::State {
    // Hybrid, PBW, RBF; GRBF with each kernel; biharmonic, and blendshapes on its residual,
    // with each table format; blendshapes alone.
    enum Variant : uint32_t {
        kHybrid,
        kPbw,
        kRbf,
        kGrbfMultiquadric,
        kGrbfInverse,
        kBiharmonic,
        kBiharmonicCompact,
        kBlendshapes,
        kBlendshapesCompact,
        kBlendshapesOnly,
        kVariantCount
    };

    Functions vk;
    DeviceContext ctx;
    VkPhysicalDeviceLimits limits{};
    DispatchShape shape;
    /// The one-face passes' set (setLayout, bindings FD_BINDING_*) and layout; the batch
    /// passes': push constants and the batch's three buffers of the normals pass as set 0
    /// (FD_BATCH_BINDING_*), everything else by address.
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE, batchSetLayout = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout = VK_NULL_HANDLE, batchLayout = VK_NULL_HANDLE;
    VkPipeline deform[kVariantCount] = {}, batchDeform[kVariantCount] = {};
    VkPipeline normals = VK_NULL_HANDLE, batchNormals = VK_NULL_HANDLE;

    /// The type of binding `binding` of setLayout: the per-frame blocks are uniform
    /// buffers, everything else storage.
    static VkDescriptorType descriptorType(uint32_t binding);
    /// Which deform variant a face's frame takes: an FD_METHOD_* code
    /// (shaders/shared_layout.h), the GRBF kernel and the biharmonic table format.
    static uint32_t deformVariant(uint32_t methodCode, RadialKernel grbfKernel, bool compactBiharmonic);
    VkPipeline deformPipeline(uint32_t methodCode, RadialKernel grbfKernel, bool compactBiharmonic) const {
        return deform[deformVariant(methodCode, grbfKernel, compactBiharmonic)];
    }
    bool supportsBatches() const { return batchNormals != VK_NULL_HANDLE; }
    /// DeviceEvaluator::markDeviceLost: every face and batch refuses work from then on.
    mutable std::atomic<bool> lost{false};
    /// The error of a call refused after the device was lost.
    Error lostError(const std::string& call) const;

    Result<void> createPipelines(VkPipelineCache cache);
    ~State();
};

}  // namespace fd::vk
