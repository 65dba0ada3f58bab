#include <facedrive/window/face_window.h>

#include <volk.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstring>
#include <optional>

#include <facedrive/preview/device_image.h>
#include <facedrive/preview/preview_pipeline.h>
#include <facedrive/standalone/device_buffer.h>
#include <facedrive/standalone/extension_functions.h>
#include <facedrive/standalone/standalone_device.h>
#include <facedrive/standalone/timestamp_queries.h>
#include <facedrive/vulkan/device_evaluator.h>
#include <facedrive/vulkan/gpu_rig.h>
#include <facedrive/vulkan/vulkan_result.h>

namespace fd::window {
namespace {

constexpr uint32_t kFramesInFlight = 2;

// The window system's entry points: extensions of this window's instance and device
// (facedrive/standalone/extension_functions.h).
struct WsiFunctions {
    PFN_vkGetPhysicalDeviceSurfaceSupportKHR vkGetPhysicalDeviceSurfaceSupportKHR = nullptr;
    PFN_vkGetPhysicalDeviceSurfaceCapabilitiesKHR vkGetPhysicalDeviceSurfaceCapabilitiesKHR = nullptr;
    PFN_vkGetPhysicalDeviceSurfaceFormatsKHR vkGetPhysicalDeviceSurfaceFormatsKHR = nullptr;
    PFN_vkGetPhysicalDeviceSurfacePresentModesKHR vkGetPhysicalDeviceSurfacePresentModesKHR = nullptr;
    PFN_vkDestroySurfaceKHR vkDestroySurfaceKHR = nullptr;
    PFN_vkCreateSwapchainKHR vkCreateSwapchainKHR = nullptr;
    PFN_vkDestroySwapchainKHR vkDestroySwapchainKHR = nullptr;
    PFN_vkGetSwapchainImagesKHR vkGetSwapchainImagesKHR = nullptr;
    PFN_vkAcquireNextImageKHR vkAcquireNextImageKHR = nullptr;
    PFN_vkQueuePresentKHR vkQueuePresentKHR = nullptr;

    bool load(VkInstance instance, VkDevice device) {
#define FD_INSTANCE(f) f = standalone::instanceFunction<PFN_##f>(instance, #f)
#define FD_DEVICE(f) f = standalone::deviceFunction<PFN_##f>(device, #f)
        FD_INSTANCE(vkGetPhysicalDeviceSurfaceSupportKHR);
        FD_INSTANCE(vkGetPhysicalDeviceSurfaceCapabilitiesKHR);
        FD_INSTANCE(vkGetPhysicalDeviceSurfaceFormatsKHR);
        FD_INSTANCE(vkGetPhysicalDeviceSurfacePresentModesKHR);
        FD_INSTANCE(vkDestroySurfaceKHR);
        FD_DEVICE(vkCreateSwapchainKHR);
        FD_DEVICE(vkDestroySwapchainKHR);
        FD_DEVICE(vkGetSwapchainImagesKHR);
        FD_DEVICE(vkAcquireNextImageKHR);
        FD_DEVICE(vkQueuePresentKHR);
#undef FD_INSTANCE
#undef FD_DEVICE
        return vkGetPhysicalDeviceSurfaceSupportKHR && vkGetPhysicalDeviceSurfaceCapabilitiesKHR && vkGetPhysicalDeviceSurfaceFormatsKHR &&
               vkGetPhysicalDeviceSurfacePresentModesKHR && vkDestroySurfaceKHR && vkCreateSwapchainKHR && vkDestroySwapchainKHR && vkGetSwapchainImagesKHR &&
               vkAcquireNextImageKHR && vkQueuePresentKHR;
    }
};

Error windowError(const std::string& what) {
    const char* description = nullptr;
    glfwGetError(&description);
    return makeError(ErrorCode::Device, what + (description ? std::string(": ") + description : std::string()));
}

}  // namespace

struct FaceWindow::State {
    FaceWindowOptions options;
    preview::PreviewCamera camera;
    Eigen::Vector3f background;
    bool glfw = false;
    GLFWwindow* window = nullptr;
    std::unique_ptr<standalone::StandaloneDevice> device;
    vk::DeviceContext ctx;
    WsiFunctions wsi;
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    std::unique_ptr<vk::DeviceEvaluator> evaluator;
    std::unique_ptr<vk::GpuRig> rig;
    vk::OutputId output = 0;
    std::unique_ptr<preview::PreviewPipeline> pipeline;
    standalone::DeviceBuffer vertices, indices, readback;
    uint32_t indexCount = 0;
    VkCommandPool pool = VK_NULL_HANDLE;
    struct Slot {
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        VkFence fence = VK_NULL_HANDLE;
        VkSemaphore acquired = VK_NULL_HANDLE;
        bool pending = false;  // submitted, its timestamps not yet read
        LatencyClock::time_point arrival, submitted;
    };
    Slot slots[kFramesInFlight];
    uint32_t next = 0;
    std::optional<standalone::TimestampQueries> queries;  // per slot: the frame's first command, the vertices written; none without timestamps
    VkSurfaceFormatKHR format{};
    VkSwapchainKHR swapchain = VK_NULL_HANDLE;
    VkExtent2D extent{};
    std::vector<VkImage> images;
    std::vector<VkImageView> views;
    std::vector<VkFramebuffer> framebuffers;
    std::vector<VkSemaphore> rendered;  // per image: its draw is done, it can be presented
    preview::DeviceImage depth;
    bool stale = false;  // the swapchain no longer matches the window

