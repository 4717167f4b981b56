// The render plan decides the work: variants, maps and passes follow from the scene alone.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "render/render_plan.h"
#include "support/expect_input_error.h"
#include "util/error.h"
#include "scene/gltf_loader.h"
#include "support/image_compare.h"
#include "support/run_command.h"

namespace obscura::test {
namespace {

scene::Scene load(const std::string& name) { return scene::loadScene(sourcePath("scenes/" + name)); }

bool hasDefine(const PlannedPipeline& p, const std::string& name) {
    for (const auto& d : p.defines)
        if (d.name == name) return true;
    return false;
}

TEST(RenderPlan, PlainGltfSceneHasNoComputePassAndNoEffectCode) {
    PlanOptions fragment;
    fragment.lighting = LightingMode::Fragment;
    const RenderPlan plan = buildRenderPlan(load("gltf_plain.gltf"), fragment);
    EXPECT_TRUE(plan.maps.empty());
    EXPECT_TRUE(plan.shadingTables.empty());
    ASSERT_EQ(plan.passes.size(), 1u);
    EXPECT_EQ(plan.passes[0].kind, "graphics");
    for (const auto& p : plan.pipelines)
        for (const char* effect : {"TEXGEN", "BUMP", "TEXTURE_SHADING", "NORMAL_TEXTURE"})
            EXPECT_FALSE(hasDefine(p, effect)) << p.name << " compiles " << effect;
}

TEST(RenderPlan, SphereMapSceneBuildsExactlyOneSphereMap) {
    const RenderPlan plan = buildRenderPlan(load("texgen_sphere_map_chrome.gltf"), {});
    ASSERT_EQ(plan.maps.size(), 1u);
    EXPECT_EQ(plan.maps[0].kind, scene::GeneratedMap::SphereMap);
    EXPECT_TRUE(plan.maps[0].viewDependent);
    EXPECT_EQ(plan.passes.front().name, "build sphereMap");
    EXPECT_EQ(plan.passes.front().kind, "compute");
}

TEST(RenderPlan, MaterialsWithTheSameFeaturesShareOnePipeline) {
    // The plain scene: red plastic and gold have the same features (lit, no texture): one pipeline.
    const scene::Scene s = load("gltf_plain.gltf");
    const RenderPlan plan = buildRenderPlan(s, {});
    EXPECT_EQ(plan.pipelines.size(), 2u) << plan.describe(); // textured and untextured
    EXPECT_EQ(plan.pipelineOf(1), plan.pipelineOf(2));
    EXPECT_NE(plan.pipelineOf(0), plan.pipelineOf(1));
}

TEST(RenderPlan, AMapSampledByThreeMaterialsIsBuiltOnce) {
    scene::Scene s = load("texgen_sphere_map_chrome.gltf");
    s.materials.push_back(s.materials[0]);
    s.materials.push_back(s.materials[0]);
    s.materials[1].baseColorFactor = {1, 0, 0, 1};
    s.materials[2].baseColorFactor = {0, 1, 0, 1};
    scene::Mesh mesh = s.meshes[0];
    for (int m = 1; m <= 2; ++m) {
        mesh.primitives[0].material = m;
        s.meshes.push_back(mesh);
        s.instances.push_back({int(s.meshes.size() - 1), 0, glm::mat4(1)});
    }
    const RenderPlan plan = buildRenderPlan(s, {});
    ASSERT_EQ(plan.maps.size(), 1u);
    EXPECT_EQ(plan.maps[0].materials.size(), 3u);
    EXPECT_EQ(plan.pipelines.size(), 1u) << "colour factors are data, not features";
}

TEST(RenderPlan, EachEffectDeclaresItsVariantAndMaps) {
    const RenderPlan shading = buildRenderPlan(load("effect_texture_shading.gltf"), {});
    EXPECT_EQ(shading.pipelines.size(), 2u) << "per vertex and per fragment are two variants";
    EXPECT_EQ(shading.shadingTables.size(), 1u) << "both materials use the same table";
    const RenderPlan bump = buildRenderPlan(load("effect_bump_mapping.gltf"), {});
    ASSERT_EQ(bump.pipelines.size(), 1u);
    EXPECT_TRUE(hasDefine(bump.pipelines[0], "BUMP"));
    EXPECT_TRUE(bump.maps.empty());
    const RenderPlan env = buildRenderPlan(load("effect_environment_maps.gltf"), {});
    EXPECT_EQ(env.maps.size(), 2u);
    EXPECT_NE(env.findMap(scene::GeneratedMap::SphereMap), nullptr);
    EXPECT_NE(env.findMap(scene::GeneratedMap::CubeMap), nullptr);
}

TEST(RenderPlan, UnusedMaterialsAndMapsCostNothing) {
    scene::Scene s = load("gltf_plain.gltf");
    scene::Material unused = s.materials[0];
    scene::TexgenExtension tg;
    tg.coords[0].mode = tg.coords[1].mode = scene::TexgenMode::SphereMap;
    tg.source.kind = scene::TextureSourceKind::Generated;
    tg.source.generated = scene::GeneratedMap::SphereMap;
    unused.texgen = tg;
    s.materials.push_back(unused); // referenced by no primitive
    s.environment = scene::EnvironmentExtension{};
    s.environment->request(scene::GeneratedMap::SphereMap, 64);
    const RenderPlan plan = buildRenderPlan(s, {});
    EXPECT_EQ(plan.findMap(scene::GeneratedMap::SphereMap), nullptr) << plan.describe();
    EXPECT_EQ(plan.pipelineOf(int(s.materials.size()) - 1), -1);
}

// The pbr mode's image-based light: its four maps, the specular cube filtered from the source
// cube, only where a drawn material is lit in pbr.
TEST(RenderPlan, ImageBasedLightIsBuiltOnlyForMaterialsLitInPbr) {
    const scene::Scene plain = load("gltf_plain.gltf");
    const RenderPlan pbr = buildRenderPlan(plain, {});
    ASSERT_EQ(pbr.lighting, LightingMode::Pbr) << "a file without OBSCURA_* extensions is lit in pbr by default";
    const PlannedMap* specular = pbr.findMap(scene::GeneratedMap::SpecularEnvironment);
    ASSERT_NE(specular, nullptr) << pbr.describe();
    EXPECT_EQ(specular->input, scene::GeneratedMap::IblSource);
    EXPECT_EQ(specular->levels, 6u) << "128 faces: levels down to 4 x 4, roughness 0, 0.2, ... 1";
    EXPECT_NE(pbr.findMap(scene::GeneratedMap::Irradiance), nullptr);
    EXPECT_NE(pbr.findMap(scene::GeneratedMap::BrdfTable), nullptr);
    for (const auto& p : pbr.pipelines)
        if (p.features.lit) {
            EXPECT_TRUE(hasDefine(p, "LIGHTING_PBR")) << p.name;
        }
    EXPECT_NE(pbr.describe().find("build specularEnvironment"), std::string::npos) << pbr.describe();
    scene::Scene unlit = plain;
    for (auto& m : unlit.materials) m.unlit = true;
    EXPECT_TRUE(buildRenderPlan(unlit, {}).maps.empty()) << "no material lit in pbr: no map";
}

TEST(RenderPlan, UnsupportedEffectCombinationsAreRefusedNamingTheMaterial) {
    scene::Scene s = load("effect_bump_mapping.gltf");
    s.materials[0].normalTexture.texture = 0;
    expectInputError([&] { buildRenderPlan(s, {}); }, {"materials[0]: OBSCURA_bump and normalTexture"},
                     "bump + normalTexture should be refused");
    scene::Scene t = load("effect_bump_mapping.gltf");
    t.materials[0].textureShading = scene::TextureShadingExtension{}; // evaluate defaults to "vertex"
    EXPECT_THROW(buildRenderPlan(t, {}), InputError);
    t.materials[0].textureShading->evaluate = scene::Evaluate::Fragment;
    EXPECT_NO_THROW(buildRenderPlan(t, {}));
}

TEST(RenderPlan, BumpWithTexgenRunsTexgenPerFragment) {
    const RenderPlan plan = buildRenderPlan(load("showcase.gltf"), {});
    bool found = false;
    for (const auto& p : plan.pipelines) found |= hasDefine(p, "BUMP") && hasDefine(p, "TEXGEN");
    EXPECT_TRUE(found) << plan.describe(); // shaders/variants.glsl turns that into TEXGEN_PER_FRAGMENT
}

TEST(RenderPlan, StatsRecordThePlanThatRan) {
    const std::string stats = outputDir() + "/plan_stats.json";
    auto r = runCommand(binary("obscura-render") + " " + sourcePath("scenes/effect_environment_maps.gltf") + " -o " +
                        outputDir() + "/plan_stats.png --width 64 --height 64 --stats " + stats);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    auto plan = runCommand(binary("obscura-render") + " " + sourcePath("scenes/effect_environment_maps.gltf") + " --plan");
    EXPECT_NE(plan.output.find("build sphereMap (compute)"), std::string::npos) << plan.output;
    EXPECT_NE(plan.output.find("build cubeMap (compute)"), std::string::npos) << plan.output;
    const auto j = nlohmann::json::parse(std::ifstream(stats));
    int cubePasses = 0;
    for (const auto& p : j["passes"]) cubePasses += p["name"] == "build cubeMap";
    EXPECT_EQ(cubePasses, 1) << "the cube map pass ran once";
    EXPECT_EQ(j["plan"]["maps"].size(), 2u);
    EXPECT_EQ(j["maps"].size(), 2u);
}

// ---- lighting mode ----

TEST(RenderPlan, FragmentLightingIsTheDefaultOfObscuraScenesAndCompilesNoGlLighting) {
    const RenderPlan plan = buildRenderPlan(load("effect_gouraud_lighting.gltf"), {});
    EXPECT_EQ(plan.lighting, LightingMode::Fragment);
    for (const auto& p : plan.pipelines) {
        if (!p.features.lit) continue;
        EXPECT_TRUE(hasDefine(p, "LIT")) << p.name;
        EXPECT_FALSE(hasDefine(p, "LIGHTING_GL")) << p.name;
    }
    EXPECT_NE(plan.describe().find("lighting fragment (the scene's default)"), std::string::npos) << plan.describe();
    EXPECT_EQ(plan.toJson()["lighting"], "fragment");
}

TEST(RenderPlan, GlLightingLightsPlainMaterialsPerVertexAndOnlyDoubleSidedOnesOnBothSides) {
    scene::Scene s = load("gltf_plain.gltf");
    s.materials[1].doubleSided = true;
    s.materials[2].unlit = true;
    PlanOptions options;
    options.lighting = LightingMode::Gl;
    const RenderPlan plan = buildRenderPlan(s, options);
    const PlannedPipeline& twoSided = plan.pipelines[size_t(plan.pipelineOf(1))];
    EXPECT_TRUE(hasDefine(twoSided, "LIGHTING_GL")) << plan.describe();
    EXPECT_TRUE(hasDefine(twoSided, "LIGHTING_GL_TWO_SIDED")) << plan.describe();
    EXPECT_FALSE(hasDefine(twoSided, "LIT")) << "fragment lighting is not compiled into a gl-mode pipeline";
    const PlannedPipeline& oneSided = plan.pipelines[size_t(plan.pipelineOf(0))];
    EXPECT_TRUE(hasDefine(oneSided, "LIGHTING_GL"));
    EXPECT_FALSE(hasDefine(oneSided, "LIGHTING_GL_TWO_SIDED")) << "single-sided faces are culled: no back colour";
    const PlannedPipeline& unlit = plan.pipelines[size_t(plan.pipelineOf(2))];
    EXPECT_FALSE(hasDefine(unlit, "LIGHTING_GL")) << unlit.name;
    EXPECT_FALSE(hasDefine(unlit, "LIT")) << unlit.name;
    EXPECT_NE(plan.describe().find("lighting gl"), std::string::npos) << plan.describe();
    EXPECT_EQ(plan.toJson()["lighting"], "gl");
}

TEST(RenderPlan, GlLightingLeavesTextureShadingAndBumpToTheirOwnShading) {
    PlanOptions options;
    options.lighting = LightingMode::Gl;
    for (const char* name : {"effect_texture_shading.gltf", "effect_bump_mapping.gltf"}) {
        const RenderPlan plan = buildRenderPlan(load(name), options);
        for (const auto& p : plan.pipelines) {
            if (hasDefine(p, "TEXTURE_SHADING") || hasDefine(p, "BUMP")) {
                EXPECT_FALSE(hasDefine(p, "LIGHTING_GL")) << name << ": " << p.name;
            }
        }
    }
}

TEST(RenderPlan, MoreThanEightLightsAreNamedInAWarning) {
    scene::Scene s = load("gltf_plain.gltf");
    s.source = "nine-lights.gltf"; // the warning is given once per scene
    while (s.lights.size() < 9) s.lights.push_back(s.lights[0]);
    PlanOptions options;
    options.lighting = LightingMode::Gl;
    ::testing::internal::CaptureStderr();
    (void)buildRenderPlan(s, options);
    const std::string log = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(log.find("9 lights; lighting uses the first 8"), std::string::npos) << log;
    s.lights.resize(8);
    s.source = "eight-lights.gltf";
    ::testing::internal::CaptureStderr();
    (void)buildRenderPlan(s, options);
    EXPECT_EQ(::testing::internal::GetCapturedStderr().find("lights; lighting uses"), std::string::npos);
}

TEST(RenderPlan, LightingOptionReachesPlanAndStats) {
    const std::string stats = outputDir() + "/plan_lighting_stats.json";
    auto r = runCommand(binary("obscura-render") + " " + sourcePath("scenes/gltf_plain.gltf") + " -o " + outputDir() +
                        "/plan_lighting.png --width 32 --height 32 --lighting gl --stats " + stats);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(nlohmann::json::parse(std::ifstream(stats))["plan"]["lighting"], "gl");
    auto plan = runCommand(binary("obscura-render") + " " + sourcePath("scenes/gltf_plain.gltf") + " --plan --lighting gl");
    EXPECT_NE(plan.output.find("lighting gl"), std::string::npos) << plan.output;
    EXPECT_NE(plan.output.find("LIGHTING_GL"), std::string::npos) << plan.output;
    auto bad = runCommand(binary("obscura-render") + " " + sourcePath("scenes/gltf_plain.gltf") + " --plan --lighting phong");
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
}

} // namespace
} // namespace obscura::test
