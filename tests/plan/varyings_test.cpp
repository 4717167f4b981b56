// Each mesh variant's vertex stage writes only what its fragment stage reads (shaders/variants.glsl,
// VARYING_*): every varying costs set-up per triangle and interpolation per pixel on lavapipe.
// Checked on the pipelines the plan makes for every scene in scenes/ and tests/data/ in each
// lighting mode, by glslang's reflection of the two stages (ShaderCompiler::reflectInterface).
#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "render/render_plan.h"
#include "scene/gltf_loader.h"
#include "support/image_compare.h"
#include "vk/shader_compiler.h"

namespace obscura::test {
namespace {
namespace fs = std::filesystem;

std::vector<fs::path> planScenes() {
    std::vector<fs::path> out;
    for (const char* dir : {"scenes", "tests/data", "tests/data/pbr"})
        for (const auto& e : fs::directory_iterator(sourcePath(dir)))
            if (e.path().extension() == ".gltf" || e.path().extension() == ".glb") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

std::set<int> locations(const std::vector<StageVarying>& varyings) {
    std::set<int> out;
    for (const auto& v : varyings) out.insert(v.location);
    return out;
}

TEST(VaryingsPerVariant, EveryVertexOutputIsReadByTheFragmentStage) {
    ShaderCompiler compiler;
    int variants = 0;
    for (const fs::path& path : planScenes()) {
        scene::Scene s;
        try {
            s = scene::loadScene(path);
        } catch (const std::exception&) {
            continue; // the files the loader refuses on purpose are other tests' business
        }
        for (LightingMode mode : {LightingMode::Fragment, LightingMode::Gl, LightingMode::Pbr}) {
            PlanOptions options;
            options.lighting = mode;
            RenderPlan plan;
            try {
                plan = buildRenderPlan(s, options);
            } catch (const std::exception&) {
                continue;
            }
            for (const auto& p : plan.pipelines) {
                const StageInterface vs = compiler.reflectInterface(ShaderStage::Vertex, "mesh.vert", p.defines);
                const StageInterface fsStage = compiler.reflectInterface(ShaderStage::Fragment, "mesh.frag", p.defines);
                const std::set<int> read = locations(fsStage.inputs);
                for (const StageVarying& out : vs.outputs)
                    EXPECT_TRUE(read.count(out.location))
                        << path.filename() << " " << toString(mode) << " " << p.name << ": the vertex stage writes " << out.name
                        << " (location " << out.location << "), which the fragment stage does not read";
                ++variants;
            }
        }
    }
    EXPECT_GT(variants, 40) << "the scenes gave too few variants to say anything";
}

TEST(VaryingsPerVariant, GlLitTexgenWritesItsColourAndCoordinatesAlone) {
    // GL's fixed function lit per vertex with sphere-map texgen emits the lit colour and the
    // texture coordinates: so does the variant (4 + 4 components), not the eye-space position,
    // normal or texture coordinates the per-pixel variants need.
    const scene::Scene s = scene::loadScene(sourcePath("scenes/texgen_sphere_map_chrome.gltf"));
    PlanOptions options;
    options.lighting = LightingMode::Gl;
    const RenderPlan plan = buildRenderPlan(s, options);
    ASSERT_EQ(plan.pipelines.size(), 1u) << plan.describe();
    ShaderCompiler compiler;
    const StageInterface vs = compiler.reflectInterface(ShaderStage::Vertex, "mesh.vert", plan.pipelines[0].defines);
    std::set<std::string> names;
    for (const auto& v : vs.outputs) names.insert(v.name);
    EXPECT_EQ(names, (std::set<std::string>{"outFrontColor", "outEffectCoord"}));
    EXPECT_EQ(vs.outputComponents(), 8);
}

} // namespace
} // namespace obscura::test
