#pragma once
// Buffers, images, views and samplers. Each buffer and image owns its range of device memory,
// placed in a shared block by the context's MemoryAllocator (memory_allocator.h).
#include <cstdint>
#include <vulkan/vulkan.h>

#include "vk/context.h"
#include "vk/handle.h"

namespace obscura {

struct Buffer {
    MemoryAllocation memory; // declared first, so the buffer is destroyed before its range is reused
    Unique<VkBuffer> buffer;
    void* mapped = nullptr; // host-visible buffers (and device-local ones the host sees) stay mapped for their lifetime
    VkDeviceSize size = 0;
};

enum class MemoryUse { DeviceLocal, HostVisible };

Buffer createBuffer(VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use);

struct ImageDesc {
    uint32_t width = 1, height = 1;
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    uint32_t mipLevels = 1;
    uint32_t layers = 1;
    bool cube = false;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

struct Image {
    MemoryAllocation memory; // declared first, so the image is destroyed before its range is reused
    Unique<VkImage> image;
    Unique<VkImageView> view; // all mips and layers; a cube view for cube images
    ImageDesc desc;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    VkDeviceSize bytes = 0;
};

Image createImage(VulkanContext& ctx, const ImageDesc& desc);
Unique<VkImageView> createImageView(VulkanContext& ctx, VkImage image, VkImageViewType type, VkFormat format,
                                    VkImageAspectFlags aspect, uint32_t baseMip, uint32_t mipCount, uint32_t baseLayer,
                                    uint32_t layerCount);

struct SamplerDesc {
    VkFilter magFilter = VK_FILTER_LINEAR;
    VkFilter minFilter = VK_FILTER_LINEAR;
    VkSamplerMipmapMode mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    bool useMips = true;
    VkSamplerAddressMode wrapU = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    VkSamplerAddressMode wrapV = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    VkSamplerAddressMode wrapW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    float maxAnisotropy = 1.0f;
};
Unique<VkSampler> createSampler(VulkanContext& ctx, const SamplerDesc& desc);

uint32_t mipLevelCount(uint32_t width, uint32_t height);
bool isDepthFormat(VkFormat format);
uint32_t bytesPerTexel(VkFormat format);

} // namespace obscura
