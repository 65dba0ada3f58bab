#include <facedrive/preview/device_image.h>

#include <volk.h>

#include <facedrive/vulkan/vulkan_result.h>

namespace fd::preview {

Result<DeviceImage> createDeviceImage(const vk::DeviceContext& ctx, VkFormat format, uint32_t width, uint32_t height, VkImageUsageFlags usage,
                                      VkImageAspectFlags aspect) {
    DeviceImage made;
    auto fail = [&](const char* call, VkResult r) {
        destroyDeviceImage(ctx.device, made);
        return vk::vulkanError(call, r);
    };
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    if (VkResult r = vkCreateImage(ctx.device, &info, nullptr, &made.image); r != VK_SUCCESS) return fail("vkCreateImage", r);
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(ctx.device, made.image, &req);
    VkPhysicalDeviceMemoryProperties props;
    vkGetPhysicalDeviceMemoryProperties(ctx.physicalDevice, &props);
    uint32_t type = UINT32_MAX;
    for (uint32_t i = 0; i < props.memoryTypeCount && type == UINT32_MAX; ++i)
        if ((req.memoryTypeBits & (1u << i)) && (props.memoryTypes[i].propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)) type = i;
    for (uint32_t i = 0; i < props.memoryTypeCount && type == UINT32_MAX; ++i)
        if (req.memoryTypeBits & (1u << i)) type = i;
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = type;
    if (VkResult r = vkAllocateMemory(ctx.device, &alloc, nullptr, &made.memory); r != VK_SUCCESS) return fail("vkAllocateMemory", r);
    if (VkResult r = vkBindImageMemory(ctx.device, made.image, made.memory, 0); r != VK_SUCCESS) return fail("vkBindImageMemory", r);
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = made.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {aspect, 0, 1, 0, 1};
    if (VkResult r = vkCreateImageView(ctx.device, &view, nullptr, &made.view); r != VK_SUCCESS) return fail("vkCreateImageView", r);
    return made;
}

void destroyDeviceImage(VkDevice device, DeviceImage& image) {
    if (image.view) vkDestroyImageView(device, image.view, nullptr);
    if (image.image) vkDestroyImage(device, image.image, nullptr);
    if (image.memory) vkFreeMemory(device, image.memory, nullptr);
    image = {};
}

}  // namespace fd::preview
