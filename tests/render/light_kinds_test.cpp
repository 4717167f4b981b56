// The lights compiled into the lit shaders (LIGHT_COUNT, LIGHT_KINDS from the render plan) give
// the same image as the shader's run-time loop over the frame data, for every kind of light; the
// plan lists them in frame-data order; a renderer refuses lights of other kinds.
#include <cmath>

#include <gtest/gtest.h>

#include "support/image_compare.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

class LightKinds : public GpuTest {};

// gltf_plain with one light of every kind: directional, point, point with a range, spot, spot
// with a range, placed so that each lights part of what the camera sees.
scene::Scene everyKindScene() {
    scene::Scene s = scene::loadScene(sourcePath("scenes/gltf_plain.gltf"));
    const glm::vec3 centre = (s.boundsMin + s.boundsMax) * 0.5f;
    const float size = glm::length(s.boundsMax - s.boundsMin);
    s.lights.clear();
    scene::Light directional;
    directional.direction = glm::normalize(glm::vec3(0.3f, -1.0f, -0.4f));
    directional.intensity = 0.6f;
    s.lights.push_back(directional);
    for (int ranged = 0; ranged < 2; ++ranged) {
        scene::Light point;
        point.type = scene::Light::Type::Point;
        point.position = centre + glm::vec3(ranged ? -0.4f : 0.4f, 0.5f, 0.5f) * size;
        point.intensity = 2.0f * size * size;
        point.color = ranged ? glm::vec3(0.3f, 1.0f, 0.4f) : glm::vec3(1.0f, 0.5f, 0.3f);
        point.range = ranged ? 1.2f * size : 0.0f;
        s.lights.push_back(point);
        scene::Light spot = point;
        spot.type = scene::Light::Type::Spot;
        spot.position = centre + glm::vec3(ranged ? 0.5f : -0.5f, 0.8f, 0.2f) * size;
        spot.direction = glm::normalize(centre - spot.position);
        spot.innerConeAngle = 0.15f;
        spot.outerConeAngle = 0.35f;
        spot.color = ranged ? glm::vec3(0.4f, 0.4f, 1.0f) : glm::vec3(1.0f, 1.0f, 0.3f);
        s.lights.push_back(spot);
    }
    return s;
}

RgbaFloatImage renderFloat(VulkanContext& ctx, ShaderCompiler& compiler, const scene::Scene& s, const RenderPlan& plan) {
    RenderOptions options;
    options.width = options.height = 160;
    options.floatTarget = true;
    return SceneFrame(ctx, compiler, s, plan, options).renderer.readFloat();
}

TEST_F(LightKinds, PlanListsEveryLightInFrameDataOrder) {
    const scene::Scene s = everyKindScene();
    const RenderPlan plan = buildRenderPlan(s, {});
    ASSERT_EQ(plan.lights.size(), 5u);
    EXPECT_EQ(plan.lights[0], LightKind::Directional);
    EXPECT_EQ(plan.lights[1], LightKind::Point);
    EXPECT_EQ(plan.lights[2], LightKind::Spot);
    EXPECT_EQ(plan.lights[3], LightKind::PointWithRange);
    EXPECT_EQ(plan.lights[4], LightKind::SpotWithRange);
    bool anyLit = false;
    for (const auto& p : plan.pipelines) {
        if (!p.features.lit) continue;
        anyLit = true;
        std::string count, kinds;
        for (const auto& d : p.defines) {
            if (d.name == "LIGHT_COUNT") count = d.value;
            if (d.name == "LIGHT_KINDS") kinds = d.value;
        }
        EXPECT_EQ(count, "5") << p.name;
        EXPECT_EQ(kinds, "0,1,3,2,4") << p.name;
    }
    EXPECT_TRUE(anyLit);
    // No lights: the headlight, one directional light.
    scene::Scene dark = s;
    dark.lights.clear();
    EXPECT_EQ(buildRenderPlan(dark, {}).lights, std::vector<LightKind>{LightKind::Directional});
}

TEST_F(LightKinds, CompiledInLightsRenderAsTheRunTimeLoop) {
    const scene::Scene s = everyKindScene();
    const RenderPlan compiled = buildRenderPlan(s, {});
    RenderPlan runTime = compiled;
    for (auto& p : runTime.pipelines)
        std::erase_if(p.defines, [](const ShaderDefine& d) { return d.name == "LIGHT_COUNT" || d.name == "LIGHT_KINDS"; });
    const RgbaFloatImage a = renderFloat(context(), compiler(), s, compiled);
    const RgbaFloatImage b = renderFloat(context(), compiler(), s, runTime);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    // The same operations in the same order; lavapipe may fuse a multiply-add differently once
    // the kind tests are gone, so allow a few float ulps of the value, nothing more.
    double worst = 0, lit = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        const double d = std::abs(double(a.pixels[i]) - double(b.pixels[i]));
        worst = std::max(worst, d / std::max(1e-3, std::abs(double(b.pixels[i]))));
        lit += b.pixels[i];
    }
    EXPECT_LE(worst, 1e-5) << "relative difference between compiled-in and run-time lights";
    EXPECT_GT(lit / double(b.pixels.size()), 0.02) << "the scene must be lit for the comparison to mean anything";
}

TEST_F(LightKinds, EveryLightContributes) {
    // Each light, alone, changes the image: the compiled-in loop runs over all five.
    const scene::Scene s = everyKindScene();
    const RgbaFloatImage all = renderFloat(context(), compiler(), s, buildRenderPlan(s, {}));
    for (size_t drop = 0; drop < s.lights.size(); ++drop) {
        scene::Scene fewer = s;
        fewer.lights.erase(fewer.lights.begin() + long(drop));
        const RgbaFloatImage without = renderFloat(context(), compiler(), fewer, buildRenderPlan(fewer, {}));
        double sum = 0;
        for (size_t i = 0; i < all.pixels.size(); ++i) sum += std::abs(all.pixels[i] - without.pixels[i]);
        EXPECT_GT(sum / double(all.pixels.size()), 1e-4) << "light " << drop << " made no difference";
    }
}

TEST_F(LightKinds, RendererRefusesLightsOfOtherKinds) {
    SceneFrame frame = firstFrame(everyKindScene(), 32);
    SceneResources& resources = frame.resources;
    auto moved = resources.lights();
    moved[1].position += glm::vec3(0.5f);
    EXPECT_NO_THROW(resources.setLights(moved));
    auto changed = resources.lights();
    changed[1].type = scene::Light::Type::Directional;
    EXPECT_THROW(resources.setLights(changed), std::invalid_argument);
    changed.pop_back();
    EXPECT_THROW(resources.setLights(changed), std::invalid_argument);
}

} // namespace
} // namespace obscura::test
