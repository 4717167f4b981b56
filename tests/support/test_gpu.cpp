#include "support/test_gpu.h"

#include "support/image_compare.h"

namespace obscura::test {

VulkanContext& GpuTest::context() {
    static std::unique_ptr<VulkanContext> ctx = [] {
        ContextOptions options;
        options.validation = true;
        const char* sync = std::getenv("OBSCURA_SYNC_VALIDATION");
        options.synchronizationValidation = sync && std::string(sync) == "1";
        return std::make_unique<VulkanContext>(options);
    }();
    return *ctx;
}

ShaderCompiler& GpuTest::compiler() {
    static ShaderCompiler c;
    return c;
}

void GpuTest::SetUp() { messagesBefore_ = context().validationMessageCount(); }

void GpuTest::TearDown() {
    EXPECT_EQ(context().validationMessageCount(), messagesBefore_)
        << "VK_LAYER_KHRONOS_validation reported messages during this test (see the log above)";
}

SceneFrame::SceneFrame(VulkanContext& ctx, ShaderCompiler& compiler, scene::Scene s, RenderPlan p, const RenderOptions& options)
    : scene(std::move(s)), plan(std::move(p)), resources(ctx, compiler, scene, plan), renderer(resources, options) {
    renderer.renderFrame();
}

Rendered GpuTest::render(const std::string& scenePath, const RenderSettings& settings) {
    return render(scene::loadScene(sourcePath(scenePath)), settings);
}

Rendered GpuTest::renderToFloat(const scene::Scene& scene, uint32_t size) {
    RenderSettings settings;
    settings.width = settings.height = size;
    settings.floatTarget = true;
    return render(scene, settings);
}

Rendered GpuTest::render(const scene::Scene& scene, const RenderSettings& settings) {
    Rendered out;
    out.scene = scene;
    PlanOptions planOptions;
    planOptions.color = settings.color;
    planOptions.lighting = settings.lighting;
    planOptions.samples = settings.samples;
    planOptions.background = settings.background;
    out.plan = buildRenderPlan(out.scene, planOptions);
    RenderOptions options;
    options.width = settings.width;
    options.height = settings.height;
    options.camera = settings.camera;
    options.floatTarget = settings.floatTarget;
    SceneResources resources(context(), compiler(), out.scene, out.plan);
    FrameRenderer renderer(resources, options);
    renderer.renderFrame();
    if (settings.floatTarget)
        out.floatImage = renderer.readFloat();
    else
        out.image = renderer.readRgba8();
    out.passes = renderer.lastPasses();
    return out;
}

} // namespace obscura::test
