// GpuRig's failure paths on the real device: every object-creating call in turn fails
// (out of device memory, or out of host memory for the host-side calls), through an
// interposed vkGetInstanceProcAddr, the way a layer would. Each failure must give an
// error, leave no object alive and keep the validation layer silent.
#include "host/vulkan/gpu_rig.h"

#include <gtest/gtest.h>

#include "tests/test_rigs.h"
#include "tests/vulkan_environment.h"

namespace fd {
namespace {

/// Counts object-creating calls, fails the one numbered `failAt`, and tracks how many
/// objects are alive.
struct FailureInjector {
    int calls = 0;
    int failAt = -1;  ///< -1: never
    int alive = 0;
    bool fail() { return calls++ == failAt; }
} injector;

PFN_vkGetInstanceProcAddr realGetInstanceProcAddr;
PFN_vkGetDeviceProcAddr realGetDeviceProcAddr;

#define FD_REAL(name) static const auto real_##name = reinterpret_cast<PFN_##name>(realGetDeviceProcAddr(device, #name))

VKAPI_ATTR VkResult VKAPI_CALL createBuffer(VkDevice device, const VkBufferCreateInfo* info, const VkAllocationCallbacks* a, VkBuffer* out) {
    FD_REAL(vkCreateBuffer);
    if (injector.fail()) return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    const VkResult r = real_vkCreateBuffer(device, info, a, out);
    injector.alive += r == VK_SUCCESS;
    return r;
}
VKAPI_ATTR void VKAPI_CALL destroyBuffer(VkDevice device, VkBuffer buffer, const VkAllocationCallbacks* a) {
    FD_REAL(vkDestroyBuffer);
    injector.alive -= buffer != VK_NULL_HANDLE;
    real_vkDestroyBuffer(device, buffer, a);
}
VKAPI_ATTR VkResult VKAPI_CALL allocateMemory(VkDevice device, const VkMemoryAllocateInfo* info, const VkAllocationCallbacks* a, VkDeviceMemory* out) {
    FD_REAL(vkAllocateMemory);
    if (injector.fail()) return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    const VkResult r = real_vkAllocateMemory(device, info, a, out);
    injector.alive += r == VK_SUCCESS;
    return r;
}
VKAPI_ATTR void VKAPI_CALL freeMemory(VkDevice device, VkDeviceMemory memory, const VkAllocationCallbacks* a) {
    FD_REAL(vkFreeMemory);
    injector.alive -= memory != VK_NULL_HANDLE;
    real_vkFreeMemory(device, memory, a);
}
VKAPI_ATTR VkResult VKAPI_CALL bindBufferMemory(VkDevice device, VkBuffer buffer, VkDeviceMemory memory, VkDeviceSize offset) {
    FD_REAL(vkBindBufferMemory);
    if (injector.fail()) return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    return real_vkBindBufferMemory(device, buffer, memory, offset);
}
VKAPI_ATTR VkResult VKAPI_CALL mapMemory(VkDevice device, VkDeviceMemory memory, VkDeviceSize offset, VkDeviceSize size, VkMemoryMapFlags flags,
                                         void** data) {
    FD_REAL(vkMapMemory);
    if (injector.fail()) return VK_ERROR_MEMORY_MAP_FAILED;
    return real_vkMapMemory(device, memory, offset, size, flags, data);
}
VKAPI_ATTR VkResult VKAPI_CALL createShaderModule(VkDevice device, const VkShaderModuleCreateInfo* info, const VkAllocationCallbacks* a,
                                                  VkShaderModule* out) {
    FD_REAL(vkCreateShaderModule);
    if (injector.fail()) return VK_ERROR_OUT_OF_HOST_MEMORY;
    const VkResult r = real_vkCreateShaderModule(device, info, a, out);
    injector.alive += r == VK_SUCCESS;
    return r;
}
VKAPI_ATTR void VKAPI_CALL destroyShaderModule(VkDevice device, VkShaderModule module, const VkAllocationCallbacks* a) {
    FD_REAL(vkDestroyShaderModule);
    injector.alive -= module != VK_NULL_HANDLE;
    real_vkDestroyShaderModule(device, module, a);
}
VKAPI_ATTR VkResult VKAPI_CALL createSetLayout(VkDevice device, const VkDescriptorSetLayoutCreateInfo* info, const VkAllocationCallbacks* a,
                                               VkDescriptorSetLayout* out) {
    FD_REAL(vkCreateDescriptorSetLayout);
    if (injector.fail()) return VK_ERROR_OUT_OF_HOST_MEMORY;
    const VkResult r = real_vkCreateDescriptorSetLayout(device, info, a, out);
    injector.alive += r == VK_SUCCESS;
    return r;
}
VKAPI_ATTR void VKAPI_CALL destroySetLayout(VkDevice device, VkDescriptorSetLayout layout, const VkAllocationCallbacks* a) {
    FD_REAL(vkDestroyDescriptorSetLayout);
    injector.alive -= layout != VK_NULL_HANDLE;
    real_vkDestroyDescriptorSetLayout(device, layout, a);
}
VKAPI_ATTR VkResult VKAPI_CALL createPipelineLayout(VkDevice device, const VkPipelineLayoutCreateInfo* info, const VkAllocationCallbacks* a,
                                                    VkPipelineLayout* out) {
    FD_REAL(vkCreatePipelineLayout);
    if (injector.fail()) return VK_ERROR_OUT_OF_HOST_MEMORY;
    const VkResult r = real_vkCreatePipelineLayout(device, info, a, out);
    injector.alive += r == VK_SUCCESS;
    return r;
}
VKAPI_ATTR void VKAPI_CALL destroyPipelineLayout(VkDevice device, VkPipelineLayout layout, const VkAllocationCallbacks* a) {
    FD_REAL(vkDestroyPipelineLayout);
    injector.alive -= layout != VK_NULL_HANDLE;
    real_vkDestroyPipelineLayout(device, layout, a);
}
VKAPI_ATTR VkResult VKAPI_CALL createComputePipelines(VkDevice device, VkPipelineCache cache, uint32_t count, const VkComputePipelineCreateInfo* infos,
                                                      const VkAllocationCallbacks* a, VkPipeline* out) {
    FD_REAL(vkCreateComputePipelines);
    if (injector.fail()) {
        for (uint32_t i = 0; i < count; ++i) out[i] = VK_NULL_HANDLE;  // as the spec requires of a failed create
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    }
    const VkResult r = real_vkCreateComputePipelines(device, cache, count, infos, a, out);
    if (r == VK_SUCCESS) injector.alive += static_cast<int>(count);
    return r;
}
VKAPI_ATTR void VKAPI_CALL destroyPipeline(VkDevice device, VkPipeline pipeline, const VkAllocationCallbacks* a) {
    FD_REAL(vkDestroyPipeline);
    injector.alive -= pipeline != VK_NULL_HANDLE;
    real_vkDestroyPipeline(device, pipeline, a);
}
VKAPI_ATTR VkResult VKAPI_CALL createPool(VkDevice device, const VkDescriptorPoolCreateInfo* info, const VkAllocationCallbacks* a, VkDescriptorPool* out) {
    FD_REAL(vkCreateDescriptorPool);
    if (injector.fail()) return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    const VkResult r = real_vkCreateDescriptorPool(device, info, a, out);
    injector.alive += r == VK_SUCCESS;
    return r;
}
VKAPI_ATTR void VKAPI_CALL destroyPool(VkDevice device, VkDescriptorPool pool, const VkAllocationCallbacks* a) {
    FD_REAL(vkDestroyDescriptorPool);
    injector.alive -= pool != VK_NULL_HANDLE;
    real_vkDestroyDescriptorPool(device, pool, a);
}
VKAPI_ATTR VkResult VKAPI_CALL allocateSets(VkDevice device, const VkDescriptorSetAllocateInfo* info, VkDescriptorSet* out) {
    FD_REAL(vkAllocateDescriptorSets);
    if (injector.fail()) return VK_ERROR_OUT_OF_POOL_MEMORY;
    return real_vkAllocateDescriptorSets(device, info, out);  // freed with their pool
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL getDeviceProcAddr(VkDevice device, const char* name) {
    const std::string n = name;
    const auto fn = [](auto f) { return reinterpret_cast<PFN_vkVoidFunction>(f); };
    if (n == "vkCreateBuffer") return fn(&createBuffer);
    if (n == "vkDestroyBuffer") return fn(&destroyBuffer);
    if (n == "vkAllocateMemory") return fn(&allocateMemory);
    if (n == "vkFreeMemory") return fn(&freeMemory);
    if (n == "vkBindBufferMemory") return fn(&bindBufferMemory);
    if (n == "vkMapMemory") return fn(&mapMemory);
    if (n == "vkCreateShaderModule") return fn(&createShaderModule);
    if (n == "vkDestroyShaderModule") return fn(&destroyShaderModule);
    if (n == "vkCreateDescriptorSetLayout") return fn(&createSetLayout);
    if (n == "vkDestroyDescriptorSetLayout") return fn(&destroySetLayout);
    if (n == "vkCreatePipelineLayout") return fn(&createPipelineLayout);
    if (n == "vkDestroyPipelineLayout") return fn(&destroyPipelineLayout);
    if (n == "vkCreateComputePipelines") return fn(&createComputePipelines);
    if (n == "vkDestroyPipeline") return fn(&destroyPipeline);
    if (n == "vkCreateDescriptorPool") return fn(&createPool);
    if (n == "vkDestroyDescriptorPool") return fn(&destroyPool);
    if (n == "vkAllocateDescriptorSets") return fn(&allocateSets);
    return realGetDeviceProcAddr(device, name);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL getInstanceProcAddr(VkInstance instance, const char* name) {
    if (std::string(name) == "vkGetDeviceProcAddr") return reinterpret_cast<PFN_vkVoidFunction>(&getDeviceProcAddr);
    return realGetInstanceProcAddr(instance, name);
}

/// The shared device's context with the injector interposed.
vk::DeviceContext injectedContext() {
    vk::DeviceContext context = test::vulkanDevice()->context();
    realGetInstanceProcAddr = context.getInstanceProcAddr;
    realGetDeviceProcAddr = reinterpret_cast<PFN_vkGetDeviceProcAddr>(realGetInstanceProcAddr(context.instance, "vkGetDeviceProcAddr"));
    context.getInstanceProcAddr = &getInstanceProcAddr;
    return context;
}

TEST(GpuRigFailure, EveryFailingCallDuringCreationLeavesNothingAlive) {
    FD_REQUIRE_VULKAN();
    const Mesh mesh = test::makeCurvedPatch(12);
    const Rig rig = test::buildRig(mesh, test::scatteredFeatures(mesh, 8));
    const vk::DeviceContext context = injectedContext();
    int failAt = 0;
    for (;; ++failAt) {
        injector = FailureInjector{0, failAt, 0};
        {
            auto gpu = vk::GpuRig::create(context, rig.tables);
            if (injector.calls <= failAt) {  // not reached: every call has failed once
                EXPECT_TRUE(gpu.ok()) << gpu.error().message;
                break;
            }
            ASSERT_FALSE(gpu.ok()) << "call " << failAt << " failed, yet creation succeeded";
            EXPECT_NE(gpu.error().message.find("VK_ERROR_"), std::string::npos) << gpu.error().message;  // says what failed
            EXPECT_EQ(injector.alive, 0) << "call " << failAt << " failed (" << gpu.error().message << ")";
        }
    }
    EXPECT_EQ(injector.alive, 0) << "the destructor of a whole GpuRig";
    EXPECT_GE(failAt, 12);  // buffers, memory, binds, maps, shaders, layouts, pipelines, pool were all reached
    test::expectNoValidationMessages();
}

TEST(GpuRigFailure, FailedOutputRegistrationLeavesTheRigUsable) {
    FD_REQUIRE_VULKAN();
    const Mesh mesh = test::makeCurvedPatch(8);
    const Rig rig = test::buildRig(mesh, test::scatteredFeatures(mesh, 6));
    const vk::DeviceContext context = injectedContext();
    injector = FailureInjector{};
    auto vkf = vk::loadFunctions(context.instance, context.device, context.getInstanceProcAddr);
    ASSERT_TRUE(vkf.ok());
    {
        vk::GpuRigLimits limits;
        limits.maxOutputs = 1;
        auto gpu = vk::GpuRig::create(context, rig.tables, limits);
        ASSERT_TRUE(gpu.ok()) << gpu.error().message;
        auto buffer = vk::createBuffer(*vkf, context, 12ull * mesh.vertexCount(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        ASSERT_TRUE(buffer.ok());
        const int alive = injector.alive;
        injector.failAt = injector.calls;  // the next call: the descriptor set allocation
        auto failed = (*gpu)->registerOutput({buffer->buffer});
        ASSERT_FALSE(failed.ok());
        EXPECT_NE(failed.error().message.find("vkAllocateDescriptorSets"), std::string::npos) << failed.error().message;
        EXPECT_EQ(injector.alive, alive);
        injector.failAt = -1;
        auto registered = (*gpu)->registerOutput({buffer->buffer});  // the failure did not use up the one slot
        EXPECT_TRUE(registered.ok()) << registered.error().message;
        vk::destroyBuffer(*vkf, context, *buffer);
    }
    EXPECT_EQ(injector.alive, 0);
    test::expectNoValidationMessages();
}

}  // namespace
}  // namespace fd
