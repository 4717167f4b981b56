// Texture shading: the lookup tables against their CPU formulas, and per-vertex and per-pixel
// evaluation on a coarse mesh against references written from the contract (Gouraud
// interpolation of s, t loses the highlight).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <gtest/gtest.h>

#include "render/maps/map_passes.h"
#include "map_reference.h"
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
        ASSERT_FALSE(plan.shadingTables.empty());
        RenderOptions options;
        options.width = options.height = 16;
        SceneResources resources(context(), compiler(), *sc, plan);
        FrameRenderer renderer(resources, options);
        renderer.renderFrame();
        const PlannedShadingTable& table = plan.shadingTables[0];
        const auto texels = resources.maps()->readTexels(resources.maps()->shadingTableImage(0), 0);
        const int N = int(table.size);
        double worst = 0;
        for (int j = 0; j < N; ++j)
            for (int i = 0; i < N; ++i) {
                const double u = (i + 0.5) / N, t = (j + 0.5) / N;
                const glm::dvec3 e =
                    table.model == scene::ShadingModel::Phong
                        ? reference::phongTable(u, t, table.ambient, table.diffuse, table.specular, table.shininess)
                        : reference::seeligerTable(u, t, table.ambient, table.diffuse);
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(texels[(size_t(j) * N + i) * 4 + c] - e[c]));
            }
        EXPECT_LT(worst, 2e-5) << (table.model == scene::ShadingModel::Phong ? "phong" : "seeliger") << " table";
    }
    // The 0/0 of Seeliger's formula is defined as ambient, and pow(0, 0) as 1.
    EXPECT_EQ(reference::seeligerTable(0, 0, glm::dvec3(0.1), glm::dvec3(0.9)), glm::dvec3(0.1));
    EXPECT_EQ(reference::safePow(0.0, 0.0), 1.0);
}

