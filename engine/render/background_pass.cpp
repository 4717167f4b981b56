#include "render/background_pass.h"

#include "render/gpu_scene.h"
#include "vk/check.h"
#include "vk/pipelines.h"

namespace obscura {
namespace {

// Twin of shaders/background.glsl's BackgroundParams.
struct BackgroundPushConstants {
    glm::mat4 clipToWorldDirection{1};
    glm::vec4 sunDirection{0};
};
static_assert(sizeof(BackgroundPushConstants) <= 128, "push constants must fit the 128-byte minimum");

} // namespace

BackgroundPass::BackgroundPass(VulkanContext& ctx, ShaderCompiler& compiler, GpuScene& gpuScene, const scene::Scene& scene,
                               const SceneCubePass* sceneCube, VkFormat colorFormat, VkFormat depthFormat,
                               VkSampleCountFlagBits samples)
    : source_(resolveEnvironmentSource(ctx, gpuScene, scene, sceneCube)) {
    std::vector<VkDescriptorSetLayout> sets;
    if (source_.image) { // environment.glsl reads its image at set 0, binding 1
        setLayout_ = createDescriptorSetLayout(ctx, {{1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}});
        pool_ = createDescriptorPool(ctx, 1, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}});
        set_ = allocateDescriptorSet(ctx, pool_, setLayout_);
        writeImageDescriptor(ctx, set_, 1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, source_.image->view, source_.sampler,
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        sets.push_back(setLayout_);
    }
    pipelineLayout_ = createPipelineLayout(ctx, sets, sizeof(BackgroundPushConstants),
                                           VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT);

    const ShaderDefines defines{{"ENV_SOURCE", std::to_string(source_.shaderSource)}};
    Unique<VkShaderModule> vs = createShaderModule(ctx, compiler.compile(ShaderStage::Vertex, "background.vert", defines));
    Unique<VkShaderModule> fs = createShaderModule(ctx, compiler.compile(ShaderStage::Fragment, "background.frag", defines));
    VkPipelineShaderStageCreateInfo stages[2]{};
    stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vs, "main", nullptr};
    stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, fs, "main", nullptr};
    VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = samples;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = VK_FALSE; // drawn first, over the cleared depth, which it leaves as it is
    depth.depthWriteEnable = VK_FALSE;
    VkPipelineColorBlendAttachmentState blendAttachment{};
    blendAttachment.colorWriteMask = 0xF;
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = 1;
    blend.pAttachments = &blendAttachment;
    VkDynamicState dynamics[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamics;
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &colorFormat;
    rendering.depthAttachmentFormat = depthFormat;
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
    info.layout = pipelineLayout_;
    VkDevice device = ctx.device();
    VkPipeline pipeline = VK_NULL_HANDLE;
    VK_CHECK(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    pipeline_ = Unique<VkPipeline>(pipeline, [device](VkPipeline p) { vkDestroyPipeline(device, p, nullptr); });
}

void BackgroundPass::record(VkCommandBuffer cmd, const ViewSetup& view, VkExtent2D extent) const {
    VkViewport viewport{0, 0, float(extent.width), float(extent.height), 0, 1};
    VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    // Composed in double: the inverse of a projection with a tiny near plane loses digits in float.
    const glm::dmat4 eyeToWorldRotation(glm::dmat3(glm::inverse(view.view)));
    BackgroundPushConstants push;
    push.clipToWorldDirection = glm::mat4(eyeToWorldRotation * glm::inverse(glm::dmat4(view.projection)));
    push.sunDirection = glm::vec4(source_.sunDirection, 0.0f);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    if (set_) vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1, &set_, 0, nullptr);
    vkCmdPushConstants(cmd, pipelineLayout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
    vkCmdDraw(cmd, 3, 1, 0, 0);
}

} // namespace obscura
