// Lighting mode gl at its hard cases, against a double-precision CPU evaluation of the
// contract's formula (docs/scene-format.md, "Lighting of plain glTF materials", mode gl) with
// the limits shaders/gl_lighting.glsl states where GL itself has none: zero-length normals,
// a light exactly at a vertex (d = 0), a spot axis of zero length, shininess from roughness 1
// (2/a^2 - 2 = 0) and roughness 0 (10^4, clamped to GL's 128) with n.h = 0 (0^n).
//
// Each case is one triangle seen by an orthographic camera into an RGBA32F target, so the
// rasterizer's interpolation is linear in the pixel: every pixel whose centre lies inside the
// triangle (all barycentrics >= 0.02) must equal the barycentric mix of the three CPU vertex
// colours within 1e-4 (float evaluation: about 1e-5 relative through exp2/log2 of pow with
// n <= 128, 1e-6 from interpolation), and every value of the image must be finite.
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "render/camera.h"
#include "scene/procedural.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

constexpr uint32_t kSize = 64;
constexpr double kTolerance = 1e-4;
constexpr double kGlobalAmbient = 0.1;

glm::dvec3 unitOr(const glm::dvec3& v, const glm::dvec3& fallback) {
    const double l = glm::length(v);
    return l > 0 ? v / l : fallback;
}

// The contract's gl-mode colour of one vertex, in double, eye space.
glm::dvec4 glVertexColor(const scene::Material& m, const glm::dvec4& vertexColor, const glm::dvec3& P, const glm::dvec3& normal,
                         const std::vector<scene::Light>& lights, const glm::dmat4& view) {
    const glm::dvec4 base = glm::dvec4(m.baseColorFactor) * vertexColor;
    const glm::dvec3 rgb(base);
    const double metallic = m.metallic;
    const double a = std::max(double(m.roughness) * m.roughness, 1e-3); // the renderer's floor on roughness^2
    const double shininess = std::min(std::clamp(2.0 / (a * a) - 2.0, 1.0, 1e4), 128.0);
    const glm::dvec3 kd = rgb * (1.0 - metallic), ks = glm::mix(glm::dvec3(0.04), rgb, metallic);
    const glm::dvec3 n = unitOr(normal, {0, 0, 1});
    glm::dvec3 c = glm::dvec3(m.emissiveFactor) + rgb * kGlobalAmbient;
    std::vector<scene::Light> used = lights;
    if (used.empty()) { // the headlight: towards (0, 0, 1) in eye space, white
        scene::Light head;
        head.direction = glm::vec3(glm::inverse(glm::dmat3(view)) * glm::dvec3(0, 0, -1));
        used.push_back(head);
    }
    const glm::dmat3 rotation(view);
    for (size_t i = 0; i < used.size() && i < 8; ++i) {
        const scene::Light& l = used[i];
        const glm::dvec3 color = glm::dvec3(l.color) * double(l.intensity);
        glm::dvec3 VP;
        double att = 1.0;
        if (l.type == scene::Light::Type::Directional) {
            VP = unitOr(rotation * -glm::dvec3(l.direction), {0, 0, 0});
        } else {
            const glm::dvec3 toLight = glm::dvec3(view * glm::dvec4(glm::dvec3(l.position), 1.0)) - P;
            att = 1.0 / std::max(glm::dot(toLight, toLight), 1e-30);
            VP = unitOr(toLight, {0, 0, 0}); // at the vertex: no direction
            if (l.type == scene::Light::Type::Spot) {
                const glm::dvec3 axis = unitOr(rotation * glm::dvec3(l.direction), {0, 0, 0});
                if (std::max(glm::dot(-VP, axis), 0.0) < std::cos(double(l.outerConeAngle))) continue;
            }
        }
        const double nDotVP = glm::dot(n, VP);
        if (nDotVP <= 0) continue;
        const glm::dvec3 h = unitOr(VP + glm::dvec3(0, 0, 1), {0, 0, 0});
        const double nDotH = std::max(glm::dot(n, h), 0.0);
        c += att * (kd * color * nDotVP + ks * color * std::pow(nDotH, shininess));
    }
    return glm::dvec4(glm::clamp(c, 0.0, 1.0), std::clamp(base.a, 0.0, 1.0));
}

