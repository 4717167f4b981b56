// scenes/scene_env_mirror.gltf: three mirror balls among coloured objects, reflecting the scene
// through a sphere map and a cube map built from it, and by per-pixel ray tracing.
#include <algorithm>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include "raytrace/ray_scene.h"
#include "raytrace/reflection_methods.h"
#include "render/maps/scene_cube_pass.h"
#include "scene/gltf_loader.h"
#include "support/image_compare.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

class MirrorSceneTest : public GpuTest {};

TEST_F(MirrorSceneTest, PlanRendersTheSceneCubeFirstAndTracesTheThirdBall) {
    const scene::Scene s = scene::loadScene(sourcePath("scenes/scene_env_mirror.gltf"));
    const RenderPlan plan = buildRenderPlan(s, {});
    EXPECT_TRUE(plan.sceneEnvironment);
    EXPECT_TRUE(plan.rayTracing);
    ASSERT_FALSE(plan.passes.empty());
    EXPECT_EQ(plan.passes.front().name, "build sceneCube");
    bool traced = false;
    for (const auto& p : plan.pipelines)
        for (const auto& d : p.defines) traced |= d.name == "RAY_TRACED";
    EXPECT_TRUE(traced);
}

TEST_F(MirrorSceneTest, GoldenSphereMapCubeMapAndRayTracedSideBySide) {
    RenderSettings settings;
    settings.width = 480;
    settings.height = 256;
    const Rendered r = render("scenes/scene_env_mirror.gltf", settings);
    EXPECT_TRUE(matchesGolden("scene_env_mirror", r.image));
}

TEST_F(MirrorSceneTest, RayTracedReflectionAt512IsSecondsNotMinutes) {
    const scene::Scene s = scene::loadScene(sourcePath("scenes/scene_env_mirror.gltf"));
    const RenderPlan plan = buildRenderPlan(s, {});
    RenderOptions options;
    options.width = options.height = 512;
    Renderer renderer(context(), compiler(), s, plan, options);
    renderer.renderFrame(); // first frame: JIT, scene cube and maps
    renderer.renderFrame(); // steady state: only the scene pass (the sphere map is view-dependent, unchanged view)
    double sceneMs = -1;
    for (const auto& p : renderer.lastPasses())
        if (p.name == "scene") sceneMs = p.ms;
    std::printf("[bench] 512x512 frame with the per-pixel ray-traced mirror (%zu triangles, BVH built in %.1f ms): "
                "scene pass %.1f ms\n",
                renderer.rayScene()->bvh().triangles.size(), renderer.rayScene()->buildMs(), sceneMs);
    for (const auto& p : renderer.lastPasses()) std::printf("[bench]   pass %s: %.1f ms\n", p.name.c_str(), p.ms);
    EXPECT_GT(sceneMs, 0.0);
    EXPECT_LT(sceneMs, 60000.0);
}

// One mirror ball (the cube's node) among the scene's objects, reflecting by each method, against
// the per-pixel ray-traced truth; `far` scales everything but the ball by 8 about the origin, so
// the objects keep their angular size but parallax nearly vanishes.
void reflectionAccuracy(VulkanContext& ctx, ShaderCompiler& compiler, bool far) {
    int material = -1;
    const scene::Scene s = raytrace::singleMirrorScene(scene::loadScene(sourcePath("scenes/scene_env_mirror.gltf")),
                                                       far ? 8.0f : 1.0f, material);
    ASSERT_GE(material, 0);
    auto renderFloat = [&](const scene::Scene& sc, double* frameMs, double* mapMs) {
        const RenderPlan plan = buildRenderPlan(sc, {});
        RenderOptions options;
        options.width = options.height = 256;
        options.floatTarget = true;
        Renderer renderer(ctx, compiler, sc, plan, options);
        renderer.renderFrame();
        double maps = 0;
        for (const auto& p : renderer.lastPasses())
            if (p.name != "scene") maps += p.ms;
        renderer.renderFrame(); // steady state
        for (const auto& p : renderer.lastPasses())
            if (p.name == "scene" && frameMs) *frameMs = p.ms;
        if (mapMs) *mapMs = maps;
        return renderer.readFloat();
    };
    const auto mask = raytrace::reflectionMask(renderFloat(raytrace::withFlatMaterial(s, material, glm::vec3(0)), nullptr, nullptr),
                                               renderFloat(raytrace::withFlatMaterial(s, material, glm::vec3(1)), nullptr, nullptr));
    double truthMs = 0;
    const RgbaFloatImage truth =
        renderFloat(raytrace::withReflectionMethod(s, material, raytrace::ReflectionMethod::RayTraced), &truthMs, nullptr);
    std::printf("[bench] reflection accuracy, %s objects, 256x256, %zu mirror pixels; truth: per-pixel ray traced, "
                "scene pass %.1f ms\n", far ? "far (x8)" : "near", size_t(std::count(mask.begin(), mask.end(), 1)), truthMs);
    double errors[2];
    int i = 0;
    for (auto method : {raytrace::ReflectionMethod::SphereMap, raytrace::ReflectionMethod::CubeMap}) {
        double frameMs = 0, mapMs = 0;
        const RgbaFloatImage img = renderFloat(raytrace::withReflectionMethod(s, material, method), &frameMs, &mapMs);
        const raytrace::ImageError e = raytrace::imageError(img, truth, &mask);
        std::printf("[bench]   %-9s mean |error| %.4f, rmse %.4f, max %.3f (linear, clamped to [0,1]); scene pass %.1f ms, "
                    "scene cube + map builds %.1f ms\n", raytrace::toString(method), e.mean, e.rmse, e.max, frameMs, mapMs);
        errors[i++] = e.mean;
    }
    // Environment maps assume the environment infinitely far: they are close to the truth when
    // it is far, and off by the parallax when it is near.
    EXPECT_LT(errors[1], 0.1);
    EXPECT_GT(std::count(mask.begin(), mask.end(), 1), 1000);
}

TEST_F(MirrorSceneTest, ReflectionAccuracyAgainstTheRayTracedTruthNearAndFar) {
    reflectionAccuracy(context(), compiler(), false);
    reflectionAccuracy(context(), compiler(), true);
}

} // namespace
} // namespace obscura::test
