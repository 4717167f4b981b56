#pragma once
// The scene's draws, recorded for any view into any colour and depth format: what the scene
// pass (render/frame_renderer.h) and the scene cube's faces (render/maps/scene_cube_pass.h)
// share. It owns the mesh pipelines' layout (set 0: one view's FrameUniforms, set 1: the
// materials, set 2: the BVH when the plan ray-traces, shaders/raytrace.glsl) and the
// materials' bindings; whoever draws owns the pipelines made for its format and the frame
// uniforms of its views.
#include <vector>

#include "render/camera.h"
#include "render/gpu_scene.h"
#include "render/gpu_types.h"
#include "render/material_bindings.h"
#include "render/render_plan.h"
#include "scene/scene.h"
#include "vk/handle.h"
#include "vk/resources.h"
#include "vk/shader_compiler.h"

namespace obscura {

namespace raytrace {
class RayScene;
}

// What a set of mesh pipelines draws into.
struct DrawTargetFormat {
    VkFormat color = VK_FORMAT_UNDEFINED;
    VkFormat depth = VK_FORMAT_UNDEFINED;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    bool mirroredView = false; // views that flip handedness (det -1, as cube faces): fronts are clockwise
};

// The plan's mesh pipelines, one per RenderPlan::pipelines entry, for one DrawTargetFormat.
using MeshPipelines = std::vector<Unique<VkPipeline>>;

// Which draws a recording holds: the opaque and masked ones (they write depth) and the
// blended ones drawn over them. The scene pass records them apart, with the environment
// background between the two.
enum class DrawGroups { OpaqueAndBlended, Opaque, Blended };

// What the draws' order and culling do that a GL program drawing in the file's order does not
// (each on by default; obscura-bench --perf turns each off to measure what it buys).
struct DrawOrdering {
    bool frontToBack = true;     // opaque and masked draws nearest first (else in the scene's order)
    bool byPipeline = false;     // opaque ones grouped by pipeline first (fewer binds), front to back within
    bool cullOutsideView = true; // draws whose bounds lie wholly outside the view's frustum are not recorded
};

// Draws left out (the scene cube leaves out what would see itself).
struct DrawFilter {
    int skipNode = -1;                // the glTF node whose meshes are not drawn
    bool skipEnvironmentMaps = false; // nor materials sampling maps built from the environment (pbr's included)
    DrawGroups groups = DrawGroups::OpaqueAndBlended;
    DrawOrdering ordering;
};

// Whether a box (in the space `toClip` takes to Vulkan clip space) lies wholly outside one
// plane of the view frustum: then nothing of it can be drawn.
bool boxOutsideFrustum(const glm::dmat4& toClip, const glm::vec3& boxMin, const glm::vec3& boxMax);

// A draw in the order SceneDraws::record draws it.
struct OrderedDraw {
    const DrawItem* item = nullptr;
    double depth = 0; // eye-space z of the centre of the draw's bounds: more negative = farther
    bool blend = false;
    int pipeline = -1; // RenderPlan::pipelines index
};

// The draws of `filter` (culled against the view's frustum), opaque and masked ones front to
// back (equal depths by pipeline; by pipeline first with `ordering.byPipeline`), then blended
// ones back to front; equal keys keep the order of `draws`.
std::vector<OrderedDraw> orderDraws(const scene::Scene& scene, const RenderPlan& plan, const std::vector<DrawItem>& draws,
                                    const ViewSetup& view, const DrawFilter& filter);

// One view's frame uniforms (set 0): its projection and the lights in its eye space.
class FrameUniforms {
public:
    FrameUniforms() = default;
    FrameUniforms(VulkanContext& ctx, VkDescriptorSetLayout frameLayout);
    void write(const GpuFrameData& data);
    VkDescriptorSet set() const { return set_; }

private:
    Buffer buffer_;
    DescriptorSet set_;
};

class SceneDraws {
public:
    // `maps`: what the materials sample that compute passes build (null: the plan has none).
    SceneDraws(VulkanContext& ctx, ShaderCompiler& compiler, const scene::Scene& scene, const RenderPlan& plan,
               GpuScene& gpuScene, const raytrace::RayScene* rayScene, const MapPasses* maps);

    MeshPipelines createPipelines(const DrawTargetFormat& format);
    FrameUniforms createFrameUniforms() const { return FrameUniforms(ctx_, frameLayout_); }
    // The frame uniforms of `view` with `lights` (no lights: a white headlight from the eye).
    static GpuFrameData frameData(const ViewSetup& view, const std::vector<scene::Light>& lights);
    MaterialBindings& materials() { return materials_; }

    // Inside a dynamic rendering of `extent`: sets viewport and scissor, then draws opaque and
    // masked primitives front to back and blended ones back to front (those of
    // `filter.groups`), with `pipelines` (made by createPipelines for the rendering's format)
    // and `frameSet` (the view's FrameUniforms). Records nothing when no draw is left.
    void record(VkCommandBuffer cmd, const ViewSetup& view, VkDescriptorSet frameSet, const MeshPipelines& pipelines,
                VkExtent2D extent, const DrawFilter& filter = {}) const;

    uint32_t pipelinesCreated() const { return pipelinesCreated_; }

private:
    VulkanContext& ctx_;
    ShaderCompiler& compiler_;
    const scene::Scene& scene_;
    const RenderPlan& plan_;
    const GpuScene& gpuScene_;
    const raytrace::RayScene* rayScene_;
    Unique<VkDescriptorSetLayout> frameLayout_;
    MaterialBindings materials_;
    Unique<VkPipelineLayout> pipelineLayout_;
    uint32_t pipelinesCreated_ = 0;
};

} // namespace obscura
