#pragma once
// The scene's triangles on the device for ray tracing in shaders (shaders/raytrace.glsl): the
// BVH built at construction (CPU, timed) in three storage buffers, nodes, triangles and the
// scene header (sky sun, first light, material colours), bound as one descriptor set.
#include <vector>

#include "raytrace/bvh.h"
#include "render/camera.h"
#include "scene/scene.h"
#include "vk/commands.h"
#include "vk/pipelines.h"
#include "vk/resources.h"

namespace obscura::raytrace {

// std430 twin of shaders/raytrace.glsl's RtScene header (materialColors follow it).
struct RtSceneHeader {
    glm::vec4 sunDirection{0};
    glm::vec4 light{0};
    glm::vec4 lightColor{0};
    glm::vec4 ambient{0};
    glm::ivec4 counts{0};
};
static_assert(sizeof(RtSceneHeader) == 80);

class RayScene {
public:
    // `stages`: the shader stages that read the buffers (fragment for the mesh pipelines,
    // compute for the passes). `triangles`, when given, replaces the scene's own (tests).
    RayScene(VulkanContext& ctx, const scene::Scene& scene, VkShaderStageFlags stages,
             const std::vector<RtTriangle>* triangles = nullptr);

    // Writes the first light (world space; the headlight of `view` when there is none) into the
    // header. Host-visible: call before recording a frame, not while one is in flight.
    void update(const ViewSetup& view, const std::vector<scene::Light>& lights);

    VkDescriptorSetLayout layout() const { return layout_; }
    VkDescriptorSet set() const { return set_; }
    const Bvh& bvh() const { return bvh_; }
    double buildMs() const { return buildMs_; }

private:
    VulkanContext& ctx_;
    const scene::Scene& scene_;
    Bvh bvh_;
    double buildMs_ = 0;
    Buffer nodes_, triangles_, header_;
    Unique<VkDescriptorSetLayout> layout_;
    DescriptorSet set_;
};

} // namespace obscura::raytrace
