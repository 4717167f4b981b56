#pragma once
// Executes a render plan: creates the pipelines, descriptor sets and maps it names, and
// renders frames of the scene into an offscreen target. Everything expensive happens in
// the constructor; steady-state frames allocate and create nothing.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "image/image_io.h"
#include "render/camera.h"
#include "render/gpu_scene.h"
#include "render/gpu_types.h"
#include "render/render_plan.h"
#include "render/render_target.h"
#include "scene/scene.h"
#include "vk/commands.h"
#include "vk/shader_compiler.h"

namespace obscura {

class BackgroundPass;
class MapPasses;
class SceneCubePass;
namespace raytrace {
class RayScene;
}

struct RenderOptions {
    uint32_t width = 1024, height = 1024;
    int camera = -1;          // -1: the scene's first camera (or a framing of the bounds)
    bool floatTarget = false; // RGBA32F target (for NaN/Inf scans); otherwise 8-bit
    // A clear colour (linear) replacing the plan's background (the bench masks its clear
    // colour); unset: the plan's background (render_plan.h).
    std::optional<glm::vec4> background;
};

struct PassTiming {
    std::string name;
    std::string kind; // "compute" or "graphics"
    double ms = 0;    // device time where timestamps exist, wall time otherwise
};

struct RendererCounters {
    uint32_t pipelinesCreated = 0;
    uint32_t descriptorSetsAllocated = 0;
    uint32_t frames = 0;
    uint32_t steadyStateAllocations = 0; // device allocations made by frames after the first
};

class Renderer {
public:
    Renderer(VulkanContext& ctx, ShaderCompiler& compiler, const scene::Scene& scene, const RenderPlan& plan,
             const RenderOptions& options);
    ~Renderer();

    void setView(const ViewSetup& view);
    const ViewSetup& view() const { return view_; }
    // Default: the scene's. The number and kinds of the lights must stay those of the plan
    // (RenderPlan::lights, compiled into the lit shaders); std::invalid_argument otherwise.
    void setLights(const std::vector<scene::Light>& worldLights);
    const std::vector<scene::Light>& lights() const { return lights_; }

    // Records, submits and waits for one frame; maps whose inputs (view rotation, first light)
    // changed are rebuilt first.
    void renderFrame();
    // A new output size: only the target is made again (same formats and sample count), so the
    // scene, maps, pipelines and descriptor sets are kept and nothing is uploaded.
    void resizeTarget(uint32_t width, uint32_t height);
    Rgba8Image readRgba8();
    RgbaFloatImage readFloat();

    const std::vector<PassTiming>& lastPasses() const { return lastPasses_; }
    const RendererCounters& counters() const { return counters_; }
    double pipelineCreateMs() const { return pipelineCreateMs_; }
    double uploadMs() const { return uploadMs_; }
    RenderTarget& target() { return target_; }
    const RenderPlan& plan() const { return plan_; }
    CommandRunner& runner() { return runner_; }
    MapPasses* maps() { return maps_.get(); }
    nlohmann::json mapsJson() const;
    nlohmann::json memoryJson() const;
    // Instances and draws: EXT_mesh_gpu_instancing batches are one instanced draw each.
    nlohmann::json geometryJson() const;

    // The pieces of a frame that the scene cube pass (render/maps/scene_cube_pass.h) reuses to
    // draw the scene into cube faces.
    struct DrawFilter {
        int skipNode = -1;                // the glTF node whose meshes are not drawn
        bool skipEnvironmentMaps = false; // nor materials sampling maps built from the environment
    };
    // mirroredView: for views that flip handedness (det -1, as cube faces): fronts are clockwise.
    std::vector<Unique<VkPipeline>> createMeshPipelines(VkFormat colorFormat, VkFormat depthFormat, VkSampleCountFlagBits samples,
                                                        bool mirroredView = false);
    void recordDraws(VkCommandBuffer cmd, const ViewSetup& view, VkDescriptorSet frameSet,
                     const std::vector<Unique<VkPipeline>>& pipelines, VkExtent2D extent, const DrawFilter& filter);
    void fillFrameData(const ViewSetup& view, GpuFrameData& data) const;
    VkDescriptorSetLayout frameLayout() const { return frameLayout_; }
    SceneCubePass* sceneCube() { return sceneCube_.get(); }
    raytrace::RayScene* rayScene() { return rayScene_.get(); }

private:
    void createLayouts();
    void createPipelines();
    void createDescriptorSets();
    void updateFrameData();
    void updateMaterialData();
    void recordScene(VkCommandBuffer cmd);

    VulkanContext& ctx_;
    ShaderCompiler& compiler_;
    const scene::Scene& scene_;
    RenderPlan plan_;
    RenderOptions options_;
    CommandRunner runner_;
    std::unique_ptr<GpuScene> gpuScene_;
    std::unique_ptr<MapPasses> maps_;
    std::unique_ptr<raytrace::RayScene> rayScene_; // plan.rayTracing: the BVH, descriptor set 2
    std::unique_ptr<SceneCubePass> sceneCube_;     // plan.sceneEnvironment
    std::unique_ptr<BackgroundPass> background_;   // plan.drawsEnvironmentBackground()
    RenderTarget target_;
    ViewSetup view_;
    std::vector<scene::Light> lights_;

    Unique<VkDescriptorSetLayout> frameLayout_, materialLayout_;
    Unique<VkPipelineLayout> pipelineLayout_;
    std::vector<Unique<VkPipeline>> pipelines_;
    Unique<VkDescriptorPool> descriptorPool_;
    VkDescriptorSet frameSet_ = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> materialSets_; // indexed by material + 1
    Buffer frameBuffer_, materialBuffer_;
    VkDeviceSize materialStride_ = 0;
    GpuTimer timer_;

    std::vector<PassTiming> lastPasses_;
    RendererCounters counters_;
    double pipelineCreateMs_ = 0, uploadMs_ = 0;
};

} // namespace obscura