    Result<void> createSwapchain();
    void destroySwapchainTargets();
    Result<void> report(Slot& slot);
    ~State();
};

Result<void> FaceWindow::State::createSwapchain() {
    const VkDevice dev = ctx.device;
    VkSurfaceCapabilitiesKHR caps;
    if (VkResult r = wsi.vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx.physicalDevice, surface, &caps); r != VK_SUCCESS)
        return vk::vulkanError("vkGetPhysicalDeviceSurfaceCapabilitiesKHR", r);
    VkExtent2D size = caps.currentExtent;
    if (size.width == UINT32_MAX) {  // the window system lets the swapchain decide
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        size.width = std::clamp(static_cast<uint32_t>(w), caps.minImageExtent.width, caps.maxImageExtent.width);
        size.height = std::clamp(static_cast<uint32_t>(h), caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    if (options.readBack && !(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT))
        return makeError(ErrorCode::Unsupported, device->deviceName() + ": this window's images cannot be read back (no TRANSFER_SRC usage)");
    uint32_t modeCount = 0;
    wsi.vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physicalDevice, surface, &modeCount, nullptr);
    std::vector<VkPresentModeKHR> modes(modeCount);
    wsi.vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physicalDevice, surface, &modeCount, modes.data());
    // The newest pose at once: mailbox, else immediate, else FIFO (always there).
    VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
    for (VkPresentModeKHR wanted : {VK_PRESENT_MODE_IMMEDIATE_KHR, VK_PRESENT_MODE_MAILBOX_KHR})
        if (std::find(modes.begin(), modes.end(), wanted) != modes.end()) mode = wanted;
    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface;
    info.minImageCount = caps.maxImageCount ? std::min(caps.minImageCount + 1, caps.maxImageCount) : caps.minImageCount + 1;
    info.imageFormat = format.format;
    info.imageColorSpace = format.colorSpace;
    info.imageExtent = size;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (options.readBack ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    for (VkCompositeAlphaFlagBitsKHR a : {VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR, VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR})
        if (caps.supportedCompositeAlpha & a) info.compositeAlpha = a;
    info.presentMode = mode;
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain;
    VkSwapchainKHR made = VK_NULL_HANDLE;
    if (VkResult r = wsi.vkCreateSwapchainKHR(dev, &info, nullptr, &made); r != VK_SUCCESS) return vk::vulkanError("vkCreateSwapchainKHR", r);
    destroySwapchainTargets();
    if (swapchain) wsi.vkDestroySwapchainKHR(dev, swapchain, nullptr);
    swapchain = made;
    extent = size;
    uint32_t count = 0;
    wsi.vkGetSwapchainImagesKHR(dev, swapchain, &count, nullptr);
    images.resize(count);
    wsi.vkGetSwapchainImagesKHR(dev, swapchain, &count, images.data());
    auto depthImage = preview::createDeviceImage(ctx, preview::kPreviewDepthFormat, extent.width, extent.height, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                                 VK_IMAGE_ASPECT_DEPTH_BIT);
    if (!depthImage) return depthImage.error();
    depth = *depthImage;
    for (VkImage image : images) {
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = image;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = format.format;
        view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        views.push_back(VK_NULL_HANDLE);
        if (VkResult r = vkCreateImageView(dev, &view, nullptr, &views.back()); r != VK_SUCCESS) return vk::vulkanError("vkCreateImageView", r);
        const VkImageView attachments[2] = {views.back(), depth.view};
        VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        fb.renderPass = pipeline->renderPass();
        fb.attachmentCount = 2;
        fb.pAttachments = attachments;
        fb.width = extent.width;
        fb.height = extent.height;
        fb.layers = 1;
        framebuffers.push_back(VK_NULL_HANDLE);
        if (VkResult r = vkCreateFramebuffer(dev, &fb, nullptr, &framebuffers.back()); r != VK_SUCCESS) return vk::vulkanError("vkCreateFramebuffer", r);
        VkSemaphoreCreateInfo semaphore{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        rendered.push_back(VK_NULL_HANDLE);
        if (VkResult r = vkCreateSemaphore(dev, &semaphore, nullptr, &rendered.back()); r != VK_SUCCESS) return vk::vulkanError("vkCreateSemaphore", r);
    }
    if (options.readBack) {
        readback.reset();
        auto buffer = standalone::DeviceBuffer::create(*device, 4ull * extent.width * extent.height, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        if (!buffer) return buffer.error();
        readback = std::move(*buffer);
    }
    stale = false;
    return {};
}

void FaceWindow::State::destroySwapchainTargets() {
    const VkDevice dev = ctx.device;
    for (VkFramebuffer f : framebuffers) vkDestroyFramebuffer(dev, f, nullptr);
    for (VkImageView v : views) vkDestroyImageView(dev, v, nullptr);
    for (VkSemaphore s : rendered) vkDestroySemaphore(dev, s, nullptr);
    framebuffers.clear(), views.clear(), rendered.clear(), images.clear();
    preview::destroyDeviceImage(dev, depth);
}

// After the slot's fence: its frame's timestamps are final.
Result<void> FaceWindow::State::report(Slot& slot) {
    if (!slot.pending) return {};
    slot.pending = false;
    if (!queries || !options.onVerticesWritten) return {};
    const uint32_t first = 2 * static_cast<uint32_t>(&slot - slots);
    uint64_t ticks[2] = {0, 0};
    if (auto read = queries->read(first, 2, ticks, false); !read) return read.error();
    double latency = std::chrono::duration<double, std::milli>(slot.submitted - slot.arrival).count() + queries->millisecondsBetween(ticks[0], ticks[1]);
    if (queries->clock().calibrated()) {  // both ends on the host's steady clock
        auto written = queries->clock().toHost(ticks[1]);
        if (!written) return written.error();
        latency = std::chrono::duration<double, std::milli>(*written - slot.arrival).count();
    }
    options.onVerticesWritten(latency);
    return {};
}

FaceWindow::State::~State() {
    if (device) {
        const VkDevice dev = ctx.device;
        vkDeviceWaitIdle(dev);
        destroySwapchainTargets();
        if (swapchain) wsi.vkDestroySwapchainKHR(dev, swapchain, nullptr);
        queries.reset();
        for (Slot& s : slots) {
            if (s.fence) vkDestroyFence(dev, s.fence, nullptr);
            if (s.acquired) vkDestroySemaphore(dev, s.acquired, nullptr);
        }
        if (pool) vkDestroyCommandPool(dev, pool, nullptr);
        for (standalone::DeviceBuffer* b : {&vertices, &indices, &readback}) b->reset();
        pipeline.reset();
        rig.reset();
        evaluator.reset();
        if (surface) wsi.vkDestroySurfaceKHR(ctx.instance, surface, nullptr);
        device.reset();
    }
    if (window) glfwDestroyWindow(window);
    if (glfw) glfwTerminate();
}

FaceWindow::FaceWindow(std::unique_ptr<State> state) : m(std::move(state)) {}
FaceWindow::~FaceWindow() = default;

Result<std::unique_ptr<FaceWindow>> FaceWindow::create(const RigTables& rig, const Eigen::MatrixX3i& triangles, const std::vector<float>& colors,
                                                       const preview::PreviewCamera& camera, const Eigen::Vector3f& background,
                                                       const FaceWindowOptions& options) {
    const uint32_t nv = static_cast<uint32_t>(rig.vertexCount);
    if (colors.size() != 3ull * nv) return makeError(ErrorCode::InvalidInput, "the window's colours are not one RGB per vertex");
    if (options.width < 1 || options.height < 1 || options.width > 8192 || options.height > 8192)
        return makeError(ErrorCode::InvalidInput, "window size " + std::to_string(options.width) + "x" + std::to_string(options.height) + " (1 to 8192 each)");
    auto m = std::make_unique<State>();
    m->options = options;
    m->camera = camera;
    m->background = background;
    if (glfwInit() != GLFW_TRUE) return windowError("no display to open a window on (set DISPLAY, or run under xvfb-run)");
    m->glfw = true;
    if (glfwVulkanSupported() != GLFW_TRUE) return windowError("the window system has no Vulkan (install libvulkan1 and a driver)");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    m->window = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!m->window) return windowError("cannot open a window");

    standalone::StandaloneDeviceOptions deviceOptions;
    deviceOptions.deviceName = options.deviceName;
    deviceOptions.validation = options.validation;
    uint32_t extensionCount = 0;
    const char** extensions = glfwGetRequiredInstanceExtensions(&extensionCount);
    for (uint32_t i = 0; i < extensionCount; ++i) deviceOptions.instanceExtensions.emplace_back(extensions[i]);
    deviceOptions.canPresent = [](VkInstance instance, VkPhysicalDevice physical, uint32_t family) {
        return glfwGetPhysicalDevicePresentationSupport(instance, physical, family) == GLFW_TRUE;
    };
    auto device = standalone::StandaloneDevice::create(deviceOptions);
    if (!device) return device.error();
    m->device = std::move(*device);
    m->ctx = m->device->context();
    const vk::DeviceContext& ctx = m->ctx;
    if (!m->wsi.load(ctx.instance, ctx.device)) return makeError(ErrorCode::Device, m->device->deviceName() + " has no window-system entry points");
    if (VkResult r = glfwCreateWindowSurface(ctx.instance, m->window, nullptr, &m->surface); r != VK_SUCCESS)
        return vk::vulkanError("glfwCreateWindowSurface", r);
    VkBool32 supported = VK_FALSE;
    m->wsi.vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physicalDevice, ctx.queueFamily, m->surface, &supported);
    if (!supported) return makeError(ErrorCode::Device, m->device->deviceName() + " cannot present to this window");

    // The embeddable runtime, as a renderer holds it: one evaluator, the face's rig.
    auto evaluator = vk::DeviceEvaluator::create(ctx);
    if (!evaluator) return evaluator.error();
    m->evaluator = std::move(*evaluator);
    auto gpuRig = vk::GpuRig::create(*m->evaluator, rig, {kFramesInFlight, 1});
    if (!gpuRig) return gpuRig.error();
    m->rig = std::move(*gpuRig);

    // The vertex buffer (the rig writes positions and normals, colours stay) and indices.
    const VkDeviceSize vertexBytes = 4ull * preview::kPreviewFloatsPerVertex * std::max(1u, nv), indexBytes = 4ull * std::max<size_t>(1, triangles.size());
    auto vertices = standalone::DeviceBuffer::create(*m->device, vertexBytes,
                                                     VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                     VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!vertices) return vertices.error();
    m->vertices = std::move(*vertices);
    auto indices = standalone::DeviceBuffer::create(*m->device, indexBytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                    VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!indices) return indices.error();
    m->indices = std::move(*indices);
    m->indexCount = static_cast<uint32_t>(triangles.size());
    auto staging = standalone::DeviceBuffer::create(*m->device, vertexBytes + indexBytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                                    VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (!staging) return staging.error();
    standalone::DeviceBuffer upload = std::move(*staging);
    auto* v = static_cast<float*>(upload.mapped());
    std::memset(v, 0, vertexBytes);
    for (uint32_t p = 0; p < nv; ++p) {
        std::memcpy(v + preview::kPreviewFloatsPerVertex * p, &rig.restPositions[3ull * p], 12);
        std::memcpy(v + preview::kPreviewFloatsPerVertex * p + preview::kPreviewColorOffset, &colors[3ull * p], 12);
    }
    auto* index = reinterpret_cast<uint32_t*>(static_cast<char*>(upload.mapped()) + vertexBytes);
    for (Eigen::Index t = 0; t < triangles.rows(); ++t)
        for (int c = 0; c < 3; ++c) index[3 * t + c] = static_cast<uint32_t>(triangles(t, c));
    vk::OutputBinding binding;
    binding.buffer = m->vertices.buffer();
    binding.bufferSize = m->vertices.size();
    binding.strideFloats = preview::kPreviewFloatsPerVertex;
    binding.positionOffsetFloats = 0;
    binding.normalOffsetFloats = static_cast<int32_t>(preview::kPreviewNormalOffset);
    auto output = m->rig->registerOutput(binding);
    if (!output) return output.error();
    m->output = *output;

    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = ctx.queueFamily;
    if (VkResult r = vkCreateCommandPool(ctx.device, &poolInfo, nullptr, &m->pool); r != VK_SUCCESS) return vk::vulkanError("vkCreateCommandPool", r);
    for (State::Slot& s : m->slots) {
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = m->pool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        fence.flags = VK_FENCE_CREATE_SIGNALED_BIT;
        VkSemaphoreCreateInfo semaphore{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        if (vkAllocateCommandBuffers(ctx.device, &alloc, &s.cmd) != VK_SUCCESS || vkCreateFence(ctx.device, &fence, nullptr, &s.fence) != VK_SUCCESS ||
            vkCreateSemaphore(ctx.device, &semaphore, nullptr, &s.acquired) != VK_SUCCESS)
            return makeError(ErrorCode::Device, "cannot make the window's command buffers, fences and semaphores");
    }
    // The one-time upload: rig tables, colours, indices.
    VkCommandBuffer cmd = m->slots[0].cmd;
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkBeginCommandBuffer(cmd, &begin);
    m->rig->recordUpload(cmd);
    const VkBufferCopy vertexCopy{0, 0, vertexBytes}, indexCopy{vertexBytes, 0, indexBytes};
    vkCmdCopyBuffer(cmd, upload.buffer(), m->vertices.buffer(), 1, &vertexCopy);
    vkCmdCopyBuffer(cmd, upload.buffer(), m->indices.buffer(), 1, &indexCopy);
    VkMemoryBarrier uploaded{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    uploaded.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    uploaded.dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_INDEX_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_VERTEX_INPUT_BIT, 0, 1, &uploaded, 0,
                         nullptr, 0, nullptr);
    vkEndCommandBuffer(cmd);
    auto done = m->device->submitAndWait(cmd);
    upload.reset();
    if (!done) return done.error();
    m->rig->releaseUploadBuffers();

    // Timestamps where the queue has them, on the host's clock where they calibrate.
    if (standalone::DeviceClock::of(*m->device)) {
        auto queries = standalone::TimestampQueries::create(*m->device, 2 * kFramesInFlight);
        if (!queries) return queries.error();
        m->queries.emplace(std::move(*queries));
    }

    // The swapchain in an 8-bit UNORM format where there is one: the offline renderer's colours.
    uint32_t formatCount = 0;
    m->wsi.vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice, m->surface, &formatCount, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(formatCount);
    m->wsi.vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice, m->surface, &formatCount, formats.data());
    if (formats.empty()) return makeError(ErrorCode::Device, "the window offers no surface format");
    m->format = formats[0];
    for (const VkSurfaceFormatKHR& f : formats)
        if (f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) m->format = f;
    auto pipeline = preview::PreviewPipeline::create(ctx.device, m->format.format, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    if (!pipeline) return pipeline.error();
    m->pipeline = std::move(*pipeline);
    if (auto made = m->createSwapchain(); !made) return made.error();
    return std::unique_ptr<FaceWindow>(new FaceWindow(std::move(m)));
}

Result<void> FaceWindow::frame(const FrameParams& pose, LatencyClock::time_point arrival, bool readBack) {
    const VkDevice dev = m->ctx.device;
    State::Slot& slot = m->slots[m->next];
    if (VkResult r = vkWaitForFences(dev, 1, &slot.fence, VK_TRUE, UINT64_MAX); r != VK_SUCCESS) return vk::vulkanError("vkWaitForFences", r);
    if (auto reported = m->report(slot); !reported) return reported.error();
    if (auto updated = m->rig->update(m->next, pose); !updated) return updated.error();
    uint32_t image = 0;
    for (int attempt = 0;; ++attempt) {
        if (m->stale) {
            vkDeviceWaitIdle(dev);
            if (auto made = m->createSwapchain(); !made) return made.error();
        }
        const VkResult r = m->wsi.vkAcquireNextImageKHR(dev, m->swapchain, UINT64_MAX, slot.acquired, VK_NULL_HANDLE, &image);
        if (r == VK_SUCCESS || r == VK_SUBOPTIMAL_KHR) {
            m->stale = r == VK_SUBOPTIMAL_KHR;
            break;
        }
        if (r != VK_ERROR_OUT_OF_DATE_KHR || attempt > 0) return vk::vulkanError("vkAcquireNextImageKHR", r);
        m->stale = true;
    }
    vkResetFences(dev, 1, &slot.fence);
    const VkCommandBuffer cmd = slot.cmd;
    vkResetCommandBuffer(cmd, 0);
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkBeginCommandBuffer(cmd, &begin);
    const uint32_t query = 2 * m->next;
    if (m->queries) {
        m->queries->reset(cmd, query, 2);
        m->queries->write(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, query);
    }
    m->rig->record(cmd, m->next, m->output);
    if (m->queries) m->queries->write(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, query + 1);
    m->pipeline->record(cmd, m->framebuffers[image], m->extent, m->vertices.buffer(), m->indices.buffer(), m->indexCount, m->camera, m->background);
    if (readBack) {  // the presentable image, copied out before it is presented
        VkImageMemoryBarrier toCopy{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
        toCopy.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
        toCopy.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
        toCopy.oldLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
        toCopy.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        toCopy.srcQueueFamilyIndex = toCopy.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        toCopy.image = m->images[image];
        toCopy.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 1, &toCopy);
        VkBufferImageCopy copy{};
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        copy.imageExtent = {m->extent.width, m->extent.height, 1};
        vkCmdCopyImageToBuffer(cmd, m->images[image], VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, m->readback.buffer(), 1, &copy);
        VkImageMemoryBarrier toPresent = toCopy;
        toPresent.srcAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
        toPresent.dstAccessMask = 0;
        toPresent.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        toPresent.newLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0, 0, nullptr, 0, nullptr, 1, &toPresent);
        VkMemoryBarrier toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &toHost, 0, nullptr, 0, nullptr);
    }
    if (VkResult r = vkEndCommandBuffer(cmd); r != VK_SUCCESS) return vk::vulkanError("vkEndCommandBuffer", r);
    const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &slot.acquired;
    submit.pWaitDstStageMask = &waitStage;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &m->rendered[image];
    if (VkResult r = vkQueueSubmit(m->device->queue(), 1, &submit, slot.fence); r != VK_SUCCESS) return vk::vulkanError("vkQueueSubmit", r);
    slot.pending = true;
    slot.arrival = arrival;
    slot.submitted = LatencyClock::now();
    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &m->rendered[image];
    present.swapchainCount = 1;
    present.pSwapchains = &m->swapchain;
    present.pImageIndices = &image;
    const VkResult presented = m->wsi.vkQueuePresentKHR(m->device->queue(), &present);
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) m->stale = true;
    else if (presented != VK_SUCCESS) return vk::vulkanError("vkQueuePresentKHR", presented);
    m->next = (m->next + 1) % kFramesInFlight;
    if (readBack) {
        if (VkResult r = vkWaitForFences(dev, 1, &slot.fence, VK_TRUE, UINT64_MAX); r != VK_SUCCESS) return vk::vulkanError("vkWaitForFences", r);
        if (auto reported = m->report(slot); !reported) return reported.error();
    }
    return {};
}

