// The pbr lighting mode against its double-precision truth (lighting/pbr_reference.h): spheres
// of a metallic x roughness grid rendered into a float target, and for pixels on them the BRDF
// integrated over the environment numerically plus the punctual lights in closed form, at the
// exact sphere point the pixel's ray hits.
//
// The bound per pixel and channel is the method's: |GPU - truth| <= |split sum - truth| + delta.
// The first term is the split-sum approximation's own error (its three integrals taken exactly,
// so what remains is the approximation: the prefilter's N = V = R and the diffuse term without
// its (1 - F) weight); delta = 0.01 + 0.03 |truth| is what the maps' discretisation may add
// (128 texel faces with 64 importance samples a texel, six roughness levels interpolated
// linearly, a 64 x 64 BRDF table, half floats).
// Controls: renders of a known fault (a = roughness instead of roughness^2; metallic ignored)
// must break the bound.
#include <cmath>
#include <functional>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "pbr_reference.h"
#include "render/camera.h"
#include "render/maps/map_passes.h"
#include "scene/procedural.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

constexpr uint32_t kSize = 64;
const glm::vec3 kEye(0, 0.4f, 3.6f);

struct SphereCase {
    glm::vec3 base;
    float metallic, roughness;
};

// One unit sphere at the origin, finely tessellated so its interpolated normals and facets are
// within 1e-4 of the analytic sphere the truth is evaluated on.
scene::Scene sphereScene(const SphereCase& c, std::optional<scene::EnvironmentSourceKind> uniform, bool withLight) {
    scene::Scene s;
    s.source = "in-memory pbr sphere";
    scene::Material m;
    m.baseColorFactor = glm::vec4(c.base, 1);
    m.metallic = c.metallic;
    m.roughness = c.roughness;
    s.materials.push_back(m);
    scene::Primitive sphere = scene::uvSphere(1.0f, 256, 128);
    sphere.material = 0;
    s.meshes.push_back({"sphere", {sphere}});
    s.instances.push_back({0, 0, glm::mat4(1)});
    s.cameras.push_back(scene::cameraLookingAt(kEye, {0, 0, 0}, 0.7f, 0.5f, 20.0f));
    s.boundsMin = glm::vec3(-1);
    s.boundsMax = glm::vec3(1);
    if (withLight) {
        scene::Light l;
        l.type = scene::Light::Type::Directional;
        l.direction = glm::normalize(glm::vec3(0.5f, -0.6f, -0.7f));
        l.color = {1.0f, 0.95f, 0.9f};
        l.intensity = 2.0f;
        s.lights.push_back(l);
    }
    scene::EnvironmentExtension env;
    env.hasSource = true;
    env.sourceKind = uniform ? *uniform : scene::EnvironmentSourceKind::ProceduralSky;
    env.uniformRadiance = glm::vec3(1.0f);
    s.environment = env;
    return s;
}

struct PixelRay {
    int x, y;
    glm::dvec3 point, normal, toEye;
};

// Pixels whose ray through the centre hits the unit sphere with N.V >= 0.25 (away from the
// silhouette, where a pixel mixes facets), every `stride` pixels.
std::vector<PixelRay> spherePixels(const scene::Scene& s, int stride) {
    const ViewSetup view = cameraView(s, 0, 1.0f);
    const glm::dmat4 clipToWorld = glm::inverse(glm::dmat4(view.projection) * view.view);
    std::vector<PixelRay> out;
    for (int y = stride / 2; y < int(kSize); y += stride)
        for (int x = stride / 2; x < int(kSize); x += stride) {
            const glm::dvec2 ndc(2.0 * (x + 0.5) / kSize - 1.0, 2.0 * (y + 0.5) / kSize - 1.0);
            glm::dvec4 a = clipToWorld * glm::dvec4(ndc, 0.2, 1.0), b = clipToWorld * glm::dvec4(ndc, 0.8, 1.0);
            const glm::dvec3 o = glm::dvec3(a) / a.w, d = glm::normalize(glm::dvec3(b) / b.w - o);
            const double bq = glm::dot(o, d), cq = glm::dot(o, o) - 1.0, disc = bq * bq - cq;
            if (disc <= 0) continue;
            const glm::dvec3 p = o + d * (-bq - std::sqrt(disc));
            const glm::dvec3 n = glm::normalize(p), v = -d;
            if (glm::dot(n, v) < 0.25) continue;
            out.push_back({x, y, p, n, v});
        }
    return out;
}

