#include "vk/resources.h"

#include <algorithm>
#include <bit>

#include "vk/check.h"

namespace obscura {
namespace {

VkMemoryPropertyFlags wantedFlags(MemoryUse use) {
    return use == MemoryUse::HostVisible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                         : VkMemoryPropertyFlags(VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
}

} // namespace

Buffer createBuffer(VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use) {
    VkDevice device = ctx.device();
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = std::max<VkDeviceSize>(size, 16);
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer raw = VK_NULL_HANDLE;
    VK_CHECK(vkCreateBuffer(device, &info, nullptr, &raw));
    Buffer buffer;
    buffer.buffer = Unique<VkBuffer>(raw, [device](VkBuffer b) { vkDestroyBuffer(device, b, nullptr); });
    buffer.size = size;
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device, raw, &req);
    buffer.memory = ctx.memory().allocate(req, wantedFlags(use), ResourceKind::Buffer);
    VK_CHECK(vkBindBufferMemory(device, raw, buffer.memory.memory(), buffer.memory.offset()));
    // Mapped whenever the host sees the memory coherently (memory_allocator.h): every HostVisible
    // buffer, and device-local ones on lavapipe or an integrated GPU.
    buffer.mapped = buffer.memory.mapped();
    return buffer;
}

bool isDepthFormat(VkFormat format) {
    return format == VK_FORMAT_D32_SFLOAT || format == VK_FORMAT_D24_UNORM_S8_UINT || format == VK_FORMAT_D16_UNORM ||
           format == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

uint32_t bytesPerTexel(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_B10G11R11_UFLOAT_PACK32:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_R32_SFLOAT: return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT: return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT: return 16;
    default: return 4;
    }
}

uint32_t mipLevelCount(uint32_t width, uint32_t height) { return uint32_t(std::bit_width(std::max(width, height))); }

Unique<VkImageView> createImageView(VulkanContext& ctx, VkImage image, VkImageViewType type, VkFormat format,
                                    VkImageAspectFlags aspect, uint32_t baseMip, uint32_t mipCount, uint32_t baseLayer,
                                    uint32_t layerCount) {
    VkDevice device = ctx.device();
    VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    info.image = image;
    info.viewType = type;
    info.format = format;
    info.subresourceRange = {aspect, baseMip, mipCount, baseLayer, layerCount};
    VkImageView view = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(device, &info, nullptr, &view));
    return Unique<VkImageView>(view, [device](VkImageView v) { vkDestroyImageView(device, v, nullptr); });
}

Image createImage(VulkanContext& ctx, const ImageDesc& desc) {
    const auto& limits = ctx.limits();
    const uint32_t maxDim = desc.cube ? limits.maxImageDimensionCube : limits.maxImageDimension2D;
    if (desc.width == 0 || desc.height == 0 || desc.width > maxDim || desc.height > maxDim)
        throw DeviceError("image size " + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                          " is outside this device's limit of 1.." + std::to_string(maxDim));
    VkDevice device = ctx.device();
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.flags = desc.cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0;
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = desc.format;
    info.extent = {desc.width, desc.height, 1};
    info.mipLevels = desc.mipLevels;
    info.arrayLayers = desc.layers;
    info.samples = desc.samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = desc.usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage raw = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImage(device, &info, nullptr, &raw));
    Image image;
    image.image = Unique<VkImage>(raw, [device](VkImage i) { vkDestroyImage(device, i, nullptr); });
    image.desc = desc;
    image.aspect = isDepthFormat(desc.format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device, raw, &req);
    image.memory = ctx.memory().allocate(req, wantedFlags(MemoryUse::DeviceLocal), ResourceKind::Image);
    image.bytes = req.size;
    VK_CHECK(vkBindImageMemory(device, raw, image.memory.memory(), image.memory.offset()));
    VkImageViewType type =
        desc.cube ? VK_IMAGE_VIEW_TYPE_CUBE : (desc.layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D);
    image.view = createImageView(ctx, raw, type, desc.format, image.aspect, 0, desc.mipLevels, 0, desc.layers);
    return image;
}

Unique<VkSampler> createSampler(VulkanContext& ctx, const SamplerDesc& desc) {
    VkDevice device = ctx.device();
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = desc.magFilter;
    info.minFilter = desc.minFilter;
    info.mipmapMode = desc.mipmapMode;
    info.addressModeU = desc.wrapU;
    info.addressModeV = desc.wrapV;
    info.addressModeW = desc.wrapW;
    info.maxLod = desc.useMips ? VK_LOD_CLAMP_NONE : 0.0f;
    info.anisotropyEnable = desc.maxAnisotropy > 1.0f;
    info.maxAnisotropy = std::min(desc.maxAnisotropy, ctx.limits().maxSamplerAnisotropy);
    VkSampler sampler = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSampler(device, &info, nullptr, &sampler));
    return Unique<VkSampler>(sampler, [device](VkSampler s) { vkDestroySampler(device, s, nullptr); });
}

} // namespace obscura
