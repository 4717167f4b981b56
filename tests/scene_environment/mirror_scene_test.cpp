// scenes/scene_env_mirror.gltf: three mirror balls among coloured objects, reflecting the scene
// through a sphere map and a cube map built from it, and by per-pixel ray tracing.
#include <algorithm>
#include <array>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include "raytrace/ray_scene.h"
#include "reflection_methods.h"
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

// The mean error, over the mask, of `truth` displaced k pixels to the left against itself.
double shiftedError(const RgbaFloatImage& truth, const std::vector<uint8_t>& mask, int k) {
    RgbaFloatImage shifted = truth;
    for (uint32_t y = 0; y < truth.height; ++y)
        for (uint32_t x = 0; x < truth.width; ++x) {
            const size_t from = (size_t(y) * truth.width + std::min(truth.width - 1, x + uint32_t(k))) * 4;
            for (int c = 0; c < 4; ++c)
                shifted.pixels[(size_t(y) * truth.width + x) * 4 + size_t(c)] = truth.pixels[from + size_t(c)];
        }
    return raytrace::imageError(shifted, truth, &mask).mean;
}

// One mirror ball (the cube's node) among the scene's objects, reflecting by each method, against
// the per-pixel ray-traced truth; `far` scales everything but the ball by 8 about the origin, so
// the objects keep their angular size but parallax nearly vanishes.
std::array<double, 2> reflectionAccuracy(VulkanContext& ctx, ShaderCompiler& compiler, bool far) {
    int material = -1;
    const scene::Scene s =
        raytrace::singleMirrorScene(scene::loadScene(sourcePath("scenes/scene_env_mirror.gltf")), far ? 8.0f : 1.0f, material);
    EXPECT_GE(material, 0);
    if (material < 0) return {};
    auto renderFloat = [&](const scene::Scene& sc, double* frameMs, double* mapMs) {
        RenderOptions options;
        options.width = options.height = 256;
        options.floatTarget = true;
        SceneFrame frame(ctx, compiler, sc, buildRenderPlan(sc, {}), options);
        FrameRenderer& renderer = frame.renderer;
        double maps = 0;
        for (const auto& p : renderer.lastPasses())
            if (p.name != "scene") maps += p.ms;
        renderer.renderFrame(); // steady state
        for (const auto& p : renderer.lastPasses())
            if (p.name == "scene" && frameMs) *frameMs = p.ms;
        if (mapMs) *mapMs = maps;
        return renderer.readFloat();
    };
    const auto mask =
        raytrace::reflectionMask(renderFloat(raytrace::withFlatMaterial(s, material, glm::vec3(0)), nullptr, nullptr),
                                 renderFloat(raytrace::withFlatMaterial(s, material, glm::vec3(1)), nullptr, nullptr));
    double truthMs = 0;
    const RgbaFloatImage truth =
        renderFloat(raytrace::withReflectionMethod(s, material, raytrace::ReflectionMethod::RayTraced), &truthMs, nullptr);
    std::printf("[bench] reflection accuracy, %s objects, 256x256, %zu mirror pixels; truth: per-pixel ray traced, "
                "scene pass %.1f ms\n",
                far ? "far (x8)" : "near", size_t(std::count(mask.begin(), mask.end(), 1)), truthMs);
    std::array<double, 2> errors{};
    int i = 0;
    for (auto method : {raytrace::ReflectionMethod::SphereMap, raytrace::ReflectionMethod::CubeMap}) {
        double frameMs = 0, mapMs = 0;
        const RgbaFloatImage img = renderFloat(raytrace::withReflectionMethod(s, material, method), &frameMs, &mapMs);
        const raytrace::ImageError e = raytrace::imageError(img, truth, &mask);
        std::printf("[bench]   %-9s mean |error| %.4f, rmse %.4f, max %.3f (linear, clamped to [0,1]); scene pass %.1f ms, "
                    "scene cube + map builds %.1f ms\n",
                    raytrace::toString(method), e.mean, e.rmse, e.max, frameMs, mapMs);
        errors[size_t(i++)] = e.mean;
    }
    // The yardstick, from the truth itself: the error of the truth displaced by k pixels
    // (a reflection right in everything but its place). Far, parallax is cut to an eighth and
    // what is left is sampling: a 256-texel cube face is 0.2 pixel of this ball's reflection at
    // its centre and finer towards the rim, and the scene cube's filtering blurs by about a
    // texel, so the maps must be within 1 pixel of sampling plus half a pixel of residual
    // parallax: below the 2-pixel yardstick. Near, that parallax is 8 times larger (4 pixels)
    // on top of the same sampling: below the 6-pixel yardstick. The displaced truth at 3 and 8
    // pixels must itself fail those bounds (the comparison's negative control).
    const double bound = shiftedError(truth, mask, far ? 2 : 6), control = shiftedError(truth, mask, far ? 3 : 8);
    std::printf("[bench]   bound: the truth displaced by %d pixels, mean |error| %.4f; control (%d pixels) %.4f\n", far ? 2 : 6,
                bound, far ? 3 : 8, control);
    EXPECT_GT(control, bound) << "the displaced truth must fail the bound";
    for (size_t m = 0; m < 2; ++m) EXPECT_LT(errors[m], bound) << (m ? "cube map" : "sphere map") << (far ? ", far" : ", near");
    EXPECT_GT(std::count(mask.begin(), mask.end(), 1), 1000);
    return errors;
}

TEST_F(MirrorSceneTest, ReflectionAccuracyAgainstTheRayTracedTruthNearAndFar) {
    const std::array<double, 2> near = reflectionAccuracy(context(), compiler(), false);
    const std::array<double, 2> far = reflectionAccuracy(context(), compiler(), true);
    // The parallax claim. Scaling the surroundings by 8 divides the parallax angle, and so the
    // parallax part P of the error, by 8, and leaves the sampling part S: near = S + P,
    // far = S + P/8. "Environment maps are off by the parallax when the scene is near" says
    // P > S, which gives far / near < (1 + 1/8) / 2 = 0.5625.
    for (size_t m = 0; m < 2; ++m)
        EXPECT_LT(far[m], 0.5625 * near[m]) << (m ? "cube map" : "sphere map") << ": far " << far[m] << ", near " << near[m];
}

} // namespace
} // namespace obscura::test
