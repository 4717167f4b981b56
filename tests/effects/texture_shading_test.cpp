// Texture shading: the lookup tables against their CPU formulas, and per-vertex against
// per-pixel evaluation on a coarse mesh (Gouraud interpolation of s, t loses the highlight).
#include <cmath>

#include <gtest/gtest.h>

#include "render/maps/map_passes.h"
#include "render/maps/map_reference.h"
#include "effects/effect_scenes.h"
#include "effects/texture_shading_reference.h"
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
    // A grid carrying a sphere's normals, lit by a directional light, per fragment: before and
    // after the light moves (Renderer::setLights), every pixel is the table looked up at the
    // (s, t) of the light in force (tests/effects/texture_shading_reference.h), and not at the
    // other light's.
    constexpr int kGrid = 48;
    constexpr uint32_t kSize = 64;
    scene::Material m;
    scene::TextureShadingExtension ts;
    ts.evaluate = scene::Evaluate::Fragment;
    ts.shininess = 8;
    m.textureShading = ts;
    scene::Scene s =
        singlePrimitiveScene(grid(kGrid, nullptr,
                                  [](float u, float v) {
                                      const float th = u * 6.2831853f, ph = v * 3.14159265f;
                                      return glm::vec3(std::sin(ph) * std::cos(th), std::cos(ph), std::sin(ph) * std::sin(th));
                                  }),
                             m);
    scene::Light light; // directional; `direction` is where it travels (world = eye: camera unrotated)
    light.direction = -glm::normalize(glm::vec3(0.3f, 0.4f, 1.0f));
    s.lights.push_back(light);
    const glm::vec3 moved = -glm::normalize(glm::vec3(-0.6f, -0.2f, 0.7f));
    RenderPlan plan = buildRenderPlan(s, {});
    ASSERT_EQ(plan.luts.size(), 1u);
    RenderOptions ro;
    ro.width = ro.height = kSize;
    ro.floatTarget = true;
    Renderer renderer(context(), compiler(), s, plan, ro);
    auto check = [&](const RgbaFloatImage& img, glm::vec3 travel) {
        const glm::dvec3 L = -glm::normalize(glm::dvec3(travel));
        return checkAgainstGrid(
            img, s, kGrid, 1.5 / kSize, [&](const GridPoint& g) { return textureShadingRange(ts, plan.luts[0], L, g); },
            [](double, double) { return 1e-5; });
    };
    renderer.renderFrame();
    const RgbaFloatImage before = renderer.readFloat();
    auto lights = renderer.lights();
    lights[0].direction = moved;
    renderer.setLights(lights);
    renderer.renderFrame();
    const RgbaFloatImage after = renderer.readFloat();
    const IntervalCheck b = check(before, light.direction), a = check(after, moved), stale = check(after, light.direction);
    std::cout << "[texture shading] before: " << b.describe() << "\n[texture shading] after: " << a.describe()
              << "\n[texture shading] after, against the old light: " << stale.describe() << "\n";
    EXPECT_TRUE(b.passed()) << b.describe();
    EXPECT_TRUE(a.passed()) << a.describe();
    EXPECT_GT(stale.outside, stale.checked / 4) << "the moved light's image must not fit the old light (negative control)";
}

} // namespace
} // namespace obscura::test
