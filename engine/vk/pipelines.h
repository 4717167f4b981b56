#pragma once
// Shader modules, pipeline layouts, graphics and compute pipelines, descriptor sets.
#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/context.h"
#include "vk/descriptor_allocator.h"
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
// One per SPIR-V module, all with `layout`, made on every core at once (as createGraphicsPipelines).
std::vector<Unique<VkPipeline>> createComputePipelines(VulkanContext& ctx, VkPipelineLayout layout,
                                                       const std::vector<std::vector<uint32_t>>& spirv);

// Everything that varies between the graphics pipelines Obscura makes; the rest is fixed:
// triangle lists, one colour attachment (dynamic rendering), dynamic viewport and scissor.
struct GraphicsPipelineDesc {
    const std::vector<uint32_t>* vertexSpirv = nullptr;
    const std::vector<uint32_t>* fragmentSpirv = nullptr;
    std::vector<VkVertexInputBindingDescription> vertexBindings;
    std::vector<VkVertexInputAttributeDescription> vertexAttributes;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkFormat colorFormat = VK_FORMAT_UNDEFINED;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED; // UNDEFINED: no depth attachment
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;
    bool dynamicCullMode = false; // vkCmdSetCullMode per draw (double-sided materials)
    bool depthTest = true;
    bool depthWrite = true;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    bool alphaBlend = false; // premultiplied-free "over": src alpha, one minus src alpha
};
Unique<VkPipeline> createGraphicsPipeline(VulkanContext& ctx, const GraphicsPipelineDesc& desc);
// The same for several, on as many threads as the machine has cores: lavapipe turns SPIR-V into
// optimised NIR inside vkCreateGraphicsPipelines, on the calling thread (5-10 ms for a mesh
// variant), and pipeline creation is free-threaded in Vulkan. Results in the order of `descs`;
// the first failure is rethrown after every thread has finished.
std::vector<Unique<VkPipeline>> createGraphicsPipelines(VulkanContext& ctx, const std::vector<GraphicsPipelineDesc>& descs);

// A set of `layout` from the context's DescriptorAllocator (descriptor_allocator.h); `descriptors`
// counts what its bindings hold, per type. It returns to its pool when destroyed.
DescriptorSet allocateDescriptorSet(VulkanContext& ctx, VkDescriptorSetLayout layout,
                                    const std::vector<VkDescriptorPoolSize>& descriptors);

// Writes one descriptor; imageView/sampler for image types, buffer for buffer types.
void writeImageDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkImageView view,
                          VkSampler sampler, VkImageLayout layout);
void writeBufferDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                           VkDeviceSize offset, VkDeviceSize range);

} // namespace obscura
