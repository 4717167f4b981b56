#pragma once
// Renders frames of a SceneResources (render/scene_resources.h) into one offscreen target:
// the target, the mesh pipelines for its format, the background pass, one view's frame
// uniforms, the pass timer and the frame's recording. Steady-state frames allocate and create
// nothing; a new size remakes the target alone.
#include <memory>
#include <optional>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "image/image_io.h"
#include "render/camera.h"
#include "render/pass_timing.h"
#include "render/render_target.h"
#include "render/scene_draws.h"
#include "render/scene_resources.h"
#include "vk/commands.h"

namespace obscura {

class BackgroundPass;

struct RenderOptions {
    uint32_t width = 1024, height = 1024;
    int camera = -1;          // -1: the scene's first camera (or a framing of the bounds)
    bool floatTarget = false; // RGBA32F target (for NaN/Inf scans); otherwise 8-bit
    // An 8-bit target with its channels in B, G, R, A order (same encoding): the viewer's
    // swapchain images are so, and a copy presents it as it is. readRgba8(Rows) refuse it.
    bool bgraTarget = false;
    // A clear colour (linear) replacing the plan's background (the bench masks its clear
    // colour); unset: the plan's background (render_plan.h).
    std::optional<glm::vec4> background;
    DrawOrdering drawOrdering; // the scene pass's order and culling (scene_draws.h)
};

// What rendering created and did, for --stats and the steady-state checks.
struct RendererCounters {
    uint32_t pipelinesCreated = 0;        // the mesh pipelines of every format (the scene cube's too), the background's
    uint32_t descriptorSetsAllocated = 0; // the materials' and this target's frame uniforms
    uint32_t frames = 0;
    uint32_t steadyStateAllocations = 0; // device allocations made by frames after the first
};

class FrameRenderer {
public:
    FrameRenderer(SceneResources& resources, const RenderOptions& options);
    ~FrameRenderer();

    void setView(const ViewSetup& view) { view_ = view; }
    const ViewSetup& view() const { return view_; }

    // Records, submits and waits for one frame; maps whose inputs (view rotation, first light)
    // changed are rebuilt first.
    void renderFrame();
    // A new output size: only the target is made again (same formats and sample count), so the
    // scene, maps, pipelines and descriptor sets are kept and nothing is uploaded.
    void resizeTarget(uint32_t width, uint32_t height);
    Rgba8Image readRgba8();
    // The 8-bit target's rows, top first, in bands through a small staging buffer (for writing
    // a PNG as they come without holding the whole image: writePngRows in image/image_io.h).
    void readRgba8Rows(const Rgba8RowSink& sink);
    RgbaFloatImage readFloat();

    SceneResources& resources() { return resources_; }
    RenderTarget& target() { return target_; }
    const std::vector<PassTiming>& lastPasses() const { return lastPasses_; }
    RendererCounters counters() const;
    double pipelineCreateMs() const { return pipelineCreateMs_; }
    // Wall time the frames so far spent waiting for and uploading the textures' mip chains
    // (GpuScene::finishUploads: the first frame's, since later ones have nothing to upload).
    double textureUploadMs() const { return textureUploadMs_; }
    nlohmann::json memoryJson() const;

private:
    void recordScenePass(VkCommandBuffer cmd);

    VulkanContext& ctx_;
    SceneResources& resources_;
    bool floatTarget_ = false, bgraTarget_ = false;
    DrawOrdering drawOrdering_;
    glm::vec4 clearColor_{0};
    RenderTarget target_;
    ViewSetup view_;
    MeshPipelines pipelines_;
    std::unique_ptr<BackgroundPass> background_; // the plan's background is the environment
    FrameUniforms frame_;
    GpuTimer timer_;
    std::vector<PassTiming> lastPasses_;
    uint32_t frames_ = 0, steadyStateAllocations_ = 0;
    double pipelineCreateMs_ = 0;
    double textureUploadMs_ = 0;
};

} // namespace obscura