TEST_F(TextureShading, PerVertexInterpolatesTexcoordsAndLosesTheHighlightThatPerPixelKeeps) {
    // A coarse 4 x 4 grid carrying the normals of a bulge, seen in perspective, a directional
    // light whose highlight falls inside a cell. Per vertex, every pixel is the table looked up
    // at the (s, t) computed at the triangle's vertices and interpolated (Gouraud, as glTexCoord
    // values are); per fragment, at the (s, t) of the interpolated normal. Each image is checked
    // pixel by pixel against its own reference and must not fit the other's (negative controls);
    // the references alone show the claim: the brightest per-fragment pixel is brighter than any
    // per-vertex pixel can be.
    constexpr int kGrid = 4;
    constexpr uint32_t kSize = 96;
    const scene::Primitive bulge = grid(
        kGrid, nullptr, [](float u, float v) { return glm::normalize(glm::vec3((u - 0.5f) * 1.6f, (0.5f - v) * 1.6f, 1.0f)); });
    scene::TextureShadingExtension ts;
    ts.shininess = 40;
    scene::Light light; // directional; `direction` is where it travels (world = eye: camera unrotated)
    light.direction = -glm::normalize(glm::vec3(0.3f, 0.25f, 1.0f));
    const glm::dvec3 L = -glm::normalize(glm::dvec3(light.direction));
    auto sceneWith = [&](scene::Evaluate evaluate) {
        scene::Material m;
        ts.evaluate = evaluate;
        m.textureShading = ts;
        scene::Scene s = singlePrimitiveScene(bulge, m, /*orthographic=*/false);
        s.lights.push_back(light);
        return s;
    };
    const scene::Scene perVertex = sceneWith(scene::Evaluate::Vertex), perFragment = sceneWith(scene::Evaluate::Fragment);
    auto renderFloat = [&](const scene::Scene& s, PlannedShadingTable& table) {
        RenderPlan plan = buildRenderPlan(s, {});
        EXPECT_EQ(plan.shadingTables.size(), 1u);
        table = plan.shadingTables.at(0);
        RenderOptions ro;
        ro.width = ro.height = kSize;
        ro.floatTarget = true;
        SceneResources resources(context(), compiler(), s, plan);
        FrameRenderer renderer(resources, ro);
        renderer.renderFrame();
        return renderer.readFloat();
    };
    PlannedShadingTable table;
    const RgbaFloatImage vertexImage = renderFloat(perVertex, table), fragmentImage = renderFloat(perFragment, table);
    ASSERT_FALSE(HasFailure());

    const glm::dvec3 cameraPosition(glm::dvec4(perVertex.cameras.at(0).world[3]));
    auto vertexEye = [&](size_t v) { return glm::dvec3(bulge.vertices[v].position) - cameraPosition; };
    const auto vertexRange = [&](const GridPoint& g) { return textureShadingRangePerVertex(ts, table, L, bulge, g, vertexEye); };
    const auto fragmentRange = [&](const GridPoint& g) { return textureShadingRange(ts, table, L, g); };
    const auto floatRounding = [](double, double) { return 1e-5; };
    const double margin = 1.5 / kSize;
    const IntervalCheck vertex = checkAgainstGrid(vertexImage, perVertex, kGrid, margin, vertexRange, floatRounding);
    const IntervalCheck fragment = checkAgainstGrid(fragmentImage, perFragment, kGrid, margin, fragmentRange, floatRounding);
    const IntervalCheck vertexAsFragment = checkAgainstGrid(vertexImage, perVertex, kGrid, margin, fragmentRange, floatRounding);
    const IntervalCheck fragmentAsVertex =
        checkAgainstGrid(fragmentImage, perFragment, kGrid, margin, vertexRange, floatRounding);
    std::cout << "[texture shading] per vertex: " << vertex.describe()
              << "\n[texture shading] per fragment: " << fragment.describe()
              << "\n[texture shading] per-vertex image against the per-fragment reference: " << vertexAsFragment.describe()
              << "\n[texture shading] per-fragment image against the per-vertex reference: " << fragmentAsVertex.describe()
              << "\n";
    EXPECT_TRUE(vertex.passed()) << vertex.describe();
    EXPECT_TRUE(fragment.passed()) << fragment.describe();
    EXPECT_GT(vertexAsFragment.outside, vertexAsFragment.checked / 4) << "per vertex must not look per fragment";
    EXPECT_GT(fragmentAsVertex.outside, fragmentAsVertex.checked / 4) << "per fragment must not look per vertex";

    // The highlight, from the references at the pixel centres: the least the brightest
    // per-fragment pixel can be against the most any per-vertex pixel can be (red + green + blue).
    double fragmentPeakAtLeast = 0, vertexPeakAtMost = 0, renderedFragmentPeak = 0, renderedVertexPeak = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const auto g = gridPointAt(perVertex, kGrid, x + 0.5, y + 0.5, kSize, kSize, 0.0);
            if (!g) continue;
            const ColorRange f = fragmentRange(*g), v = vertexRange(*g);
            fragmentPeakAtLeast = std::max(fragmentPeakAtLeast, f.lo.x + f.lo.y + f.lo.z);
            vertexPeakAtMost = std::max(vertexPeakAtMost, v.hi.x + v.hi.y + v.hi.z);
            const float* pv = &vertexImage.pixels[(size_t(y) * kSize + x) * 4];
            const float* pf = &fragmentImage.pixels[(size_t(y) * kSize + x) * 4];
            renderedVertexPeak = std::max(renderedVertexPeak, double(pv[0]) + pv[1] + pv[2]);
            renderedFragmentPeak = std::max(renderedFragmentPeak, double(pf[0]) + pf[1] + pf[2]);
        }
    std::printf(
        "brightest pixel (R+G+B): per fragment %.4f (reference at least %.4f), per vertex %.4f (reference at most %.4f)\n",
        renderedFragmentPeak, fragmentPeakAtLeast, renderedVertexPeak, vertexPeakAtMost);
    EXPECT_GT(fragmentPeakAtLeast, vertexPeakAtMost) << "the scene must show the highlight per fragment that per vertex loses";
    EXPECT_GT(renderedFragmentPeak, renderedVertexPeak);
}

TEST_F(TextureShading, CoarseSpheresSceneMatchesItsGolden) {
    // scenes/effect_texture_shading.gltf: per vertex (left) beside per fragment (right); the
    // values are checked by the test above, this catches a regression of the scene as a whole.
    RenderSettings settings;
    settings.width = 320;
    settings.height = 160;
    EXPECT_TRUE(matchesGolden("effect_texture_shading_wide", render("scenes/effect_texture_shading.gltf", settings).image));
}

TEST_F(TextureShading, TexcoordsFollowTheLight) {
    // A grid carrying a sphere's normals, lit by a directional light, per fragment: before and
    // after the light moves (SceneResources::setLights), every pixel is the table looked up at the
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
    ASSERT_EQ(plan.shadingTables.size(), 1u);
    RenderOptions ro;
    ro.width = ro.height = kSize;
    ro.floatTarget = true;
    SceneResources resources(context(), compiler(), s, plan);
    FrameRenderer renderer(resources, ro);
    auto check = [&](const RgbaFloatImage& img, glm::vec3 travel) {
        const glm::dvec3 L = -glm::normalize(glm::dvec3(travel));
        return checkAgainstGrid(
            img, s, kGrid, 1.5 / kSize, [&](const GridPoint& g) { return textureShadingRange(ts, plan.shadingTables[0], L, g); },
            [](double, double) { return 1e-5; });
    };
    renderer.renderFrame();
    const RgbaFloatImage before = renderer.readFloat();
    auto lights = resources.lights();
    lights[0].direction = moved;
    resources.setLights(lights);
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
