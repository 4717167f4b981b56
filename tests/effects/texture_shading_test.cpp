// Texture shading: the lookup tables against their CPU formulas, and per-vertex against
// per-pixel evaluation on a coarse mesh (Gouraud interpolation of s, t loses the highlight).
#include <cmath>

#include <gtest/gtest.h>

#include "render/maps/map_passes.h"
#include "render/maps/map_reference.h"
#include "support/image_compare.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

class TextureShading : public GpuTest {};

TEST_F(TextureShading, TablesMatchTheirFormulasAtTexelCentres) {
    scene::Scene s = scene::loadScene(sourcePath("scenes/effect_skin_seeliger.gltf"));
    scene::Scene phong = scene::loadScene(sourcePath("scenes/effect_texture_shading.gltf"));
    for (scene::Scene* sc : {&s, &phong}) {
        sc->environment = scene::EnvironmentExtension{};
        sc->environment->format = scene::MapFormat::RGBA32F;
        RenderPlan plan = buildRenderPlan(*sc, {});
        ASSERT_FALSE(plan.luts.empty());
        RenderOptions options;
        options.width = options.height = 16;
        Renderer renderer(context(), compiler(), *sc, plan, options);
        renderer.renderFrame();
        const PlannedLut& lut = plan.luts[0];
        const auto texels = renderer.maps()->readTexels(renderer.maps()->lutImage(0), 0);
        const int N = int(lut.size);
        double worst = 0;
        for (int j = 0; j < N; ++j)
            for (int i = 0; i < N; ++i) {
                const double u = (i + 0.5) / N, t = (j + 0.5) / N;
                const glm::dvec3 e = lut.model == scene::ShadingModel::Phong
                                         ? reference::phongTable(u, t, lut.ambient, lut.diffuse, lut.specular, lut.shininess)
                                         : reference::seeligerTable(u, t, lut.ambient, lut.diffuse);
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(texels[(size_t(j) * N + i) * 4 + c] - e[c]));
            }
        EXPECT_LT(worst, 2e-5) << (lut.model == scene::ShadingModel::Phong ? "phong" : "seeliger") << " table";
    }
    // The 0/0 of Seeliger's formula is defined as ambient, and pow(0, 0) as 1.
    EXPECT_EQ(reference::seeligerTable(0, 0, glm::dvec3(0.1), glm::dvec3(0.9)), glm::dvec3(0.1));
    EXPECT_EQ(reference::safePow(0.0, 0.0), 1.0);
}

TEST_F(TextureShading, PerVertexLosesTheHighlightThatPerPixelKeepsOnACoarseMesh) {
    RenderSettings settings;
    settings.width = 320;
    settings.height = 160;
    Rendered both = render("scenes/effect_texture_shading.gltf", settings);
    // Left sphere: per vertex; right: per fragment. Compare the brightest pixel of each half.
    auto brightest = [&](uint32_t x0, uint32_t x1) {
        int best = 0;
        for (uint32_t y = 0; y < both.image.height; ++y)
            for (uint32_t x = x0; x < x1; ++x) {
                const uint8_t* p = &both.image.pixels[(size_t(y) * both.image.width + x) * 4];
                best = std::max(best, int(p[0]) + p[1] + p[2]);
            }
        return best;
    };
    const int vertexPeak = brightest(0, 160), pixelPeak = brightest(160, 320);
    std::printf("brightest pixel: per vertex %d, per pixel %d (sum of RGB)\n", vertexPeak, pixelPeak);
    EXPECT_GT(pixelPeak, vertexPeak + 60) << "per-pixel evaluation should keep a brighter highlight";
    EXPECT_TRUE(matchesGolden("effect_texture_shading_wide", both.image));
}

TEST_F(TextureShading, TexcoordsFollowTheLight) {
    scene::Scene s = scene::loadScene(sourcePath("scenes/effect_texture_shading.gltf"));
    PlanOptions options;
    RenderPlan plan = buildRenderPlan(s, options);
    RenderOptions ro;
    ro.width = ro.height = 96;
    Renderer renderer(context(), compiler(), s, plan, ro);
    renderer.renderFrame();
    const Rgba8Image before = renderer.readRgba8();
    auto lights = renderer.lights();
    lights[0].position = glm::vec3(-3.0f, -1.0f, 2.0f);
    renderer.setLights(lights);
    renderer.renderFrame();
    const Rgba8Image after = renderer.readRgba8();
    EXPECT_GT(compareImages(before, after).meanError, 2.0) << "moving the light must change the texture-shaded image";
}

} // namespace
} // namespace obscura::test
