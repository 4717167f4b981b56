#pragma once
// The scene as its own environment (OBSCURA_environment source {"scene": {"node": N}}): the
// scene without node N's meshes, rendered by the ordinary mesh pipelines into the six faces of
// a cube map from N's world position, over the analytic sky. One pass per face, a 90-degree
// projection, faces in the Vulkan/GL order and orientation of shaders/cube_map.comp. The
// sphere and cube maps of MapPasses are then built from it in compute (ENV_SOURCE 2).
//
// Rebuilt only when what it sees changes: the geometry is static, so that is the lights (and
// the headlight); a static scene builds it once. Materials that sample maps built from this
// cube (sphereMap, cubeMap) are not drawn into it: they would read what is being written.
#include <array>
#include <vector>

#include "render/camera.h"
#include "render/gpu_types.h"
#include "render/pass_timing.h"
#include "render/scene_draws.h"
#include "scene/scene.h"
#include "vk/commands.h"
#include "vk/resources.h"
#include "vk/shader_compiler.h"

namespace obscura {

class SceneCubePass {
public:
    // The cube's image (what the maps built from the scene sample) and its sky pass; it draws
    // the scene once drawWith has given it the draws.
    SceneCubePass(VulkanContext& ctx, ShaderCompiler& compiler, const scene::Scene& scene);
    // Draws the scene through `draws` (which must outlive this pass) with pipelines of its own
    // for the cube's format. The draws' materials sample maps built from this cube (those that
    // sample the environment are left out of its faces), so the draws come after the cube.
    void drawWith(SceneDraws& draws);

    // Records the six faces when stale (one timed pass "build sceneCube"); returns whether it did.
    bool record(VkCommandBuffer cmd, const std::vector<scene::Light>& lights, GpuTimer& timer, uint32_t& interval,
                std::vector<PassTiming>& passes);

    const Image& image() const { return cube_; } // SHADER_READ_ONLY_OPTIMAL after a build, RGBA16F, linear
    VkSampler sampler() const { return sampler_; }
    int builds() const { return builds_; }
    uint32_t size() const { return size_; }
    glm::dvec3 origin() const { return origin_; }
    int node() const { return node_; }

    // The view of face f from `origin`: rows (right, up, -forward) with forward, right and down
    // the face's cubeDirection at its centre, +sc and +tc. The cube's faces are a left-handed
    // frame, so this view mirrors (det -1): its pipelines take clockwise fronts.
    static ViewSetup faceView(glm::dvec3 origin, int face, float znear);

private:
    const SceneDraws* draws_ = nullptr;
    int node_ = -1;
    glm::dvec3 origin_{0};
    uint32_t size_ = 256;
    float znear_ = 0.01f;
    glm::vec3 sun_{0};
    Image cube_, depth_;
    Unique<VkImageView> storageView_;
    std::array<Unique<VkImageView>, 6> faceViews_;
    Unique<VkSampler> sampler_;
    Unique<VkDescriptorSetLayout> skyLayout_;
    Unique<VkPipelineLayout> skyPipelineLayout_;
    Unique<VkPipeline> skyPipeline_;
    DescriptorSet skySet_;
    MeshPipelines pipelines_; // the plan's mesh pipelines for RGBA16F + D32, mirrored views
    std::array<FrameUniforms, 6> faceFrames_;
    std::array<GpuFrameData, 6> builtFrames_{};
    int builds_ = 0;
};

} // namespace obscura
