#include "render/maps/scene_cube_pass.h"

#include <cstring>

#include "render/gpu_types.h"
#include "render/maps/cube_faces.h"
#include "render/maps/map_passes.h"
#include "util/error.h"
#include "vk/pipelines.h"

namespace obscura {
namespace {

constexpr VkFormat kCubeFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

} // namespace

ViewSetup SceneCubePass::faceView(glm::dvec3 origin, int face, float znear) {
    const glm::dvec3 forward = cubeDirection(face, {0, 0});
    const glm::dvec3 right = cubeDirection(face, {1, 0}) - forward;
    const glm::dvec3 up = forward - cubeDirection(face, {0, 1});
    ViewSetup v;
    const glm::dvec3 rows[3] = {right, up, -forward};
    v.view = glm::dmat4(1.0);
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) v.view[c][r] = rows[r][c];
        v.view[3][r] = -glm::dot(rows[r], origin);
    }
    v.projection = vulkanPerspective(glm::radians(90.0f), 1.0f, znear, 0.0f);
    return v;
}

SceneCubePass::SceneCubePass(VulkanContext& ctx, ShaderCompiler& compiler, const scene::Scene& scene) {
    const auto& env = *scene.environment;
    node_ = env.sceneNode;
    bool found = false;
    for (const auto& inst : scene.instances)
        if (inst.node == node_) {
            origin_ = glm::dvec3(glm::dmat4(inst.world)[3]);
            found = true;
            break;
        }
    if (!found)
        throw InputError(scene.source.string() + ": extensions.OBSCURA_environment.source.scene.node: node " +
                         std::to_string(node_) + " has no mesh in the default scene (its position is the cube's centre)");
    const auto& cube = env.map(scene::GeneratedMap::CubeMap);
    const auto& sphere = env.map(scene::GeneratedMap::SphereMap);
    size_ = uint32_t(cube.requested ? cube.size : sphere.requested ? sphere.size : 256);
    const double diagonal = glm::length(glm::dvec3(scene.boundsMax - scene.boundsMin));
    znear_ = float(std::max(diagonal * 1e-3, 1e-4));
    sun_ = skySunDirection(scene);

    ImageDesc desc;
    desc.width = desc.height = size_;
    desc.format = kCubeFormat;
    desc.layers = 6;
    desc.cube = true;
    desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    cube_ = createImage(ctx, desc);
    storageView_ =
        createImageView(ctx, cube_.image, VK_IMAGE_VIEW_TYPE_2D_ARRAY, kCubeFormat, VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 6);
    for (uint32_t f = 0; f < 6; ++f)
        faceViews_[f] =
            createImageView(ctx, cube_.image, VK_IMAGE_VIEW_TYPE_2D, kCubeFormat, VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, f, 1);
    ImageDesc d;
    d.width = d.height = size_;
    d.format = kDepthFormat;
    d.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    depth_ = createImage(ctx, d);
    SamplerDesc sd;
    sd.useMips = false;
    sd.wrapU = sd.wrapV = sd.wrapW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler_ = createSampler(ctx, sd);

    skyLayout_ = createDescriptorSetLayout(ctx, {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
    skyPipelineLayout_ = createPipelineLayout(ctx, {skyLayout_}, sizeof(gpu::EnvironmentMapParams), VK_SHADER_STAGE_COMPUTE_BIT);
    skyPipeline_ = createComputePipeline(
        ctx, skyPipelineLayout_,
        compiler.compile(ShaderStage::Compute, "cube_map.comp",
                         {{"MAP_FORMAT", "rgba16f"}, {"MAP_SAMPLES", "1"}, {"ENV_SOURCE", std::to_string(ENV_SKY)}}));
    skySet_ = allocateDescriptorSet(ctx, skyLayout_, {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1}});
    writeImageDescriptor(ctx, skySet_, 0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, storageView_, VK_NULL_HANDLE,
                         VK_IMAGE_LAYOUT_GENERAL);
}

void SceneCubePass::drawWith(SceneDraws& draws) {
    draws_ = &draws;
    pipelines_ = draws.createPipelines({kCubeFormat, kDepthFormat, VK_SAMPLE_COUNT_1_BIT, /*mirroredView=*/true});
    for (auto& frame : faceFrames_) frame = draws.createFrameUniforms();
}

bool SceneCubePass::record(VkCommandBuffer cmd, const std::vector<scene::Light>& lights, GpuTimer& timer, uint32_t& interval,
                           std::vector<PassTiming>& passes) {
    std::array<GpuFrameData, 6> frames{};
    for (int f = 0; f < 6; ++f) frames[f] = SceneDraws::frameData(faceView(origin_, f, znear_), lights);
    if (builds_ > 0 && std::memcmp(frames.data(), builtFrames_.data(), sizeof(frames)) == 0) return false;
    builtFrames_ = frames;
    for (int f = 0; f < 6; ++f) faceFrames_[f].write(frames[f]);

    timer.begin(cmd, interval);
    const VkPipelineStageFlags2 compute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    const VkPipelineStageFlags2 colorOut = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    const VkPipelineStageFlags2 depthStages =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    // 1. The background: the analytic sky in every texel.
    transitionImage(cmd, cube_,
                    {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, compute,
                     VK_ACCESS_2_MEMORY_READ_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
    gpu::EnvironmentMapParams push{};
    push.eyeToWorld[0] = {1, 0, 0, 0};
    push.eyeToWorld[1] = {0, 1, 0, 0};
    push.eyeToWorld[2] = {0, 0, 1, 0};
    push.sunDirection = glm::vec4(sun_, 0);
    push.sizes = glm::ivec4(int(size_), 1, 0, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, skyPipeline_);
    const VkDescriptorSet skySet = skySet_;
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, skyPipelineLayout_, 0, 1, &skySet, 0, nullptr);
    vkCmdPushConstants(cmd, skyPipelineLayout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
    vkCmdDispatch(cmd, (size_ + 7) / 8, (size_ + 7) / 8, 6);
    transitionImage(cmd, cube_,
                    {VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, compute, colorOut,
                     VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
    // 2. The scene over it, one pass per face.
    DrawFilter filter;
    filter.skipNode = node_;
    filter.skipEnvironmentMaps = true;
    for (int f = 0; f < 6; ++f) {
        transitionImage(cmd, depth_,
                        {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, depthStages, depthStages,
                         VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                         VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
        VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        color.imageView = faceViews_[size_t(f)];
        color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
        color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        depth.imageView = depth_.view;
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        depth.clearValue.depthStencil = {1.0f, 0};
        VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
        rendering.renderArea = {{0, 0}, {size_, size_}};
        rendering.layerCount = 1;
        rendering.colorAttachmentCount = 1;
        rendering.pColorAttachments = &color;
        rendering.pDepthAttachment = &depth;
        vkCmdBeginRendering(cmd, &rendering);
        draws_->record(cmd, faceView(origin_, f, znear_), faceFrames_[size_t(f)].set(), pipelines_, {size_, size_}, filter);
        vkCmdEndRendering(cmd);
    }
    transitionImage(cmd, cube_,
                    {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, colorOut,
                     compute | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    timer.end(cmd, interval);
    interval++;
    passes.push_back({"build sceneCube", "graphics", 0});
    builds_++;
    return true;
}

} // namespace obscura
