#pragma once
// The environment background (OBSCURA_environment.background "environment"): a full-screen
// triangle drawn first in the scene pass, each pixel showing the environment in its view
// direction with the function the maps are built from (shaders/background.frag,
// shaders/environment.glsl). Created only when the render plan asks for it.
#include "render/camera.h"
#include "render/maps/environment_source.h"
#include "scene/scene.h"
#include "vk/resources.h"
#include "vk/shader_compiler.h"

namespace obscura {

class GpuScene;
class SceneCubePass;

class BackgroundPass {
public:
    BackgroundPass(VulkanContext& ctx, ShaderCompiler& compiler, GpuScene& gpuScene, const scene::Scene& scene,
                   const SceneCubePass* sceneCube, VkFormat colorFormat, VkFormat depthFormat, VkSampleCountFlagBits samples);
    // Inside the scene pass's dynamic rendering, before the meshes (it sets viewport and scissor).
    void record(VkCommandBuffer cmd, const ViewSetup& view, VkExtent2D extent) const;

private:
    EnvironmentSource source_;
    Unique<VkDescriptorSetLayout> setLayout_;
    Unique<VkPipelineLayout> pipelineLayout_;
    Unique<VkDescriptorPool> pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    Unique<VkPipeline> pipeline_;
};

} // namespace obscura