Result<void> FaceWindow::draw(const FrameParams& pose, LatencyClock::time_point arrival) { return frame(pose, arrival, false); }

Result<preview::RgbaImage> FaceWindow::drawAndReadBack(const FrameParams& pose, LatencyClock::time_point arrival) {
    if (!m->options.readBack) return makeError(ErrorCode::InvalidInput, "the window was made without read-back (FaceWindowOptions::readBack)");
    if (auto drawn = frame(pose, arrival, true); !drawn) return drawn.error();
    preview::RgbaImage picture;
    picture.width = static_cast<int>(m->extent.width), picture.height = static_cast<int>(m->extent.height);
    picture.pixels.resize(4ull * m->extent.width * m->extent.height);
    std::memcpy(picture.pixels.data(), m->readback.mapped(), picture.pixels.size());
    if (m->format.format == VK_FORMAT_B8G8R8A8_UNORM || m->format.format == VK_FORMAT_B8G8R8A8_SRGB)
        for (size_t p = 0; p < picture.pixels.size(); p += 4) std::swap(picture.pixels[p], picture.pixels[p + 2]);
    return picture;
}

bool FaceWindow::pollClosed() {
    glfwPollEvents();
    return glfwWindowShouldClose(m->window) == GLFW_TRUE;
}

Result<void> FaceWindow::finish() {
    for (State::Slot& slot : m->slots) {
        if (VkResult r = vkWaitForFences(m->ctx.device, 1, &slot.fence, VK_TRUE, UINT64_MAX); r != VK_SUCCESS) return vk::vulkanError("vkWaitForFences", r);
        if (auto reported = m->report(slot); !reported) return reported.error();
    }
    return {};
}

const std::string& FaceWindow::deviceName() const { return m->device->deviceName(); }
bool FaceWindow::calibratedLatency() const { return m->queries && m->queries->clock().calibrated(); }
std::vector<std::string> FaceWindow::validationMessages() const { return m->device->validationMessages(); }

}  // namespace fd::window
