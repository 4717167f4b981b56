#pragma once
// A GoogleTest fixture with a lavapipe device under VK_LAYER_KHRONOS_validation: any
// validation message during a test fails it. render() loads, plans and renders a scene.
#include <memory>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "image/image_io.h"
#include "render/render_plan.h"
#include "render/frame_renderer.h"
#include "scene/gltf_loader.h"
#include "vk/context.h"
#include "vk/shader_compiler.h"

namespace obscura::test {

struct RenderSettings {
    uint32_t width = 256, height = 256;
    ColorMode color = ColorMode::Srgb;
    LightingMode lighting = LightingMode::Fragment;
    uint32_t samples = 1;
    int camera = -1;
    bool floatTarget = false;
    std::optional<scene::Background> background; // the --background option
};

// A scene's GPU resources and one target, its first frame rendered: for tests that look at the
// maps, the scene cube, the view or several frames. Keeps its own scene and plan (the resources
// refer to them), so it is neither copied nor moved; make it in place (GpuTest::firstFrame).
struct SceneFrame {
    SceneFrame(VulkanContext& ctx, ShaderCompiler& compiler, scene::Scene scene, RenderPlan plan, const RenderOptions& options);
    SceneFrame(const SceneFrame&) = delete;
    SceneFrame& operator=(const SceneFrame&) = delete;
    scene::Scene scene;
    RenderPlan plan;
    SceneResources resources;
    FrameRenderer renderer;
};

struct Rendered {
    scene::Scene scene;
    RenderPlan plan;
    Rgba8Image image;
    RgbaFloatImage floatImage;
    std::vector<PassTiming> passes;
};

class GpuTest : public ::testing::Test {
protected:
    static VulkanContext& context();
    static ShaderCompiler& compiler();
    void SetUp() override;
    void TearDown() override;

    // Path relative to the source tree (e.g. "scenes/showcase.gltf").
    Rendered render(const std::string& scenePath, const RenderSettings& settings = {});
    Rendered render(const scene::Scene& scene, const RenderSettings& settings = {});
    // size x size into a float target (Rendered::floatImage), the other settings as default.
    Rendered renderToFloat(const scene::Scene& scene, uint32_t size);
    // `scene` planned with `planOptions` into a size x size target, the first frame rendered.
    SceneFrame firstFrame(const scene::Scene& scene, uint32_t size, const PlanOptions& planOptions = {}) {
        RenderOptions options;
        options.width = options.height = size;
        return SceneFrame(context(), compiler(), scene, buildRenderPlan(scene, planOptions), options);
    }

private:
    uint32_t messagesBefore_ = 0;
};

} // namespace obscura::test