glm::dvec3 punctual(const scene::Scene& s, const reference::PbrSurface& surface, const PixelRay& p) {
    glm::dvec3 sum(0);
    for (const auto& l : s.lights) // directional only here: E = colour x intensity (lux)
        sum += reference::pbrReflected(surface, p.normal, p.toEye, -glm::normalize(glm::dvec3(l.direction))) *
               glm::dvec3(l.color * l.intensity);
    return sum;
}

struct Comparison {
    int pixels = 0, outside = 0;
    double worstExcess = -1e9; // max over pixels and channels of |gpu - truth| - bound
    double meanGpuError = 0, meanSplitError = 0;
};

class PbrAccuracy : public GpuTest {
protected:
    // Renders the sphere with `rendered` (a fault for the controls) and compares with the truth
    // of `truthCase`.
    Comparison compare(const SphereCase& truthCase, const SphereCase& rendered, bool furnace) {
        const scene::Scene truthScene =
            sphereScene(truthCase, furnace ? std::optional(scene::EnvironmentSourceKind::Uniform) : std::nullopt, !furnace);
        RenderSettings settings;
        settings.width = settings.height = kSize;
        settings.floatTarget = true;
        settings.lighting = LightingMode::Pbr;
        const Rendered r =
            render(sphereScene(rendered, furnace ? std::optional(scene::EnvironmentSourceKind::Uniform) : std::nullopt, !furnace),
                   settings);
        const reference::Environment env = furnace ? reference::uniformEnvironment(glm::dvec3(1))
                                                   : reference::skyEnvironment(glm::dvec3(skySunDirection(truthScene)));
        const reference::PbrSurface surface{glm::dvec3(truthCase.base), truthCase.metallic, truthCase.roughness};
        reference::Quadrature q;
        q.grid = 64;
        Comparison c;
        for (const PixelRay& p : spherePixels(truthScene, 5)) {
            const glm::dvec3 lights = punctual(truthScene, surface, p);
            const glm::dvec3 truth = reference::integrateImageBasedLight(surface, p.normal, p.toEye, env, q) + lights;
            const glm::dvec3 split = reference::splitSumImageBasedLight(surface, p.normal, p.toEye, env, q) + lights;
            const float* px = &r.floatImage.pixels[(size_t(p.y) * kSize + size_t(p.x)) * 4];
            bool out = false;
            for (int ch = 0; ch < 3; ++ch) {
                const double gpuError = std::abs(px[ch] - truth[ch]), splitError = std::abs(split[ch] - truth[ch]);
                const double bound = splitError + 0.01 + 0.03 * std::abs(truth[ch]);
                c.worstExcess = std::max(c.worstExcess, gpuError - bound);
                out |= gpuError > bound;
                c.meanGpuError += gpuError / 3;
                c.meanSplitError += splitError / 3;
            }
            c.outside += out;
            c.pixels++;
        }
        c.meanGpuError /= std::max(c.pixels, 1);
        c.meanSplitError /= std::max(c.pixels, 1);
        return c;
    }
};

std::vector<SphereCase> grid() {
    std::vector<SphereCase> cases;
    for (float metallic : {0.0f, 1.0f})
        for (float roughness : {0.3f, 0.5f, 0.7f, 0.9f, 1.0f}) // the specular levels hold 0, 0.2, ... 1
            cases.push_back({metallic > 0 ? glm::vec3(0.95f, 0.64f, 0.54f) : glm::vec3(0.2f, 0.45f, 0.8f), metallic, roughness});
    return cases;
}

