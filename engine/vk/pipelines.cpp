#include "vk/pipelines.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <thread>

#include "util/error.h"
#include "vk/check.h"

namespace obscura {

Unique<VkShaderModule> createShaderModule(VulkanContext& ctx, const std::vector<uint32_t>& spirv) {
    VkDevice device = ctx.device();
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = spirv.size() * sizeof(uint32_t);
    info.pCode = spirv.data();
    VkShaderModule module = VK_NULL_HANDLE;
    VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module));
    return Unique<VkShaderModule>(module, [device](VkShaderModule m) { vkDestroyShaderModule(device, m, nullptr); });
}

Unique<VkDescriptorSetLayout> createDescriptorSetLayout(VulkanContext& ctx, const std::vector<DescriptorBinding>& bindings) {
    VkDevice device = ctx.device();
    std::vector<VkDescriptorSetLayoutBinding> vkBindings;
    for (const auto& b : bindings) vkBindings.push_back({b.binding, b.type, 1, b.stages, nullptr});
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = uint32_t(vkBindings.size());
    info.pBindings = vkBindings.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout));
    return Unique<VkDescriptorSetLayout>(layout,
                                         [device](VkDescriptorSetLayout l) { vkDestroyDescriptorSetLayout(device, l, nullptr); });
}

Unique<VkPipelineLayout> createPipelineLayout(VulkanContext& ctx, const std::vector<VkDescriptorSetLayout>& sets,
                                              uint32_t pushConstantBytes, VkShaderStageFlags pushStages) {
    VkDevice device = ctx.device();
    VkPushConstantRange range{pushStages, 0, pushConstantBytes};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = uint32_t(sets.size());
    info.pSetLayouts = sets.data();
    info.pushConstantRangeCount = pushConstantBytes ? 1 : 0;
    info.pPushConstantRanges = &range;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VK_CHECK(vkCreatePipelineLayout(device, &info, nullptr, &layout));
    return Unique<VkPipelineLayout>(layout, [device](VkPipelineLayout l) { vkDestroyPipelineLayout(device, l, nullptr); });
}

Unique<VkPipeline> createComputePipeline(VulkanContext& ctx, VkPipelineLayout layout, const std::vector<uint32_t>& spirv) {
    VkDevice device = ctx.device();
    Unique<VkShaderModule> module = createShaderModule(ctx, spirv);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    info.layout = layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    VK_CHECK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    return Unique<VkPipeline>(pipeline, [device](VkPipeline p) { vkDestroyPipeline(device, p, nullptr); });
}

namespace {
constexpr VkColorComponentFlags kRgba =
    VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
constexpr VkPipelineColorBlendAttachmentState kNoBlend{.colorWriteMask = kRgba};
// "Over": colour = src alpha * src + (1 - src alpha) * dst; alpha = src + (1 - src alpha) * dst.
constexpr VkPipelineColorBlendAttachmentState kOverBlend{.blendEnable = VK_TRUE,
                                                         .srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA,
                                                         .dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
                                                         .colorBlendOp = VK_BLEND_OP_ADD,
                                                         .srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE,
                                                         .dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
                                                         .alphaBlendOp = VK_BLEND_OP_ADD,
                                                         .colorWriteMask = kRgba};
} // namespace

