// Numerically hard inputs rendered to an RGBA32F target and scanned: no NaN or Inf anywhere.
#include <cmath>

#include <gtest/gtest.h>

#include "effects/effect_scenes.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

class HardCases : public GpuTest {
protected:
    void expectFinite(const scene::Scene& s, const char* what) {
        RenderSettings settings;
        settings.width = settings.height = 64;
        settings.floatTarget = true;
        Rendered r = render(s, settings);
        size_t bad = 0, lit = 0;
        for (size_t i = 0; i < r.floatImage.pixels.size(); ++i) {
            bad += !std::isfinite(r.floatImage.pixels[i]);
            lit += (i % 4 == 0) && r.floatImage.pixels[i] > 0.06f;
        }
        EXPECT_EQ(bad, 0u) << what << ": NaN or Inf in the rendered image";
        EXPECT_GT(lit, 100u) << what << ": the object should be visible";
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
};

// A sphere grid: all N.L, V.R signs occur, including grazing angles at the silhouette.
scene::Primitive sphere() {
    return grid(64, [](float u, float v) { return 0.0f; },
                [](float u, float v) {
                    const float th = u * 6.2831853f, ph = v * 3.14159265f;
                    return glm::vec3(std::sin(ph) * std::cos(th), std::cos(ph), std::sin(ph) * std::sin(th));
                });
}

TEST_F(HardCases, SeeligerZeroOverZeroStaysFinite) { expectFinite(singlePrimitiveScene(sphere(), shaded(scene::ShadingModel::Seeliger, 0)), "seeliger"); }

TEST_F(HardCases, PhongTableWithZeroShininessIsPowZeroZeroSafe) {
    expectFinite(singlePrimitiveScene(sphere(), shaded(scene::ShadingModel::Phong, 0)), "phong n = 0");
}

TEST_F(HardCases, PhongTableWithShininessTenThousand) {
    expectFinite(singlePrimitiveScene(sphere(), shaded(scene::ShadingModel::Phong, 1e4f)), "phong n = 1e4");
}

TEST_F(HardCases, GlLightingWithZeroNormalsAndGrazingAngles) {
    scene::Primitive p = sphere();
    for (size_t i = 0; i < p.vertices.size(); i += 7) p.vertices[i].normal = glm::vec3(0); // zero normals
    scene::Material m;
    m.roughness = 0.0f; // n = 10^4
    expectFinite(singlePrimitiveScene(p, m), "lit with zero normals");
}

TEST_F(HardCases, FarFromOriginGeometryWithTheCameraNearIt) {
    scene::Material m;
    scene::Scene s = singlePrimitiveScene(sphere(), m, false);
    const glm::vec3 far(1e5f, -1e5f, 1e5f);
    s.instances[0].world = glm::translate(glm::mat4(1), far);
    s.cameras[0].world = glm::translate(glm::mat4(1), far + glm::vec3(0, 0, 2));
    expectFinite(s, "1e5 from the origin");
}

} // namespace
} // namespace obscura::test
