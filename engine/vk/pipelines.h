#pragma once
// Shader modules, pipeline layouts and compute pipelines.
#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/context.h"
#include "vk/handle.h"

namespace obscura {

Unique<VkShaderModule> createShaderModule(VulkanContext& ctx, const std::vector<uint32_t>& spirv);

struct DescriptorBinding {
    uint32_t binding;
    VkDescriptorType type;
    VkShaderStageFlags stages;
};
Unique<VkDescriptorSetLayout> createDescriptorSetLayout(VulkanContext& ctx, const std::vector<DescriptorBinding>& bindings);
Unique<VkPipelineLayout> createPipelineLayout(VulkanContext& ctx, const std::vector<VkDescriptorSetLayout>& sets,
                                              uint32_t pushConstantBytes, VkShaderStageFlags pushStages);
Unique<VkPipeline> createComputePipeline(VulkanContext& ctx, VkPipelineLayout layout, const std::vector<uint32_t>& spirv);

// A descriptor pool sized for `sets` sets of the given bindings (each binding counted per set).
Unique<VkDescriptorPool> createDescriptorPool(VulkanContext& ctx, uint32_t sets, const std::vector<VkDescriptorPoolSize>& sizes);
VkDescriptorSet allocateDescriptorSet(VulkanContext& ctx, VkDescriptorPool pool, VkDescriptorSetLayout layout);

// Writes one descriptor; imageView/sampler for image types, buffer for buffer types.
void writeImageDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                          VkImageView view, VkSampler sampler, VkImageLayout layout);
void writeBufferDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                           VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range);

} // namespace obscura
