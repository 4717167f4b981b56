// Numerically hard inputs rendered to an RGBA32F target: no NaN or Inf anywhere, and every
// covered pixel equal to a double-precision CPU evaluation of docs/scene-format.md's formulas
// (tests/effects/grid_reference.h: the interval a pixel's value must fall in, from the
// rasteriser's snapping, widened by the float rounding stated at each test).
#include <cmath>

#include <gtest/gtest.h>

#include "effects/effect_scenes.h"
#include "effects/grid_reference.h"
#include "effects/texture_shading_reference.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

constexpr int kGrid = 64;
constexpr uint32_t kSize = 64;
// UV margin left out at the grid's border: one pixel and a half of the orthographic view.
constexpr double kMargin = 1.5 / kSize;

// The headlight (no light in the scene): directional, towards (0, 0, 1) in eye space, white.
const glm::dvec3 kHeadlight(0, 0, 1);

class HardCases : public GpuTest {
protected:
    static size_t nonFinite(const RgbaFloatImage& img) {
        size_t bad = 0;
        for (float v : img.pixels) bad += !std::isfinite(v);
        return bad;
    }
    scene::Material shaded(scene::ShadingModel model, float shininess) {
        scene::Material m;
        scene::TextureShadingExtension ts;
        ts.model = model;
        ts.shininess = shininess;
        ts.evaluate = scene::Evaluate::Fragment;
        m.textureShading = ts;
        return m;
    }
    // OBSCURA_texture_shading per fragment (tests/effects/texture_shading_reference.h),
    // combined (MODULATE) with the white unlit base.
    void expectTextureShading(const scene::Scene& s, const char* what) {
        const Rendered r = renderToFloat(s, kSize);
        ASSERT_EQ(r.plan.shadingTables.size(), 1u);
        const PlannedShadingTable& table = r.plan.shadingTables[0];
        const scene::TextureShadingExtension& ts = *s.materials[0].textureShading;
        auto shade = [&](const GridPoint& g) { return textureShadingRange(ts, table, kHeadlight, g); };
        // Float rounding of s, t is covered by the jitter's spread except where the table is flat,
        // and the filter's weights by the 2 x 2 interval: 1e-5 for the arithmetic left.
        const IntervalCheck check = checkAgainstGrid(r.floatImage, s, kGrid, kMargin, shade, [](double, double) { return 1e-5; });
        std::cout << "[hard case] " << what << ": " << check.describe() << "\n";
        EXPECT_EQ(nonFinite(r.floatImage), 0u) << what << ": NaN or Inf in the rendered image";
        EXPECT_GT(check.checked, kSize * kSize / 2) << what;
        EXPECT_TRUE(check.passed()) << what << ": " << check.describe();
    }
    // The plain glTF material, lit per fragment by the headlight (docs/scene-format.md, "Lighting
    // of plain glTF materials"): I = ke + ka La + kd N.L + ks (V.R)^n where N.L > 0.
    void expectLitByHeadlight(const scene::Scene& s, const char* what) {
        const Rendered r = renderToFloat(s, kSize);
        const scene::Material& m = s.materials[0];
        const glm::dvec3 base(m.baseColorFactor);
        const double metallic = m.metallic, alpha = double(m.roughness) * m.roughness;
        const glm::dvec3 kd = base * (1.0 - metallic), ks = glm::mix(glm::dvec3(0.04), base, metallic), ka = base;
        const double n = std::clamp(alpha > 0 ? 2.0 / (alpha * alpha) - 2.0 : 1e4, 1.0, 1e4);
        auto shade = [&](const GridPoint& g) -> ColorRange {
            const glm::dvec3 N = unitOr(g.normal, {0, 0, 1}), L = kHeadlight, V = unitOr(-g.eyePosition, {0, 0, 1});
            glm::dvec3 c = glm::dvec3(m.emissiveFactor) + ka * 0.1;
            const double NL = glm::dot(N, L);
            if (NL > 0) c += kd * NL + ks * std::pow(std::max(glm::dot(V, 2.0 * NL * N - L), 0.0), n);
            return c;
        };
        // Float rounding: V.R is off by a few ulps (~5e-7), which x^n amplifies n times.
        auto tolerance = [&](double, double hi) { return 1e-5 + n * 5e-7 * hi; };
        const IntervalCheck check = checkAgainstGrid(r.floatImage, s, kGrid, kMargin, shade, tolerance);
        std::cout << "[hard case] " << what << ": " << check.describe() << "\n";
        EXPECT_EQ(nonFinite(r.floatImage), 0u) << what << ": NaN or Inf in the rendered image";
        EXPECT_GT(check.checked, 500u) << what << ": the grid should cover the image";
        EXPECT_TRUE(check.passed()) << what << ": " << check.describe();
    }
};

// A grid carrying a sphere's normals: all N.L, V.R signs occur, including grazing angles.
scene::Primitive sphereNormalGrid() {
    return grid(
        kGrid, [](float, float) { return 0.0f; },
        [](float u, float v) {
            const float th = u * 6.2831853f, ph = v * 3.14159265f;
            return glm::vec3(std::sin(ph) * std::cos(th), std::cos(ph), std::sin(ph) * std::sin(th));
        });
}

TEST_F(HardCases, SeeligerZeroOverZeroStaysFinite) {
    // s + t = 0 where the normal is perpendicular to both L and V: the table's ambient there.
    expectTextureShading(singlePrimitiveScene(sphereNormalGrid(), shaded(scene::ShadingModel::Seeliger, 0)), "seeliger");
}

TEST_F(HardCases, PhongTableWithZeroShininessIsPowZeroZeroSafe) {
    // n = 0: t^0 = 1 everywhere, 0^0 included, so C = ambient + diffuse s + specular.
    expectTextureShading(singlePrimitiveScene(sphereNormalGrid(), shaded(scene::ShadingModel::Phong, 0)), "phong n = 0");
}

TEST_F(HardCases, PhongTableWithShininessTenThousand) {
    expectTextureShading(singlePrimitiveScene(sphereNormalGrid(), shaded(scene::ShadingModel::Phong, 1e4f)), "phong n = 1e4");
}

TEST_F(HardCases, GlLightingWithZeroNormalsAndGrazingAngles) {
    scene::Primitive p = sphereNormalGrid();
    for (size_t i = 0; i < p.vertices.size(); i += 7) p.vertices[i].normal = glm::vec3(0); // zero normals
    scene::Material m;
    m.roughness = 0.0f; // n = 10^4
    expectLitByHeadlight(singlePrimitiveScene(p, m), "lit with zero normals");
}

TEST_F(HardCases, FarFromOriginGeometryWithTheCameraNearIt) {
    // 1e5 from the origin, the camera 2 units away: eye-space values stay small (the renderer
    // composes modelView in double), so the image is the one at the origin, to float rounding.
    scene::Material m;
    m.roughness = 0.5f; // n = 30: a highlight whose place shows any loss of position precision
    m.metallic = 0.0f;
    scene::Scene s = singlePrimitiveScene(sphereNormalGrid(), m, false);
    const glm::vec3 far(1e5f, -1e5f, 1e5f);
    s.instances[0].world = glm::translate(glm::mat4(1), far);
    s.cameras[0].world = glm::translate(glm::mat4(1), far + glm::vec3(0, 0, 2));
    expectLitByHeadlight(s, "1e5 from the origin");
}

} // namespace
} // namespace obscura::test
