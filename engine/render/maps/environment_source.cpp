#include "render/maps/environment_source.h"

#include <cstdio>

#include "render/gpu_scene.h"
#include "render/gpu_types.h"
#include "render/maps/map_passes.h"
#include "render/maps/scene_cube_pass.h"
#include "util/error.h"

namespace obscura {

EnvironmentSource resolveEnvironmentSource(VulkanContext& ctx, GpuScene& gpuScene, const scene::Scene& scene,
                                           const SceneCubePass* sceneCube) {
    EnvironmentSource out;
    out.sunDirection = skySunDirection(scene);
    out.shaderSource = ENV_SKY;
    if (!scene.environment || !scene.environment->hasSource) return out;
    const auto& env = *scene.environment;
    switch (env.sourceKind) {
    case scene::EnvironmentSourceKind::Uniform:
        out.shaderSource = ENV_UNIFORM;
        out.uniformRadiance = env.uniformRadiance;
        break;
    case scene::EnvironmentSourceKind::ProceduralSky: out.shaderSource = ENV_SKY; break;
    case scene::EnvironmentSourceKind::Equirect: {
        out.shaderSource = ENV_EQUIRECT;
        out.image = &gpuScene.texture2D(env.equirectImage, true);
        SamplerDesc desc;
        desc.wrapV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        out.ownedSampler = createSampler(ctx, desc);
        out.sampler = out.ownedSampler;
        break;
    }
    case scene::EnvironmentSourceKind::CubeFaces:
        out.shaderSource = ENV_CUBE;
        out.image = &gpuScene.cubeTexture(env.cubeFaces, true, "extensions.OBSCURA_environment.source.cubeFaces");
        out.sampler = gpuScene.cubeSampler();
        break;
    case scene::EnvironmentSourceKind::SceneNode: // the cube rendered from the node (scene_cube_pass.h)
        if (!sceneCube) throw DeviceError("the scene as environment needs the scene cube pass");
        out.shaderSource = ENV_CUBE;
        out.image = &sceneCube->image();
        out.sampler = sceneCube->sampler();
        break;
    }
    return out;
}

ShaderDefines EnvironmentSource::defines() const {
    ShaderDefines d{{"ENV_SOURCE", std::to_string(shaderSource)}};
    if (shaderSource == ENV_UNIFORM) {
        char color[160];
        std::snprintf(color, sizeof color, "vec3(%.9g, %.9g, %.9g)", uniformRadiance.r, uniformRadiance.g, uniformRadiance.b);
        d.push_back({"ENV_UNIFORM_COLOR", color});
    }
    return d;
}

} // namespace obscura
