#pragma once
// Environment maps ray traced from a point: the six faces of a cube map, each
// texel the colour along its direction (shaders/raytrace_cube.comp, shaders/raytrace.glsl),
// the faces in the order and orientation of shaders/cube_map.comp. The accuracy bench compares
// it with the rasterised scene cube (render/maps/scene_cube_pass.h), which it should equal up
// to the two shading models, and uses it as an environment map without parallax.
#include "raytrace/ray_scene.h"
#include "vk/commands.h"
#include "vk/shader_compiler.h"

namespace obscura::raytrace {

class RayTracedCube {
public:
    // `rayScene` must have been created with VK_SHADER_STAGE_COMPUTE_BIT among its stages.
    RayTracedCube(VulkanContext& ctx, ShaderCompiler& compiler, RayScene& rayScene, uint32_t size);

    // Traces every texel from `origin` (world), ignoring the triangles of glTF node skipNode
    // (>= 0), submits and waits; returns the device milliseconds (wall time without timestamps).
    // The image is left SHADER_READ_ONLY_OPTIMAL.
    double build(CommandRunner& runner, glm::vec3 origin, int skipNode);
    const Image& image() const { return cube_; } // RGBA16F, linear
    uint32_t size() const { return size_; }

private:
    RayScene& rayScene_;
    uint32_t size_;
    Image cube_;
    Unique<VkImageView> storageView_;
    Unique<VkDescriptorSetLayout> outputLayout_;
    Unique<VkPipelineLayout> layout_;
    Unique<VkPipeline> pipeline_;
    DescriptorSet set_;
    GpuTimer timer_;
};

} // namespace obscura::raytrace
