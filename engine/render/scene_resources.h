#pragma once
// What outlives a render target: a scene and its render plan on the device. The geometry and
// textures (GpuScene), the ray-trace data, the draws with their material bindings
// (SceneDraws), the scene cube and the generated maps the plan asks for, and the lights.
// A FrameRenderer (render/frame_renderer.h) renders frames of it into one target; a new
// target size, or a second target, reuses all of it and uploads nothing.
#include <memory>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "render/camera.h"
#include "render/gpu_scene.h"
#include "render/pass_timing.h"
#include "render/render_plan.h"
#include "render/scene_draws.h"
#include "scene/scene.h"
#include "vk/commands.h"
#include "vk/shader_compiler.h"

namespace obscura {

class MapPasses;
class SceneCubePass;

class SceneResources {
public:
    // Everything expensive happens here: uploads, the scene cube's pipelines, the map passes.
    SceneResources(VulkanContext& ctx, ShaderCompiler& compiler, const scene::Scene& scene, const RenderPlan& plan);
    ~SceneResources();
    SceneResources(const SceneResources&) = delete;
    SceneResources& operator=(const SceneResources&) = delete;

    // Default: the scene's. The number and kinds of the lights must stay those of the plan
    // (RenderPlan::lights, compiled into the lit shaders); std::invalid_argument otherwise.
    void setLights(const std::vector<scene::Light>& worldLights);
    const std::vector<scene::Light>& lights() const { return lights_; }

    // Before a frame seen through `view` is recorded: the per-view uniforms of the materials
    // and of the ray tracer.
    void prepareFrame(const ViewSetup& view);
    // The passes a frame from `view` records before its scene pass: the scene cube, then the
    // maps, each only when what it depends on changed; one timed pass each.
    void recordMapBuilds(VkCommandBuffer cmd, const ViewSetup& view, GpuTimer& timer, uint32_t& interval,
                         std::vector<PassTiming>& passes);
    // After the frame: the maps keep their last build times (for mapsJson).
    void noteTimings(const std::vector<PassTiming>& passes);

    VulkanContext& context() { return ctx_; }
    ShaderCompiler& compiler() { return compiler_; }
    const scene::Scene& scene() const { return scene_; }
    const RenderPlan& plan() const { return plan_; }
    CommandRunner& runner() { return runner_; }
    GpuScene& gpuScene() { return *gpuScene_; }
    SceneDraws& draws() { return *draws_; }
    MapPasses* maps() { return maps_.get(); }                  // null when the plan builds no map or table
    SceneCubePass* sceneCube() { return sceneCube_.get(); }    // plan.sceneEnvironment
    raytrace::RayScene* rayScene() { return rayScene_.get(); } // plan.rayTracing: the BVH, descriptor set 2
    // Geometry, texture images and materials made on the device; the textures' texels follow in
    // the first frame (FrameRenderer::textureUploadMs).
    double uploadMs() const { return uploadMs_; }
    uint32_t descriptorSetsAllocated() const { return draws_->materials().setsAllocated(); }

    nlohmann::json mapsJson() const;
    // Instances and draws: EXT_mesh_gpu_instancing batches are one instanced draw each.
    nlohmann::json geometryJson() const;

private:
    VulkanContext& ctx_;
    ShaderCompiler& compiler_;
    const scene::Scene& scene_;
    RenderPlan plan_;
    CommandRunner runner_;
    std::vector<scene::Light> lights_;
    std::unique_ptr<GpuScene> gpuScene_;
    std::unique_ptr<raytrace::RayScene> rayScene_;
    std::unique_ptr<SceneDraws> draws_;
    std::unique_ptr<SceneCubePass> sceneCube_;
    std::unique_ptr<MapPasses> maps_;
    double uploadMs_ = 0;
};

} // namespace obscura
