#pragma once
// The environment background (OBSCURA_environment.background "environment"): a full-screen
// triangle at the far plane, drawn in the scene pass after the opaque geometry and before the
// blended one, each pixel showing the environment in its view direction with the function the
// maps are built from (shaders/background.frag, shaders/environment.glsl). Its depth test
// (less or equal, against the cleared 1) keeps it to the pixels no opaque geometry covers, and
// lavapipe tests depth before running a shader that neither writes depth nor discards, so the
// covered pixels never run the sky. Created only when the render plan asks for it.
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
    // Inside the scene pass's dynamic rendering, after the opaque meshes and before the blended
    // ones (it sets viewport and scissor).
    void record(VkCommandBuffer cmd, const ViewSetup& view, VkExtent2D extent) const;

private:
    EnvironmentSource source_;
    Unique<VkDescriptorSetLayout> setLayout_;
    Unique<VkPipelineLayout> pipelineLayout_;
    DescriptorSet set_;
    Unique<VkPipeline> pipeline_;
};

} // namespace obscura