Unique<VkPipeline> createGraphicsPipeline(VulkanContext& ctx, const GraphicsPipelineDesc& desc) {
    VkDevice device = ctx.device();
    if (!desc.vertexSpirv || !desc.fragmentSpirv)
        throw DeviceError("createGraphicsPipeline: a vertex and a fragment shader are needed");
    Unique<VkShaderModule> vs = createShaderModule(ctx, *desc.vertexSpirv), fs = createShaderModule(ctx, *desc.fragmentSpirv);
    VkPipelineShaderStageCreateInfo stages[2]{};
    stages[0] = {
        VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vs, "main", nullptr};
    stages[1] = {
        VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, fs, "main", nullptr};

    VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertexInput.vertexBindingDescriptionCount = uint32_t(desc.vertexBindings.size());
    vertexInput.pVertexBindingDescriptions = desc.vertexBindings.data();
    vertexInput.vertexAttributeDescriptionCount = uint32_t(desc.vertexAttributes.size());
    vertexInput.pVertexAttributeDescriptions = desc.vertexAttributes.data();
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = desc.cullMode;
    raster.frontFace = desc.frontFace;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = desc.samples;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = desc.depthTest ? VK_TRUE : VK_FALSE;
    depth.depthWriteEnable = desc.depthWrite ? VK_TRUE : VK_FALSE;
    depth.depthCompareOp = desc.depthCompare;
    const VkPipelineColorBlendAttachmentState blendAttachment = desc.alphaBlend ? kOverBlend : kNoBlend;
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = 1;
    blend.pAttachments = &blendAttachment;
    std::vector<VkDynamicState> dynamics = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    if (desc.dynamicCullMode) dynamics.push_back(VK_DYNAMIC_STATE_CULL_MODE);
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = uint32_t(dynamics.size());
    dynamic.pDynamicStates = dynamics.data();

    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &desc.colorFormat;
    rendering.depthAttachmentFormat = desc.depthFormat;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = desc.layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    VK_CHECK(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    return Unique<VkPipeline>(pipeline, [device](VkPipeline p) { vkDestroyPipeline(device, p, nullptr); });
}

namespace {

// job(0) .. job(count - 1) on as many threads as the machine has cores (this one included);
// the first failure is rethrown once every thread has finished.
void onEveryCore(size_t count, const std::function<void(size_t)>& job) {
    std::vector<std::exception_ptr> failures(count);
    std::atomic<size_t> next{0};
    auto work = [&] {
        for (size_t i = next++; i < count; i = next++) {
            try {
                job(i);
            } catch (...) {
                failures[i] = std::current_exception();
            }
        }
    };
    const size_t cores = std::max(1u, std::thread::hardware_concurrency());
    {
        std::vector<std::jthread> threads;
        for (size_t t = 1; t < std::min(cores, count); ++t) threads.emplace_back(work);
        work();
    }
    for (const auto& f : failures)
        if (f) std::rethrow_exception(f);
}

} // namespace

std::vector<Unique<VkPipeline>> createGraphicsPipelines(VulkanContext& ctx, const std::vector<GraphicsPipelineDesc>& descs) {
    std::vector<Unique<VkPipeline>> pipelines(descs.size());
    onEveryCore(descs.size(), [&](size_t i) { pipelines[i] = createGraphicsPipeline(ctx, descs[i]); });
    return pipelines;
}

std::vector<Unique<VkPipeline>> createComputePipelines(VulkanContext& ctx, VkPipelineLayout layout,
                                                       const std::vector<std::vector<uint32_t>>& spirv) {
    std::vector<Unique<VkPipeline>> pipelines(spirv.size());
    onEveryCore(spirv.size(), [&](size_t i) { pipelines[i] = createComputePipeline(ctx, layout, spirv[i]); });
    return pipelines;
}

DescriptorSet allocateDescriptorSet(VulkanContext& ctx, VkDescriptorSetLayout layout,
                                    const std::vector<VkDescriptorPoolSize>& descriptors) {
    return ctx.descriptors().allocate(layout, descriptors);
}

namespace {
// One descriptor of `set`: an image (imageInfo) or a buffer (bufferInfo).
void writeDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                     const VkDescriptorImageInfo* imageInfo, const VkDescriptorBufferInfo* bufferInfo) {
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set;
    write.dstBinding = binding;
    write.descriptorCount = 1;
    write.descriptorType = type;
    write.pImageInfo = imageInfo;
    write.pBufferInfo = bufferInfo;
    vkUpdateDescriptorSets(ctx.device(), 1, &write, 0, nullptr);
}
} // namespace

void writeImageDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkImageView view,
                          VkSampler sampler, VkImageLayout layout) {
    const VkDescriptorImageInfo image{sampler, view, layout};
    writeDescriptor(ctx, set, binding, type, &image, nullptr);
}

void writeBufferDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                           VkDeviceSize offset, VkDeviceSize range) {
    const VkDescriptorBufferInfo info{buffer, offset, range};
    writeDescriptor(ctx, set, binding, type, nullptr, &info);
}

} // namespace obscura
