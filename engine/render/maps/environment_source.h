#pragma once
// The environment of OBSCURA_environment's `source` as the shaders sample it
// (shaders/environment.glsl): which ENV_SOURCE variant, the image and sampler it reads, and
// the analytic sky's sun. The map builders and the background pipeline take it from here, so
// the maps and the background show one and the same function of direction.
#include "scene/scene.h"
#include "vk/resources.h"
#include "vk/shader_compiler.h"

namespace obscura {

class GpuScene;
class SceneCubePass;

struct EnvironmentSource {
    int shaderSource = 0;               // ENV_SOURCE: ENV_SKY, ENV_EQUIRECT or ENV_CUBE (shaders/shader_interface.h)
    const Image* image = nullptr;       // the equirect image or cube (null for the sky)
    VkSampler sampler = VK_NULL_HANDLE; // how `image` is read (textureLod 0: no mip level)
    glm::vec3 sunDirection{0};          // world, unit: the sky's sun
    Unique<VkSampler> ownedSampler;     // the equirect sampler (wraps in longitude, clamps at the poles)
    glm::vec3 uniformRadiance{0};       // ENV_UNIFORM: the radiance in every direction
    // The defines that compile shaders/environment.glsl for this source: ENV_SOURCE and, for the
    // uniform source, ENV_UNIFORM_COLOR.
    ShaderDefines defines() const;
};

// The scene's OBSCURA_environment source; without one, the analytic sky (what the pbr mode's
// image-based light uses then; the plan refuses the other maps without a source). `sceneCube` is
// required for the source "scene" (the cube it renders from the node).
EnvironmentSource resolveEnvironmentSource(VulkanContext& ctx, GpuScene& gpuScene, const scene::Scene& scene,
                                           const SceneCubePass* sceneCube);

} // namespace obscura
