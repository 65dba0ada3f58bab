#include "device_evaluator_state.h"

#include <algorithm>
#include <cstddef>
#include <string>

#include "deform_batch_spv.h"
#include "deform_spv.h"
#include "normals_batch_spv.h"
#include "normals_spv.h"
#include "shared_layout.h"

static_assert(FD_METHOD_COUNT == 7, "DeviceEvaluator has a pipeline variant per method");
static_assert(sizeof(fd::gpu::FdFaceRecord) % 16 == 0, "face records stay 16-byte aligned in their array");
static_assert(FD_BATCH_BINDING_COUNT <= FD_BINDING_COUNT, "createLayouts has room for either set");

namespace fd::vk {
namespace {

/// A descriptor set layout of `count` compute bindings and a pipeline layout of it and
/// `pushBytes` of push constants.
Result<void> createLayouts(const Functions& vk, const DeviceContext& ctx, uint32_t count, VkDescriptorType (*typeOf)(uint32_t), uint32_t pushBytes,
                           VkDescriptorSetLayout& setLayout, VkPipelineLayout& pipelineLayout) {
    VkDescriptorSetLayoutBinding bindings[FD_BINDING_COUNT];
    for (uint32_t b = 0; b < count; ++b) bindings[b] = {b, typeOf(b), 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = count;
    setInfo.pBindings = bindings;
    if (VkResult r = vk.vkCreateDescriptorSetLayout(ctx.device, &setInfo, ctx.allocator, &setLayout); r != VK_SUCCESS)
        return vulkanError("vkCreateDescriptorSetLayout", r);
    const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushBytes};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout;
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    if (VkResult r = vk.vkCreatePipelineLayout(ctx.device, &layoutInfo, ctx.allocator, &pipelineLayout); r != VK_SUCCESS)
        return vulkanError("vkCreatePipelineLayout", r);
    return {};
}

/// The deform pass's specialisation constants (shaders/deform.comp).
struct DeformConstants {
    uint32_t verticesPerInvocation, method, grbfKernel, workgroupSize;
    VkBool32 compactBiharmonic;
};

}  // namespace

Result<std::unique_ptr<DeviceEvaluator>> DeviceEvaluator::create(const DeviceContext& context, const DeviceEvaluatorOptions& options) {
    auto functions = loadFunctions(context.instance, context.device, context.getInstanceProcAddr);
    if (!functions) return functions.error();
    if (context.bufferDeviceAddress && !functions->vkGetBufferDeviceAddress)
        return makeError(ErrorCode::Device,
                         "DeviceContext says the device has buffer device addresses, but vkGetBufferDeviceAddress is not available (Vulkan 1.2)");
    std::unique_ptr<DeviceEvaluator> evaluator(new DeviceEvaluator());  // its destructor frees whatever was made if a step fails
    State* e = evaluator->m_state.get();
    e->vk = *functions;
    e->ctx = context;
    const Functions& vk = e->vk;
    VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
    vk.vkGetPhysicalDeviceProperties2(context.physicalDevice, &props);
    e->limits = props.properties.limits;
    e->shape = chooseDispatchShape(props.properties.deviceType, subgroup.subgroupSize, e->limits.maxComputeWorkGroupSize[0]);
    if (options.verticesPerInvocation) e->shape.verticesPerInvocation = options.verticesPerInvocation;
    if (options.workgroupSize) e->shape.workgroupSize = options.workgroupSize;
    const uint32_t maxGroup = std::min(e->limits.maxComputeWorkGroupSize[0], e->limits.maxComputeWorkGroupInvocations);
    if (e->shape.workgroupSize > maxGroup)
        return makeError(ErrorCode::Unsupported,
                         "DeviceEvaluator: workgroups of " + std::to_string(e->shape.workgroupSize) + ", the device takes at most " + std::to_string(maxGroup));

    if (auto made = createLayouts(vk, context, FD_BINDING_COUNT, &State::descriptorType, sizeof(gpu::FdPushConstants), e->setLayout, e->pipelineLayout); !made)
        return made.error();
    if (context.bufferDeviceAddress)
        if (auto made = createLayouts(
                vk, context, FD_BATCH_BINDING_COUNT, [](uint32_t) { return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER; }, sizeof(gpu::FdBatchPushConstants),
                e->batchSetLayout, e->batchLayout);
            !made)
            return made.error();
    if (auto made = e->createPipelines(options.pipelineCache); !made) return made.error();
    return evaluator;
}

DeviceEvaluator::DeviceEvaluator() : m_state(std::make_unique<State>()) {}
DeviceEvaluator::~DeviceEvaluator() = default;
DispatchShape DeviceEvaluator::dispatchShape() const { return m_state->shape; }
bool DeviceEvaluator::supportsBatches() const { return m_state->supportsBatches(); }

void DeviceEvaluator::markDeviceLost() const { m_state->lost = true; }
bool DeviceEvaluator::deviceLost() const { return m_state->lost; }

Error DeviceEvaluator::State::lostError(const std::string& call) const {
    Error e = makeError(ErrorCode::Device, call + ": the device was lost (the embedder said so: DeviceEvaluator::markDeviceLost)");
    e.vkResult = VK_ERROR_DEVICE_LOST;
    return e;
}

/// Every pipeline in one vkCreateComputePipelines call (drivers may compile them in parallel).
Result<void> DeviceEvaluator::State::createPipelines(VkPipelineCache cache) {
    const VkSpecializationMapEntry entries[5] = {{0, offsetof(DeformConstants, verticesPerInvocation), sizeof(uint32_t)},
                                                 {1, offsetof(DeformConstants, method), sizeof(uint32_t)},
                                                 {2, offsetof(DeformConstants, grbfKernel), sizeof(uint32_t)},
                                                 {3, offsetof(DeformConstants, workgroupSize), sizeof(uint32_t)},
                                                 {4, offsetof(DeformConstants, compactBiharmonic), sizeof(VkBool32)}};
    const VkSpecializationMapEntry sizeEntry{0, 0, sizeof(uint32_t)};  // the normals passes: the workgroup size
    const VkSpecializationInfo normalsSpecialization{1, &sizeEntry, sizeof(uint32_t), &shape.workgroupSize};
    const DeformConstants variants[kVariantCount] = {
        {shape.verticesPerInvocation, FD_METHOD_HYBRID, FD_KERNEL_MULTIQUADRIC, shape.workgroupSize, VK_FALSE},
        {shape.verticesPerInvocation, FD_METHOD_PBW, FD_KERNEL_MULTIQUADRIC, shape.workgroupSize, VK_FALSE},
        {shape.verticesPerInvocation, FD_METHOD_RBF, FD_KERNEL_MULTIQUADRIC, shape.workgroupSize, VK_FALSE},
        {shape.verticesPerInvocation, FD_METHOD_GRBF, FD_KERNEL_MULTIQUADRIC, shape.workgroupSize, VK_FALSE},
        {shape.verticesPerInvocation, FD_METHOD_GRBF, FD_KERNEL_INVERSE_MULTIQUADRIC, shape.workgroupSize, VK_FALSE},
        {shape.verticesPerInvocation, FD_METHOD_BIHARMONIC, FD_KERNEL_MULTIQUADRIC, shape.workgroupSize, VK_FALSE},
        {shape.verticesPerInvocation, FD_METHOD_BIHARMONIC, FD_KERNEL_MULTIQUADRIC, shape.workgroupSize, VK_TRUE},
        {shape.verticesPerInvocation, FD_METHOD_BLENDSHAPES, FD_KERNEL_MULTIQUADRIC, shape.workgroupSize, VK_FALSE},
        {shape.verticesPerInvocation, FD_METHOD_BLENDSHAPES, FD_KERNEL_MULTIQUADRIC, shape.workgroupSize, VK_TRUE},
        {shape.verticesPerInvocation, FD_METHOD_BLENDSHAPES_ONLY, FD_KERNEL_MULTIQUADRIC, shape.workgroupSize, VK_FALSE},
    };
    VkSpecializationInfo specializations[kVariantCount];
    VkComputePipelineCreateInfo infos[2 * kVariantCount + 2];
    VkPipeline* targets[2 * kVariantCount + 2];
    uint32_t count = 0;
    const auto add = [&](VkShaderModule module, const VkSpecializationInfo* specialization, VkPipelineLayout layout, VkPipeline* target) {
        infos[count] = {VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        infos[count].stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module, "main", specialization};
        infos[count].layout = layout;
        targets[count++] = target;
    };
    const bool batches = batchLayout != VK_NULL_HANDLE;
    const std::pair<const uint32_t*, size_t> code[4] = {{fd_spirv_deform, sizeof(fd_spirv_deform)},
                                                        {fd_spirv_normals, sizeof(fd_spirv_normals)},
                                                        {fd_spirv_deform_batch, sizeof(fd_spirv_deform_batch)},
                                                        {fd_spirv_normals_batch, sizeof(fd_spirv_normals_batch)}};
    VkShaderModule modules[4] = {};
    VkResult r = VK_SUCCESS;
    const char* failed = "vkCreateShaderModule";
    for (int m = 0; m < (batches ? 4 : 2) && r == VK_SUCCESS; ++m) {
        VkShaderModuleCreateInfo moduleInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        moduleInfo.codeSize = code[m].second;
        moduleInfo.pCode = code[m].first;
        r = vk.vkCreateShaderModule(ctx.device, &moduleInfo, ctx.allocator, &modules[m]);
    }
    if (r == VK_SUCCESS) {
        for (uint32_t v = 0; v < kVariantCount; ++v) {
            specializations[v] = {5, entries, sizeof(DeformConstants), &variants[v]};
            add(modules[0], &specializations[v], pipelineLayout, &deform[v]);
        }
        add(modules[1], &normalsSpecialization, pipelineLayout, &normals);
        if (batches) {
            for (uint32_t v = 0; v < kVariantCount; ++v) add(modules[2], &specializations[v], batchLayout, &batchDeform[v]);
            add(modules[3], &normalsSpecialization, batchLayout, &batchNormals);
        }
        VkPipeline made[2 * kVariantCount + 2] = {};
        r = vk.vkCreateComputePipelines(ctx.device, cache, count, infos, ctx.allocator, made);
        for (uint32_t i = 0; i < count; ++i) *targets[i] = made[i];  // on failure, those made are destroyed with the evaluator
        failed = "vkCreateComputePipelines";
    }
    for (VkShaderModule module : modules)
        if (module) vk.vkDestroyShaderModule(ctx.device, module, ctx.allocator);
    if (r != VK_SUCCESS) return vulkanError(failed, r);
    return {};
}

VkDescriptorType DeviceEvaluator::State::descriptorType(uint32_t binding) {
    return binding == FD_BINDING_FRAME || binding == FD_BINDING_KERNEL ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}

uint32_t DeviceEvaluator::State::deformVariant(uint32_t methodCode, RadialKernel grbfKernel, bool compactBiharmonic) {
    switch (methodCode) {
        case FD_METHOD_PBW: return kPbw;
        case FD_METHOD_RBF: return kRbf;
        case FD_METHOD_GRBF: return grbfKernel == RadialKernel::InverseMultiquadric ? kGrbfInverse : kGrbfMultiquadric;
        case FD_METHOD_BIHARMONIC: return compactBiharmonic ? kBiharmonicCompact : kBiharmonic;
        case FD_METHOD_BLENDSHAPES: return compactBiharmonic ? kBlendshapesCompact : kBlendshapes;
        case FD_METHOD_BLENDSHAPES_ONLY: return kBlendshapesOnly;
        default: return kHybrid;
    }
}

DeviceEvaluator::State::~State() {
    const VkDevice d = ctx.device;
    if (!d) return;
    for (uint32_t v = 0; v < kVariantCount; ++v)
        for (VkPipeline p : {deform[v], batchDeform[v]})
            if (p) vk.vkDestroyPipeline(d, p, ctx.allocator);
    for (VkPipeline p : {normals, batchNormals})
        if (p) vk.vkDestroyPipeline(d, p, ctx.allocator);
    for (VkPipelineLayout l : {pipelineLayout, batchLayout})
        if (l) vk.vkDestroyPipelineLayout(d, l, ctx.allocator);
    for (VkDescriptorSetLayout l : {setLayout, batchSetLayout})
        if (l) vk.vkDestroyDescriptorSetLayout(d, l, ctx.allocator);
}

}  // namespace fd::vk
