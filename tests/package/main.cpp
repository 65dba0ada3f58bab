// Runs the README's embed snippet the way a renderer would: the renderer (this file)
// creates its own instance, device, vertex buffer and command buffers with the system's
// Vulkan loader and the validation layer, loads the baked rig given as its argument
// (made by `facedrive bake`), hands the handles to facedrive, and checks the vertices
// written against facedrive's CPU evaluator. It links facedrive::vulkan, and so the
// runtime, alone: no precompute. Any validation message fails it. Exit 0 on success.
#include <vulkan/vulkan.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include <optional>
#include <string>

#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/version.h>
#include "readme_embed_snippet.h"

namespace {

int g_validationMessages = 0;

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
    std::fprintf(stderr, "validation: %s\n", data->pMessage);
    ++g_validationMessages;
    return VK_FALSE;
}

#define CHECK_VK(call)                                                            \
    do {                                                                          \
        if (VkResult r_ = (call); r_ != VK_SUCCESS) {                             \
            std::fprintf(stderr, "%s failed: %d\n", #call, static_cast<int>(r_)); \
            return 1;                                                             \
        }                                                                         \
    } while (0)

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) return std::fprintf(stderr, "usage: facedrive_consumer BAKED_RIG.fdrig\n"), 2;
    std::printf("facedrive %s\n", FACEDRIVE_VERSION_STRING);
    // --- the renderer's own Vulkan objects ---
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_2;
    const char* layer = "VK_LAYER_KHRONOS_validation";
    const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType =
        VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = onValidationMessage;
    VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    instanceInfo.pNext = &messengerInfo;  // also covers instance creation and destruction
    instanceInfo.pApplicationInfo = &app;
    instanceInfo.enabledLayerCount = 1;
    instanceInfo.ppEnabledLayerNames = &layer;
    instanceInfo.enabledExtensionCount = 1;
    instanceInfo.ppEnabledExtensionNames = &extension;
    VkInstance instance = VK_NULL_HANDLE;
    CHECK_VK(vkCreateInstance(&instanceInfo, nullptr, &instance));
    auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    CHECK_VK(createMessenger(instance, &messengerInfo, nullptr, &messenger));

    uint32_t count = 1;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    if (vkEnumeratePhysicalDevices(instance, &count, &physical) < 0 || count == 0) {
        std::fprintf(stderr, "no Vulkan device\n");
        return 1;
    }
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(physical, &properties);
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &familyCount, families.data());
    uint32_t family = 0;
    while (family < familyCount && !(families[family].queueFlags & VK_QUEUE_COMPUTE_BIT)) ++family;
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = family;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkPhysicalDeviceVulkan12Features features12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    features12.bufferDeviceAddress = VK_TRUE;  // what a batch of faces needs
    VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    deviceInfo.pNext = &features12;
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    VkDevice device = VK_NULL_HANDLE;
    CHECK_VK(vkCreateDevice(physical, &deviceInfo, nullptr, &device));
    VkQueue queue = VK_NULL_HANDLE;
    vkGetDeviceQueue(device, family, 0, &queue);

    std::optional<fd::RigRuntime> rig = loadFace(argv[1]);
    if (!rig) return std::fprintf(stderr, "could not load %s\n", argv[1]), 1;
    const int nv = rig->mesh.vertexCount();

    // The renderer's vertex buffer: two faces of 8 floats per vertex, host-visible so this
    // test can read it.
    constexpr int kFaces = 2;
    VkBufferCreateInfo bufferInfo{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bufferInfo.size = 32ull * nv * kFaces;
    bufferInfo.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
    VkBuffer vertexBuffer = VK_NULL_HANDLE;
    CHECK_VK(vkCreateBuffer(device, &bufferInfo, nullptr, &vertexBuffer));
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(device, vertexBuffer, &requirements);
    VkPhysicalDeviceMemoryProperties memory;
    vkGetPhysicalDeviceMemoryProperties(physical, &memory);
    const VkMemoryPropertyFlags wanted = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    uint32_t type = 0;
    while (type < memory.memoryTypeCount && !((requirements.memoryTypeBits & (1u << type)) && (memory.memoryTypes[type].propertyFlags & wanted) == wanted))
        ++type;
    VkMemoryAllocateFlagsInfo allocationFlags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
    allocationFlags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
    VkMemoryAllocateInfo allocation{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    allocation.pNext = &allocationFlags;
    allocation.allocationSize = requirements.size;
    allocation.memoryTypeIndex = type;
    VkDeviceMemory vertexMemory = VK_NULL_HANDLE;
    CHECK_VK(vkAllocateMemory(device, &allocation, nullptr, &vertexMemory));
    CHECK_VK(vkBindBufferMemory(device, vertexBuffer, vertexMemory, 0));
    void* mapped = nullptr;
    CHECK_VK(vkMapMemory(device, vertexMemory, 0, VK_WHOLE_SIZE, 0, &mapped));

    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = family;
    VkCommandPool pool = VK_NULL_HANDLE;
    CHECK_VK(vkCreateCommandPool(device, &poolInfo, nullptr, &pool));
    VkCommandBufferAllocateInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    cmdInfo.commandPool = pool;
    cmdInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    cmdInfo.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    CHECK_VK(vkAllocateCommandBuffers(device, &cmdInfo, &cmd));
    auto submitAndWait = [&]() {
        VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        submit.commandBufferCount = 1;
        submit.pCommandBuffers = &cmd;
        return vkQueueSubmit(queue, 1, &submit, VK_NULL_HANDLE) == VK_SUCCESS && vkQueueWaitIdle(queue) == VK_SUCCESS;
    };
    const VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};

    // --- the README's code ---
    fd::vk::DeviceContext ctx{instance, physical, device, family, vkGetInstanceProcAddr, nullptr};
    ctx.bufferDeviceAddress = true;
    std::optional<Crowd> crowd = setUpCrowd(ctx);
    if (!crowd) return std::fprintf(stderr, "no crowd\n"), 1;
    std::unique_ptr<fd::vk::GpuRig> faces[kFaces];
    vkBeginCommandBuffer(cmd, &begin);
    for (int f = 0; f < kFaces; ++f) faces[f] = addFace(*crowd, *rig, vertexBuffer, bufferInfo.size, 32ull * nv * f, cmd);
    vkEndCommandBuffer(cmd);
    if (!faces[0] || !faces[1] || !submitAndWait()) return 1;
    for (auto& face : faces) face->releaseUploadBuffers();

    // A frame: features pushed out of the sheet, the middle row lifted more; the second
    // face lifted twice as far.
    Eigen::MatrixX3d targets[kFaces] = {rig->featureRest, rig->featureRest};
    for (int f = 0; f < kFaces; ++f)
        for (int i = 0; i < targets[f].rows(); ++i) targets[f](i, 2) += (1 + f) * (0.02 * (1 + i % 5) + (i / 5 == 2 ? 0.03 : 0.0));
    vkResetCommandBuffer(cmd, 0);
    vkBeginCommandBuffer(cmd, &begin);
    for (int f = 0; f < kFaces; ++f) animateFace(*faces[f], *rig, targets[f], 0);
    recordCrowd(*crowd, 0, cmd);
    VkMemoryBarrier toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    toHost.srcAccessMask = VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT;
    toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_VERTEX_INPUT_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &toHost, 0, nullptr, 0, nullptr);
    vkEndCommandBuffer(cmd);
    if (!submitAndWait()) return 1;

    double worst = 0, moved = 0;
    for (int f = 0; f < kFaces; ++f) {
        auto frame = fd::prepareFrame(*rig, targets[f], fd::kDefaultMethod, 0.5);
        std::vector<float> positions(3 * nv);
        fd::evaluateOnCpu(rig->tables, *frame, positions.data());
        const float* out = static_cast<const float*>(mapped) + 8 * nv * f;
        for (int v = 0; v < nv; ++v)
            for (int c = 0; c < 3; ++c) {
                worst = std::max(worst, std::abs(double(out[8 * v + c]) - positions[3 * v + c]));
                moved = std::max(moved, std::abs(double(out[8 * v + c]) - rig->mesh.vertices(v, c)));
            }
    }

    crowd->batch.reset();
    for (auto& face : faces) face.reset();
    crowd->evaluator.reset();
    vkDestroyCommandPool(device, pool, nullptr);
    vkDestroyBuffer(device, vertexBuffer, nullptr);
    vkFreeMemory(device, vertexMemory, nullptr);
    vkDestroyDevice(device, nullptr);
    destroyMessenger(instance, messenger, nullptr);
    vkDestroyInstance(instance, nullptr);
    std::printf("consumer on %s: %d faces of %d vertices, max |gpu - cpu| = %g, largest motion %g, %d validation messages\n", properties.deviceName, kFaces, nv,
                worst, moved, g_validationMessages);
    return worst < 1e-4 && moved > 0.01 && g_validationMessages == 0 ? 0 : 1;
}