struct HardCase {
    std::string name;
    std::array<glm::vec3, 3> positions; // world; the camera looks down -z from z = 3
    std::array<glm::vec3, 3> normals;
    scene::Material material;
    std::vector<scene::Light> lights;
};

void PrintTo(const HardCase& c, std::ostream* os) { *os << c.name; }

scene::Scene sceneOf(const HardCase& c) {
    scene::Scene s;
    s.source = "in-memory lighting hard case " + c.name;
    scene::Primitive p;
    for (int i = 0; i < 3; ++i) p.vertices.push_back({c.positions[size_t(i)], c.normals[size_t(i)], {0, 0}});
    p.indices = {0, 1, 2};
    p.material = 0;
    scene::Mesh mesh;
    mesh.primitives.push_back(scene::finishPrimitive(p));
    s.meshes.push_back(mesh);
    s.instances.push_back({0, 0, glm::mat4(1)});
    s.materials.push_back(c.material);
    s.lights = c.lights;
    scene::Camera cam;
    cam.type = scene::Camera::Type::Orthographic;
    cam.xmag = cam.ymag = 1.0f;
    cam.znear = 0.1f;
    cam.zfar = 10.0f;
    cam.world = glm::translate(glm::mat4(1), glm::vec3(0, 0, 3));
    s.cameras.push_back(cam);
    s.boundsMin = glm::vec3(-1);
    s.boundsMax = glm::vec3(1);
    return s;
}

scene::Material material(float roughness, float metallic, glm::vec3 color = glm::vec3(0.8f, 0.6f, 0.4f)) {
    scene::Material m;
    m.baseColorFactor = glm::vec4(color, 1);
    m.roughness = roughness;
    m.metallic = metallic;
    m.doubleSided = true; // the triangle is seen whichever way it winds
    return m;
}

scene::Light pointAt(glm::vec3 p, float intensity) {
    scene::Light l;
    l.type = scene::Light::Type::Point;
    l.position = p;
    l.intensity = intensity;
    return l;
}

std::vector<HardCase> cases() {
    const std::array<glm::vec3, 3> tri = {glm::vec3(-0.8f, -0.7f, 0), glm::vec3(0.8f, -0.6f, 0.2f),
                                          glm::vec3(-0.1f, 0.8f, -0.3f)};
    const glm::vec3 zero(0);
    const glm::vec3 up = glm::normalize(glm::vec3(0.1f, 0.2f, 1.0f));
    std::vector<HardCase> out;
    scene::Light sun;
    sun.direction = glm::normalize(glm::vec3(-0.3f, -0.2f, -1.0f));
    out.push_back({"ZeroLengthNormals", tri, {zero, zero, zero}, material(0.4f, 0.2f), {sun, pointAt({0.3f, 0.2f, 1.0f}, 0.5f)}});
    {
        // The other two vertices face the light, so it lights them and only vertex 0 is the limit.
        auto towards = [&](int i) { return glm::normalize(tri[0] - tri[size_t(i)] + glm::vec3(0, 0, 0.4f)); };
        out.push_back(
            {"LightExactlyAtAVertex", tri, {up, towards(1), towards(2)}, material(0.4f, 0.5f), {pointAt(tri[0], 1.0f), sun}});
    }
    {
        scene::Light s = pointAt({0.0f, 0.0f, 1.5f}, 2.0f);
        s.type = scene::Light::Type::Spot;
        s.direction = zero; // zero-length axis
        s.outerConeAngle = 0.7f;
        out.push_back({"SpotWithAZeroAxis", tri, {up, up, up}, material(0.5f, 0.0f), {s, sun}});
        s.outerConeAngle = 1.5707964f; // cos(outer) <= 0: the zero cosine passes the cone test
        out.push_back({"SpotWithAZeroAxisAndAQuarterTurnCone", tri, {up, up, up}, material(0.5f, 0.0f), {s}});
    }
    // n.h = 0 exactly while n.VP > 0: the specular term is 0^n.
    const glm::vec3 tilted = glm::normalize(glm::vec3(1, 0, -1));
    scene::Light side;
    side.direction = glm::vec3(-1, 0, 0); // VP = (1, 0, 0): h = (1, 0, 1)/sqrt 2, n.h = 0
    out.push_back({"ShininessZeroFromRoughnessOne", tri, {tilted, tilted, tilted}, material(1.0f, 1.0f), {side}});
    out.push_back({"ShininessTenThousandFromRoughnessZero", tri, {tilted, tilted, tilted}, material(0.0f, 1.0f), {side}});
    out.push_back({"ShininessTenThousandHighlight", tri, {up, up, up}, material(0.0f, 1.0f), {}}); // headlight along n
    return out;
}