std::string describe(const SphereCase& c, const Comparison& r) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "metallic %.2f roughness %.2f: %d of %d pixels outside, worst excess %.4f, mean error %.4f "
                  "(split sum alone %.4f)",
                  c.metallic, c.roughness, r.outside, r.pixels, r.worstExcess, r.meanGpuError, r.meanSplitError);
    return text;
}

TEST_F(PbrAccuracy, SpheresUnderTheSkyAndASunAgreeWithTheNumericalIntegral) {
    for (const SphereCase& c : grid()) {
        const Comparison r = compare(c, c, false);
        std::printf("sky + sun, %s\n", describe(c, r).c_str());
        EXPECT_GT(r.pixels, 40);
        EXPECT_EQ(r.outside, 0) << describe(c, r);
    }
}

// The white furnace: in a uniform environment of radiance 1 each pixel shows the BRDF's
// directional albedo (what an energy-conserving BRDF reflects of a white world).
TEST_F(PbrAccuracy, WhiteFurnaceGivesTheDirectionalAlbedo) {
    for (const SphereCase& c : grid()) {
        SphereCase white = c;
        white.base = glm::vec3(1.0f);
        const Comparison r = compare(white, white, true);
        std::printf("furnace, %s\n", describe(white, r).c_str());
        EXPECT_GT(r.pixels, 40);
        EXPECT_EQ(r.outside, 0) << describe(white, r);
    }
    // The furnace answer itself, apart from the sphere: a white metal reflects at most 1, and a
    // rough one loses energy to the single-scattering BRDF (about 40 % at roughness 1 seen head-on).
    const glm::dvec3 smooth = reference::directionalAlbedo({glm::dvec3(1), 1.0, 0.25}, 1.0);
    const glm::dvec3 rough = reference::directionalAlbedo({glm::dvec3(1), 1.0, 1.0}, 1.0);
    EXPECT_LE(smooth.r, 1.0 + 1e-3);
    EXPECT_GT(smooth.r, 0.9);
    EXPECT_LT(rough.r, 0.75);
}

// Controls: the comparison catches a renderer that squares the roughness once too few times
// (a = roughness) or that ignores metallic.
TEST_F(PbrAccuracy, KnownFaultsBreakTheBound) {
    const SphereCase rough{{0.95f, 0.64f, 0.54f}, 1.0f, 0.25f};
    SphereCase unsquared = rough;
    unsquared.roughness = std::sqrt(rough.roughness); // what a = roughness would draw
    EXPECT_GT(compare(rough, unsquared, false).outside, 5) << "a = roughness was not caught";
    SphereCase dielectric = rough;
    dielectric.metallic = 0.0f;
    EXPECT_GT(compare(rough, dielectric, false).outside, 5) << "metallic ignored was not caught";
}

// The reference's own quadrature: 64 x 64 cells agree with 256 x 256 to 1e-3 where the tests use it.
TEST(PbrReference, QuadratureHasConverged) {
    const reference::Environment sky = reference::skyEnvironment(glm::normalize(glm::dvec3(0.4, 0.6, -0.7)));
    const glm::dvec3 N = glm::normalize(glm::dvec3(0.3, 0.5, 0.8)), V = glm::normalize(glm::dvec3(0, 0.2, 1));
    for (double roughness : {0.25, 1.0}) {
        const reference::PbrSurface s{glm::dvec3(0.9, 0.6, 0.5), 1.0, roughness};
        reference::Quadrature coarse, fine;
        coarse.grid = 64;
        fine.grid = 256;
        fine.discGrid = 64;
        const glm::dvec3 a = reference::integrateImageBasedLight(s, N, V, sky, coarse);
        const glm::dvec3 b = reference::integrateImageBasedLight(s, N, V, sky, fine);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1e-3) << "roughness " << roughness;
    }
}

} // namespace
} // namespace obscura::test
