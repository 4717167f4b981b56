#include "render/background_pass.h"

#include "render/gpu_scene.h"
#include "render/gpu_types.h"
#include "vk/pipelines.h"

namespace obscura {
using BackgroundPushConstants = gpu::BackgroundParams; // shaders/shader_interface.h
static_assert(sizeof(BackgroundPushConstants) <= 128, "push constants must fit the 128-byte minimum");

BackgroundPass::BackgroundPass(VulkanContext& ctx, ShaderCompiler& compiler, GpuScene& gpuScene, const scene::Scene& scene,
                               const SceneCubePass* sceneCube, VkFormat colorFormat, VkFormat depthFormat,
                               VkSampleCountFlagBits samples)
    : source_(resolveEnvironmentSource(ctx, gpuScene, scene, sceneCube)) {
    std::vector<VkDescriptorSetLayout> sets;
    if (source_.image) { // environment.glsl reads its image at set 0, BINDING_MAP_ENVIRONMENT
        setLayout_ = createDescriptorSetLayout(
            ctx, {{BINDING_MAP_ENVIRONMENT, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}});
        set_ = allocateDescriptorSet(ctx, setLayout_, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}});
        writeImageDescriptor(ctx, set_, BINDING_MAP_ENVIRONMENT, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, source_.image->view,
                             source_.sampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        sets.push_back(setLayout_);
    }
    pipelineLayout_ = createPipelineLayout(ctx, sets, sizeof(BackgroundPushConstants),
                                           VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT);

    const ShaderDefines defines = source_.defines();
    const auto vertex = compiler.compile(ShaderStage::Vertex, "background.vert", defines);
    const auto fragment = compiler.compile(ShaderStage::Fragment, "background.frag", defines);
    GraphicsPipelineDesc desc; // no vertex input: the triangle comes from gl_VertexIndex
    desc.vertexSpirv = &vertex;
    desc.fragmentSpirv = &fragment;
    desc.layout = pipelineLayout_;
    desc.colorFormat = colorFormat;
    desc.depthFormat = depthFormat;
    desc.samples = samples;
    desc.cullMode = VK_CULL_MODE_NONE;
    desc.depthTest = true; // at the far plane (depth 1): only where the cleared depth is left
    desc.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    desc.depthWrite = false; // the blended meshes drawn after it test against the opaque ones
    pipeline_ = createGraphicsPipeline(ctx, desc);
}

void BackgroundPass::record(VkCommandBuffer cmd, const ViewSetup& view, VkExtent2D extent) const {
    VkViewport viewport{0, 0, float(extent.width), float(extent.height), 0, 1};
    VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    // Composed in double: the inverse of a projection with a tiny near plane loses digits in float.
    const glm::dmat4 eyeToWorldRotation(glm::dmat3(glm::inverse(view.view)));
    BackgroundPushConstants push{};
    push.clipToWorldDirection = glm::mat4(eyeToWorldRotation * glm::inverse(glm::dmat4(view.projection)));
    push.sunDirection = glm::vec4(source_.sunDirection, 0.0f);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    if (const VkDescriptorSet set = set_)
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, pipelineLayout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
    vkCmdDraw(cmd, 3, 1, 0, 0);
}

} // namespace obscura