class GlLightingHardCase : public GpuTest, public ::testing::WithParamInterface<HardCase> {};

TEST_P(GlLightingHardCase, FiniteAndEqualToTheDoublePrecisionFormula) {
    const HardCase& c = GetParam();
    const scene::Scene s = sceneOf(c);
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.color = ColorMode::Legacy;
    settings.lighting = LightingMode::Gl;
    settings.floatTarget = true;
    const Rendered r = render(s, settings);
    ASSERT_EQ(r.floatImage.pixels.size(), size_t(kSize) * kSize * 4);
    size_t nonFinite = 0;
    for (float v : r.floatImage.pixels) nonFinite += !std::isfinite(v);
    EXPECT_EQ(nonFinite, 0u) << c.name << ": NaN or Inf in the float target";

    const ViewSetup view = cameraView(s, -1, 1.0f);
    std::array<glm::dvec4, 3> colors;
    std::array<glm::dvec2, 3> screen;
    const glm::dmat4 clip = glm::dmat4(view.projection) * view.view;
    for (int i = 0; i < 3; ++i) {
        const glm::dvec3 eye = glm::dvec3(view.view * glm::dvec4(glm::dvec3(c.positions[size_t(i)]), 1.0));
        const glm::dvec3 eyeNormal =
            glm::dmat3(view.view) * glm::dvec3(c.normals[size_t(i)]); // no scale: inverse transpose = itself
        colors[size_t(i)] = glVertexColor(c.material, glm::dvec4(1), eye, eyeNormal, c.lights, view.view);
        const glm::dvec4 p = clip * glm::dvec4(glm::dvec3(c.positions[size_t(i)]), 1.0);
        screen[size_t(i)] = {(p.x / p.w * 0.5 + 0.5) * kSize, (p.y / p.w * 0.5 + 0.5) * kSize}; // Vulkan: y down already
    }
    const glm::dvec2 e1 = screen[1] - screen[0], e2 = screen[2] - screen[0];
    const double area = e1.x * e2.y - e1.y * e2.x;
    ASSERT_GT(std::fabs(area), 100.0);
    size_t checked = 0;
    double worst = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const glm::dvec2 q = glm::dvec2(x + 0.5, y + 0.5) - screen[0];
            const double b1 = (q.x * e2.y - q.y * e2.x) / area, b2 = (e1.x * q.y - e1.y * q.x) / area, b0 = 1.0 - b1 - b2;
            if (b0 < 0.02 || b1 < 0.02 || b2 < 0.02) continue;
            const glm::dvec4 expected = b0 * colors[0] + b1 * colors[1] + b2 * colors[2];
            const float* got = &r.floatImage.pixels[(size_t(y) * kSize + x) * 4];
            for (int k = 0; k < 4; ++k) worst = std::max(worst, std::fabs(double(got[k]) - expected[k]));
            ++checked;
        }
    std::cout << "[gl lighting hard case] " << c.name << ": " << checked << " pixels, worst |d| " << worst << "; vertex colours ("
              << colors[0].r << " " << colors[0].g << " " << colors[0].b << ") (" << colors[1].r << " " << colors[1].g << " "
              << colors[1].b << ") (" << colors[2].r << " " << colors[2].g << " " << colors[2].b << ")\n";
    EXPECT_GT(checked, 300u) << "the triangle should cover the image's middle";
    EXPECT_LE(worst, kTolerance) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Cases, GlLightingHardCase, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<HardCase>& info) { return info.param.name; });

} // namespace
} // namespace obscura::test
