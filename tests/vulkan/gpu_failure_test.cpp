// The failure paths of DeviceEvaluator, GpuRig and GpuBatch on the real device: every object-creating call in turn fails
// (out of device memory, or out of host memory for the host-side calls), through an
// interposed vkGetInstanceProcAddr, the way a layer would. Each failure must give an
// error, leave no object alive and keep the validation layer silent.
#include <facedrive/standalone/device_buffer.h>
#include <facedrive/vulkan/gpu_batch.h>

#include <gtest/gtest.h>
#include <volk.h>

#include <string>
#include <utility>

#include "support/test_rigs.h"
#include "support/vulkan_environment.h"

namespace fd {
namespace {

/// Counts object-creating calls, fails the one numbered `failAt`, and tracks how many
/// objects are alive.
struct FailureInjector {
    int calls = 0;
    int failAt = -1;  ///< -1: never
    int alive = 0;
    int pipelines = 0;                           ///< pipelines compiled
    int dispatches = 0;                          ///< vkCmdDispatch calls recorded
    VkPipelineCache lastCache = VK_NULL_HANDLE;  ///< the cache the last compile went through
    bool fail() { return calls++ == failAt; }
} injector;

PFN_vkGetInstanceProcAddr realGetInstanceProcAddr;
PFN_vkGetDeviceProcAddr realGetDeviceProcAddr;

/// The driver's (or the next layer's) entry point `name`, looked up once per instantiation.
template <class Fn, const char* Name>
Fn real(VkDevice device) {
    static const Fn fn = reinterpret_cast<Fn>(realGetDeviceProcAddr(device, Name));
    return fn;
}

/// vkCreate*/vkAllocate* of one object: fails with `Failure` when its turn comes.
template <class Info, class Handle, const char* Name, VkResult Failure>
VKAPI_ATTR VkResult VKAPI_CALL create(VkDevice device, const Info* info, const VkAllocationCallbacks* a, Handle* out) {
    using Fn = VkResult(VKAPI_PTR*)(VkDevice, const Info*, const VkAllocationCallbacks*, Handle*);
    if (injector.fail()) return Failure;
    const VkResult r = real<Fn, Name>(device)(device, info, a, out);
    injector.alive += r == VK_SUCCESS;
    return r;
}

template <class Handle, const char* Name>
VKAPI_ATTR void VKAPI_CALL destroy(VkDevice device, Handle handle, const VkAllocationCallbacks* a) {
    using Fn = void(VKAPI_PTR*)(VkDevice, Handle, const VkAllocationCallbacks*);
    injector.alive -= handle != VK_NULL_HANDLE;
    real<Fn, Name>(device)(device, handle, a);
}

constexpr char kCreateBuffer[] = "vkCreateBuffer", kDestroyBuffer[] = "vkDestroyBuffer", kAllocateMemory[] = "vkAllocateMemory", kFreeMemory[] = "vkFreeMemory",
               kBindBufferMemory[] = "vkBindBufferMemory", kMapMemory[] = "vkMapMemory", kCreateShaderModule[] = "vkCreateShaderModule",
               kDestroyShaderModule[] = "vkDestroyShaderModule", kCreateSetLayout[] = "vkCreateDescriptorSetLayout",
               kDestroySetLayout[] = "vkDestroyDescriptorSetLayout", kCreatePipelineLayout[] = "vkCreatePipelineLayout",
               kDestroyPipelineLayout[] = "vkDestroyPipelineLayout", kCreateComputePipelines[] = "vkCreateComputePipelines",
               kDestroyPipeline[] = "vkDestroyPipeline", kCreatePool[] = "vkCreateDescriptorPool", kDestroyPool[] = "vkDestroyDescriptorPool",
               kAllocateSets[] = "vkAllocateDescriptorSets";

VKAPI_ATTR VkResult VKAPI_CALL bindBufferMemory(VkDevice device, VkBuffer buffer, VkDeviceMemory memory, VkDeviceSize offset) {
    if (injector.fail()) return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    return real<PFN_vkBindBufferMemory, kBindBufferMemory>(device)(device, buffer, memory, offset);
}
VKAPI_ATTR VkResult VKAPI_CALL mapMemory(VkDevice device, VkDeviceMemory memory, VkDeviceSize offset, VkDeviceSize size, VkMemoryMapFlags flags, void** data) {
    if (injector.fail()) return VK_ERROR_MEMORY_MAP_FAILED;
    return real<PFN_vkMapMemory, kMapMemory>(device)(device, memory, offset, size, flags, data);
}
VKAPI_ATTR VkResult VKAPI_CALL createComputePipelines(VkDevice device, VkPipelineCache cache, uint32_t count, const VkComputePipelineCreateInfo* infos,
                                                      const VkAllocationCallbacks* a, VkPipeline* out) {
    if (injector.fail()) {
        for (uint32_t i = 0; i < count; ++i) out[i] = VK_NULL_HANDLE;  // as the spec requires of a failed create
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    }
    injector.lastCache = cache;
    const VkResult r = real<PFN_vkCreateComputePipelines, kCreateComputePipelines>(device)(device, cache, count, infos, a, out);
    if (r == VK_SUCCESS) injector.alive += static_cast<int>(count), injector.pipelines += static_cast<int>(count);
    return r;
}
VKAPI_ATTR VkResult VKAPI_CALL allocateSets(VkDevice device, const VkDescriptorSetAllocateInfo* info, VkDescriptorSet* out) {
    if (injector.fail()) return VK_ERROR_OUT_OF_POOL_MEMORY;
    return real<PFN_vkAllocateDescriptorSets, kAllocateSets>(device)(device, info, out);  // freed with their pool
}

constexpr char kCmdDispatch[] = "vkCmdDispatch";
VKAPI_ATTR void VKAPI_CALL cmdDispatch(VkCommandBuffer cmd, uint32_t x, uint32_t y, uint32_t z) {
    ++injector.dispatches;
    static const auto fn = reinterpret_cast<PFN_vkCmdDispatch>(realGetDeviceProcAddr(test::vulkanDevice()->device(), kCmdDispatch));
    fn(cmd, x, y, z);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL getDeviceProcAddr(VkDevice device, const char* name) {
    const auto fn = [](auto f) { return reinterpret_cast<PFN_vkVoidFunction>(f); };
    const std::pair<const char*, PFN_vkVoidFunction> interposed[] = {
        {kCreateBuffer, fn(&create<VkBufferCreateInfo, VkBuffer, kCreateBuffer, VK_ERROR_OUT_OF_DEVICE_MEMORY>)},
        {kDestroyBuffer, fn(&destroy<VkBuffer, kDestroyBuffer>)},
        {kAllocateMemory, fn(&create<VkMemoryAllocateInfo, VkDeviceMemory, kAllocateMemory, VK_ERROR_OUT_OF_DEVICE_MEMORY>)},
        {kFreeMemory, fn(&destroy<VkDeviceMemory, kFreeMemory>)},
        {kBindBufferMemory, fn(&bindBufferMemory)},
        {kMapMemory, fn(&mapMemory)},
        {kCreateShaderModule, fn(&create<VkShaderModuleCreateInfo, VkShaderModule, kCreateShaderModule, VK_ERROR_OUT_OF_HOST_MEMORY>)},
        {kDestroyShaderModule, fn(&destroy<VkShaderModule, kDestroyShaderModule>)},
        {kCreateSetLayout, fn(&create<VkDescriptorSetLayoutCreateInfo, VkDescriptorSetLayout, kCreateSetLayout, VK_ERROR_OUT_OF_HOST_MEMORY>)},
        {kDestroySetLayout, fn(&destroy<VkDescriptorSetLayout, kDestroySetLayout>)},
        {kCreatePipelineLayout, fn(&create<VkPipelineLayoutCreateInfo, VkPipelineLayout, kCreatePipelineLayout, VK_ERROR_OUT_OF_HOST_MEMORY>)},
        {kDestroyPipelineLayout, fn(&destroy<VkPipelineLayout, kDestroyPipelineLayout>)},
        {kCreateComputePipelines, fn(&createComputePipelines)},
        {kDestroyPipeline, fn(&destroy<VkPipeline, kDestroyPipeline>)},
        {kCreatePool, fn(&create<VkDescriptorPoolCreateInfo, VkDescriptorPool, kCreatePool, VK_ERROR_OUT_OF_DEVICE_MEMORY>)},
        {kDestroyPool, fn(&destroy<VkDescriptorPool, kDestroyPool>)},
        {kAllocateSets, fn(&allocateSets)},
        {kCmdDispatch, fn(&cmdDispatch)},
    };
    for (const auto& [n, f] : interposed)
        if (std::string(name) == n) return f;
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

/// An evaluator, a face against it and, where the device has batches, a batch.
struct Chain {
    std::unique_ptr<vk::DeviceEvaluator> evaluator;
    std::unique_ptr<vk::GpuRig> rig;
    std::unique_ptr<vk::GpuBatch> batch;
};

Result<Chain> makeChain(const vk::DeviceContext& context, const RigTables& tables) {
    Chain chain;
    auto evaluator = vk::DeviceEvaluator::create(context);
    if (!evaluator) return evaluator.error();
    chain.evaluator = std::move(*evaluator);
    auto rig = vk::GpuRig::create(*chain.evaluator, tables);
    if (!rig) return rig.error();
    chain.rig = std::move(*rig);
    if (!chain.evaluator->supportsBatches()) return chain;
    auto batch = vk::GpuBatch::create(*chain.evaluator);
    if (!batch) return batch.error();
    chain.batch = std::move(*batch);
    return chain;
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
            auto chain = makeChain(context, rig.runtime.tables);
            if (injector.calls <= failAt) {  // not reached: every call has failed once
                EXPECT_TRUE(chain.ok()) << chain.error().message;
                break;
            }
            ASSERT_FALSE(chain.ok()) << "call " << failAt << " failed, yet creation succeeded";
            EXPECT_NE(chain.error().message.find("VK_ERROR_"), std::string::npos) << chain.error().message;  // says what failed
            // and keeps the VkResult, so an embedder can tell lost devices from full memory
            EXPECT_EQ(chain.error().code, ErrorCode::Device);
            EXPECT_TRUE(chain.error().vkResult == VK_ERROR_OUT_OF_DEVICE_MEMORY || chain.error().vkResult == VK_ERROR_OUT_OF_HOST_MEMORY ||
                        chain.error().vkResult == VK_ERROR_MEMORY_MAP_FAILED || chain.error().vkResult == VK_ERROR_OUT_OF_POOL_MEMORY)
                << chain.error().vkResult << ": " << chain.error().message;
            EXPECT_EQ(injector.alive, 0) << "call " << failAt << " failed (" << chain.error().message << ")";
        }
    }
    EXPECT_EQ(injector.alive, 0) << "the destructors of a whole chain";
    EXPECT_GE(failAt, 16);  // buffers, memory, binds, maps, shaders, layouts, pipelines, pool, batch records were all reached
    test::expectNoValidationMessages();
}

// The device's pipelines are compiled once: the second and the fortieth face compile nothing.
TEST(GpuRigFailure, FacesMadeAgainstAnEvaluatorCompileNothing) {
    FD_REQUIRE_VULKAN();
    const Mesh mesh = test::makeCurvedPatch(8);
    const Rig rig = test::buildRig(mesh, test::scatteredFeatures(mesh, 6));
    const vk::DeviceContext context = injectedContext();
    injector = FailureInjector{};
    {
        auto evaluator = vk::DeviceEvaluator::create(context);
        ASSERT_TRUE(evaluator.ok()) << evaluator.error().message;
        EXPECT_GE(injector.pipelines, 8);  // seven deform variants and the normals pass (and the batch passes)
        const int compiled = injector.pipelines;
        std::vector<std::unique_ptr<vk::GpuRig>> faces;
        for (int k = 0; k < 40; ++k) {
            auto face = vk::GpuRig::create(**evaluator, rig.runtime.tables);
            ASSERT_TRUE(face.ok()) << face.error().message;
            faces.push_back(std::move(*face));
        }
        EXPECT_EQ(injector.pipelines, compiled) << "faces compiled pipelines";
    }
    EXPECT_EQ(injector.alive, 0);
    test::expectNoValidationMessages();
}

// The caller's pipeline cache is the one every pipeline is created through.
TEST(GpuRigFailure, PipelinesGoThroughTheCallersCache) {
    FD_REQUIRE_VULKAN();
    const vk::DeviceContext context = injectedContext();
    injector = FailureInjector{};
    VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    VkPipelineCache cache = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreatePipelineCache(context.device, &info, nullptr, &cache), VK_SUCCESS);
    {
        vk::DeviceEvaluatorOptions options;
        options.pipelineCache = cache;
        auto evaluator = vk::DeviceEvaluator::create(context, options);
        ASSERT_TRUE(evaluator.ok()) << evaluator.error().message;
        EXPECT_GT(injector.pipelines, 0);
        EXPECT_EQ(injector.lastCache, cache);
    }
    vkDestroyPipelineCache(context.device, cache, nullptr);
    EXPECT_EQ(injector.alive, 0);
    test::expectNoValidationMessages();
}

TEST(GpuRigFailure, FailedOutputRegistrationLeavesTheRigUsable) {
    FD_REQUIRE_VULKAN();
    const Mesh mesh = test::makeCurvedPatch(8);
    const Rig rig = test::buildRig(mesh, test::scatteredFeatures(mesh, 6));
    const vk::DeviceContext context = injectedContext();
    injector = FailureInjector{};
    {
        vk::GpuRigLimits limits;
        limits.maxOutputs = 1;
        auto evaluator = vk::DeviceEvaluator::create(context);
        ASSERT_TRUE(evaluator.ok()) << evaluator.error().message;
        auto gpu = vk::GpuRig::create(**evaluator, rig.runtime.tables, limits);
        ASSERT_TRUE(gpu.ok()) << gpu.error().message;
        // The caller's buffer, made outside facedrive (not counted by the injector).
        auto buffer = standalone::DeviceBuffer::create(*test::vulkanDevice(), 12ull * mesh.vertexCount(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                       VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        ASSERT_TRUE(buffer.ok());
        const int alive = injector.alive;
        injector.failAt = injector.calls;  // the next call: the descriptor set allocation
        auto failed = (*gpu)->registerOutput({buffer->buffer(), buffer->size()});
        ASSERT_FALSE(failed.ok());
        EXPECT_NE(failed.error().message.find("vkAllocateDescriptorSets"), std::string::npos) << failed.error().message;
        EXPECT_EQ(failed.error().vkResult, VK_ERROR_OUT_OF_POOL_MEMORY);
        EXPECT_EQ(injector.alive, alive);
        injector.failAt = -1;
        auto registered = (*gpu)->registerOutput({buffer->buffer(), buffer->size()});  // the failure did not use up the one slot
        EXPECT_TRUE(registered.ok()) << registered.error().message;
    }
    EXPECT_EQ(injector.alive, 0);
    test::expectNoValidationMessages();
}

// The embedder's submit came back VK_ERROR_DEVICE_LOST and it says so: from then on every
// call of the faces and the batch made against the evaluator refuses (an error with the
// VkResult; the record calls record nothing), no new one can be made, and destroying them
// frees every object with the validation layer silent.
TEST(GpuRigFailure, AfterALostDeviceEveryCallRefusesAndAllIsFreed) {
    FD_REQUIRE_VULKAN();
    const Mesh mesh = test::makeCurvedPatch(8);
    const Rig rig = test::buildRig(mesh, test::scatteredFeatures(mesh, 6));
    const vk::DeviceContext context = injectedContext();
    injector = FailureInjector{};
    {
        auto chain = makeChain(context, rig.runtime.tables);
        ASSERT_TRUE(chain.ok()) << chain.error().message;
        auto buffer = standalone::DeviceBuffer::create(*test::vulkanDevice(), 12ull * mesh.vertexCount(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                       VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        ASSERT_TRUE(buffer.ok());
        auto output = chain->rig->registerOutput({buffer->buffer(), buffer->size()});
        ASSERT_TRUE(output.ok()) << output.error().message;
        auto frame = prepareFrame(rig.runtime, rig.runtime.featureRest, DeformationMethod::Hybrid, 0.5);
        ASSERT_TRUE(frame.ok());
        ASSERT_TRUE(chain->rig->update(0, *frame).ok());
        if (chain->batch) ASSERT_TRUE(chain->batch->add(*chain->rig, *output).ok());
        const auto recordAll = [&](VkCommandBuffer cmd) {  // never submitted
            VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
            vkBeginCommandBuffer(cmd, &begin);
            chain->rig->recordUpload(cmd);
            chain->rig->record(cmd, 0, *output);
            if (chain->batch) chain->batch->record(cmd, 0);
            vkEndCommandBuffer(cmd);
        };
        auto before = test::vulkanDevice()->allocateCommandBuffer(), after = test::vulkanDevice()->allocateCommandBuffer();
        ASSERT_TRUE(before.ok() && after.ok());
        recordAll(*before);
        EXPECT_GT(injector.dispatches, 0) << "the count sees the faces' work";
        injector.dispatches = 0;

        chain->evaluator->markDeviceLost();
        EXPECT_TRUE(chain->evaluator->deviceLost());
        const auto expectLost = [](const Error& e, const char* call) {
            EXPECT_EQ(e.code, ErrorCode::Device) << call;
            EXPECT_EQ(e.vkResult, VK_ERROR_DEVICE_LOST) << call;
            EXPECT_NE(e.message.find(call), std::string::npos) << e.message;
        };
        expectLost(chain->rig->update(0, *frame).error(), "GpuRig::update");
        expectLost(chain->rig->registerOutput({buffer->buffer(), buffer->size()}).error(), "GpuRig::registerOutput");
        expectLost(vk::GpuRig::create(*chain->evaluator, rig.runtime.tables).error(), "GpuRig::create");
        if (chain->batch) {
            expectLost(chain->batch->add(*chain->rig, *output).error(), "GpuBatch::add");
            expectLost(vk::GpuBatch::create(*chain->evaluator).error(), "GpuBatch::create");
        }
        recordAll(*after);
        EXPECT_EQ(injector.dispatches, 0) << "a lost device's faces recorded work";
    }
    EXPECT_EQ(injector.alive, 0);
    test::expectNoValidationMessages();
}

}  // namespace
}  // namespace fd
