// Point and spot lights on a flat lit grid, per pixel against a double-precision CPU evaluation
// of docs/scene-format.md, "Lighting of plain glTF materials" (fragment mode): inverse square
// windowed to zero at `range` (KHR_lights_punctual's window, clamp(1 - (d/range)^4, 0, 1)) and a
// smooth cone between the two angles (tests/effects/grid_reference.h gives each pixel's interval).
#include <cmath>

#include <gtest/gtest.h>

#include "effects/effect_scenes.h"
#include "effects/grid_reference.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

constexpr int kGrid = 32;
constexpr uint32_t kSize = 96;
constexpr double kMargin = 1.5 / kSize;

// base white, metallic 0, roughness 1: kd = 1, ks = 0.04, ka = 1, n = clamp(2/1 - 2, 1, 1e4) = 1.
scene::Scene litGrid(const scene::Light& light) {
    scene::Material m;
    m.metallic = 0.0f;
    m.roughness = 1.0f;
    scene::Scene s = singlePrimitiveScene(grid(kGrid), m);
    s.lights.push_back(light);
    return s;
}

// A point light at `at`; range 0: no window.
scene::Light pointLight(glm::vec3 at, float intensity, float range = 0.0f) {
    scene::Light light;
    light.type = scene::Light::Type::Point;
    light.position = at;
    light.intensity = intensity;
    light.range = range;
    return light;
}

// The smooth cone, as the contract leaves its exact shape open: with t = (cos - cosOuter) /
// (cosInner - cosOuter) in (0, 1), any smooth monotone edge with zero slope at neither, one or
// both ends (linear t, KHR's t^2, smoothstep 3t^2 - 2t^3) lies in [t^2, 2t - t^2]; a hard edge
// (0 or 1 across the transition) lies outside. 1 inside the inner cone, 0 outside the outer.
std::pair<double, double> spotFactorRange(double cosAxis, double cosInner, double cosOuter) {
    if (cosAxis >= cosInner) return {1, 1};
    if (cosAxis <= cosOuter) return {0, 0};
    const double t = (cosAxis - cosOuter) / (cosInner - cosOuter);
    return {t * t, 2 * t - t * t};
}

class LightFalloff : public GpuTest {
protected:
    // Renders the lit grid under `light` and checks every pixel against its interval.
    IntervalCheck renderAndCheck(const scene::Light& light) {
        const scene::Scene s = litGrid(light);
        const Rendered r = renderToFloat(s, kSize);
        const glm::dvec3 camera(glm::dvec4(s.cameras[0].world[3]));
        const glm::dvec3 lightEye = glm::dvec3(light.position) - camera, axis = glm::normalize(glm::dvec3(light.direction));
        const glm::dvec3 Ld = glm::dvec3(light.color) * double(light.intensity);
        auto shade = [&](const GridPoint& g) -> ColorRange {
            const glm::dvec3 N = unitOr(g.normal, {0, 0, 1}), V = unitOr(-g.eyePosition, {0, 0, 1});
            const glm::dvec3 toLight = lightEye - g.eyePosition;
            const double d = glm::length(toLight);
            const glm::dvec3 L = toLight / d;
            double att = 1.0 / (d * d);
            if (light.range > 0) att *= std::clamp(1.0 - std::pow(d / light.range, 4.0), 0.0, 1.0);
            std::pair<double, double> spot{1, 1};
            if (light.type == scene::Light::Type::Spot)
                spot = spotFactorRange(glm::dot(-L, axis), std::cos(double(light.innerConeAngle)),
                                       std::cos(double(light.outerConeAngle)));
            const glm::dvec3 ambient(0.1); // ka La
            const double NL = glm::dot(N, L);
            if (NL <= 0) return ambient;
            const glm::dvec3 lit = Ld * (NL + 0.04 * std::max(glm::dot(V, 2.0 * NL * N - L), 0.0));
            return ColorRange(ambient + att * spot.first * lit, ambient + att * spot.second * lit);
        };
        // Float rounding of d, N.L and the window: relative 1e-5 of the value.
        const IntervalCheck check =
            checkAgainstGrid(r.floatImage, s, kGrid, kMargin, shade, [](double, double hi) { return 1e-5 + 1e-5 * hi; });
        std::cout << "[light falloff] " << check.describe() << "\n";
        return check;
    }
};

TEST_F(LightFalloff, PointLightIsInverseSquareWindowedToZeroAtItsRange) {
    // 0.3 above the grid's centre, range 0.5: the window closes at 0.4 from the centre, inside
    // the view, so the lit disc, its soft edge and the unlit (ambient only) rest all show.
    const IntervalCheck check = renderAndCheck(pointLight({0.05f, -0.02f, 0.3f}, 0.2f, 0.5f));
    EXPECT_GT(check.checked, kSize * kSize / 2);
    EXPECT_TRUE(check.passed()) << check.describe();
}

TEST_F(LightFalloff, PointLightWithoutRangeIsPlainInverseSquare) {
    const IntervalCheck check = renderAndCheck(pointLight({-0.1f, 0.1f, 0.4f}, 0.3f));
    EXPECT_TRUE(check.passed()) << check.describe();
}

TEST_F(LightFalloff, SpotLightHasASmoothEdgeBetweenItsInnerAndOuterCone) {
    // 1 above the grid, pointing down: inner cone radius tan(0.2) = 0.2, outer tan(0.4) = 0.42.
    scene::Light light = pointLight({0.0f, 0.03f, 1.0f}, 1.0f);
    light.type = scene::Light::Type::Spot;
    light.direction = {0.0f, 0.0f, -1.0f};
    light.innerConeAngle = 0.2f;
    light.outerConeAngle = 0.4f;
    const IntervalCheck check = renderAndCheck(light);
    EXPECT_GT(check.checked, kSize * kSize / 2);
    EXPECT_TRUE(check.passed()) << check.describe();
}

TEST(LightFalloffReference, SpotIntervalAcceptsSmoothEdgesAndRejectsHardOnes) {
    // The interval's own negative control: smoothstep, t and t^2 inside, steps outside.
    const double ci = std::cos(0.2), co = std::cos(0.4);
    for (double t = 0.05; t < 1.0; t += 0.05) {
        const auto [lo, hi] = spotFactorRange(co + t * (ci - co), ci, co);
        for (double smooth : {t, t * t, 3 * t * t - 2 * t * t * t}) {
            EXPECT_GE(smooth, lo - 1e-12) << t;
            EXPECT_LE(smooth, hi + 1e-12) << t;
        }
        EXPECT_GT(1.0, hi) << "a hard edge at the outer cone (factor 1) must fall outside, t = " << t;
        EXPECT_LT(0.0, lo) << "a hard edge at the inner cone (factor 0) must fall outside, t = " << t;
    }
}

} // namespace
} // namespace obscura::test
