// Lighting mode gl against OpenGL's own lighting: each case is a scene built in code, rendered
// by Obscura (--lighting gl, legacy colour) and by Mesa's fixed function through OSMesa
// (tools/gl_reference: glLight, glMaterial, glLightModel two-sided, GL_SINGLE_COLOR), same
// meshes, camera and lights, then compared pixel by pixel.
//
// Metric: PSNR over R, G, B of the pixels that show geometry in either image (a pixel whose
// colour differs from the clear colour in one of them), so the background cannot raise it.
// Bound: 45 dB. What is left between the two is float rounding of the per-vertex colour and
// its 8-bit quantisation, and edge pixels the two rasterizers cover differently (a 1/255
// error on every pixel is 48 dB; the bound leaves room for a few edge pixels). A per-pixel
// evaluation of the same coarse meshes (fragment mode) and a 5 % brighter light are far below.
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_reference.h"
#include "render/camera.h"
#include "scene/gltf_loader.h"
#include "scene/procedural.h"
#include "support/image_compare.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

constexpr uint32_t kSize = 256;
constexpr double kPsnrBound = 45.0;

// ---- the metric ----

struct CoveredPsnr {
    double psnr = 0;
    size_t pixels = 0; // covered in either image
};

CoveredPsnr coveredPsnr(const Rgba8Image& a, const Rgba8Image& b, const glm::vec4& clear) {
    CoveredPsnr out;
    if (a.width != b.width || a.height != b.height) return out;
    const uint8_t bg[3] = {uint8_t(std::lround(clear.r * 255)), uint8_t(std::lround(clear.g * 255)),
                           uint8_t(std::lround(clear.b * 255))};
    double sum = 0;
    for (size_t i = 0; i + 3 < a.pixels.size(); i += 4) {
        bool covered = false;
        for (int c = 0; c < 3; ++c) covered |= a.pixels[i + size_t(c)] != bg[c] || b.pixels[i + size_t(c)] != bg[c];
        if (!covered) continue;
        ++out.pixels;
        for (int c = 0; c < 3; ++c) {
            const double d = double(a.pixels[i + size_t(c)]) - double(b.pixels[i + size_t(c)]);
            sum += d * d;
        }
    }
    if (out.pixels == 0) return out;
    const double mse = sum / double(out.pixels * 3);
    out.psnr = mse == 0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
    return out;
}

// ---- scenes ----

scene::Material plastic(glm::vec3 color, float roughness, float metallic = 0.0f) {
    scene::Material m;
    m.baseColorFactor = glm::vec4(color, 1.0f);
    m.roughness = roughness;
    m.metallic = metallic;
    return m;
}

scene::Light directional(glm::vec3 travels, float intensity = 1.0f, glm::vec3 color = glm::vec3(1)) {
    scene::Light l;
    l.type = scene::Light::Type::Directional;
    l.direction = glm::normalize(travels);
    l.intensity = intensity;
    l.color = color;
    return l;
}

scene::Light point(glm::vec3 at, float intensity, glm::vec3 color = glm::vec3(1)) {
    scene::Light l;
    l.type = scene::Light::Type::Point;
    l.position = at;
    l.intensity = intensity;
    l.color = color;
    l.range = 0.5f; // KHR's window: GL has none, gl mode ignores it
    return l;
}

scene::Light spot(glm::vec3 at, glm::vec3 travels, float outer, float inner, float intensity) {
    scene::Light l = point(at, intensity);
    l.type = scene::Light::Type::Spot;
    l.direction = glm::normalize(travels);
    l.outerConeAngle = outer;
    l.innerConeAngle = inner;
    return l;
}

struct SceneBuilder {
    scene::Scene s;
    explicit SceneBuilder(const std::string& name) { s.source = "in-memory lighting case " + name; }
    SceneBuilder& add(scene::Primitive p, const scene::Material& m, const glm::mat4& world = glm::mat4(1)) {
        p.material = int(s.materials.size());
        s.materials.push_back(m);
        scene::Mesh mesh;
        mesh.primitives.push_back(std::move(p));
        s.meshes.push_back(mesh);
        s.instances.push_back({int(s.meshes.size()) - 1, int(s.instances.size()), world});
        return *this;
    }
    SceneBuilder& light(const scene::Light& l) {
        s.lights.push_back(l);
        return *this;
    }
    scene::Scene camera(glm::vec3 eye, glm::vec3 target, float yfov = 0.8f) {
        s.cameras.push_back(scene::cameraLookingAt(eye, target, yfov, 0.3f, 30.0f));
        s.boundsMin = glm::vec3(-4);
        s.boundsMax = glm::vec3(4);
        return s;
    }
};

scene::Image ringImage(uint32_t size) {
    return scene::rgba8Image(size, size, [size](uint32_t x, uint32_t y) {
        const float sx = 2.0f * (float(x) + 0.5f) / float(size) - 1.0f, sy = 2.0f * (float(y) + 0.5f) / float(size) - 1.0f;
        const float r = std::sqrt(sx * sx + sy * sy), a = std::atan2(sy, sx);
        return glm::u8vec4(uint8_t(150 + 100 * std::cos(a)), uint8_t(150 + 100 * std::sin(a)),
                           uint8_t(std::fmod(r * 5.0f, 1.0f) < 0.2f ? 60 : 240), 255);
    });
}

scene::Image checkerImage(uint32_t size) {
    return scene::rgba8Image(size, size, [](uint32_t x, uint32_t y) {
        const bool dark = ((x / 8) + (y / 8)) % 2 == 0;
        return dark ? glm::u8vec4(90, 120, 200, 255) : glm::u8vec4(250, 230, 160, 255);
    });
}

// Adds a 2D texture (LINEAR, level 0 only, so no mipmap generation enters) and returns its index.
int addTexture(scene::Scene& s, scene::Image image, int wrap) {
    s.images.push_back(std::move(image));
    s.samplers.push_back({9729, 9729, wrap, wrap});
    s.textures.push_back({int(s.images.size()) - 1, int(s.samplers.size()) - 1});
    return int(s.textures.size()) - 1;
}

struct LitCase {
    std::string name;
    std::function<scene::Scene()> build;
};

void PrintTo(const LitCase& c, std::ostream* os) { *os << c.name; }

std::vector<LitCase> cases() {
    std::vector<LitCase> out;
    out.push_back({"CoarseSpheres", [] {
                       return SceneBuilder("CoarseSpheres")
                           .add(scene::uvSphere(0.9f, 10, 6), plastic({0.8f, 0.2f, 0.15f}, 0.5f),
                                glm::translate(glm::mat4(1), {-1.05f, 0, 0}))
                           .add(scene::uvSphere(0.9f, 12, 8), plastic({0.3f, 0.5f, 0.95f}, 0.3f, 0.9f),
                                glm::translate(glm::mat4(1), {1.05f, 0, 0}))
                           .light(directional({-0.3f, -0.4f, -0.9f}))
                           .camera({0, 0.6f, 4.6f}, {0, 0, 0});
                   }});
    out.push_back({"PointLightNearPlane", [] {
                       return SceneBuilder("PointLightNearPlane")
                           .add(scene::gridQuad({-2, 0, 2}, {4, 0, 0}, {0, 0, -4}, 16), plastic({0.7f, 0.7f, 0.65f}, 0.6f))
                           .light(point({0.3f, 0.35f, 0.2f}, 0.6f))
                           .camera({0, 3.0f, 3.2f}, {0, 0, 0});
                   }});
    out.push_back({"SpotConeEdgeOnFloor", [] {
                       return SceneBuilder("SpotConeEdgeOnFloor")
                           .add(scene::gridQuad({-3, 0, 3}, {6, 0, 0}, {0, 0, -6}, 40), plastic({0.8f, 0.75f, 0.6f}, 0.7f))
                           .light(spot({0.2f, 2.0f, 0.1f}, {0.1f, -1.0f, 0.05f}, 0.45f, 0.3f, 6.0f))
                           .light(directional({0.3f, -1.0f, 0.2f}, 0.15f))
                           .camera({0, 4.0f, 3.5f}, {0, 0, 0});
                   }});
    out.push_back({"DoubleSidedQuadFromBehindWithVertexColors", [] {
                       scene::Primitive quad = scene::gridQuad({-1.5f, -1.5f, 0}, {3, 0, 0}, {0, 3, 0}, 4); // front faces +z
                       for (auto& v : quad.vertices)
                           v.color =
                               glm::vec4(0.3f + 0.7f * (v.position.x + 1.5f) / 3.0f, 0.3f + 0.7f * (v.position.y + 1.5f) / 3.0f,
                                         1.0f - 0.6f * (v.position.x + 1.5f) / 3.0f, 1.0f);
                       quad.hasVertexColors = true;
                       scene::Material m = plastic({1, 1, 1}, 0.4f, 0.3f);
                       m.doubleSided = true;
                       return SceneBuilder("DoubleSidedQuadFromBehind")
                           .add(quad, m)
                           .light(point({0.6f, 0.4f, -1.2f}, 1.2f))               // behind: lights the back side
                           .light(directional({0, 0, -1}, 0.8f, {1, 0.3f, 0.3f})) // from the front: must not show
                           .camera({0.4f, 0.3f, -4.0f}, {0, 0, 0});
                   }});
    out.push_back({"MaterialVarietyUnderTheHeadlight", [] {
                       SceneBuilder b("MaterialVariety");
                       scene::Material emissive = plastic({0.2f, 0.2f, 0.25f}, 0.9f);
                       emissive.emissiveFactor = {0.35f, 0.15f, 0.0f};
                       scene::Material textured = plastic({1, 1, 1}, 0.05f, 0.5f); // shininess far above GL's 128
                       const scene::Material materials[6] = {plastic({0.8f, 0.3f, 0.2f}, 0.5f),
                                                             plastic({1.0f, 0.78f, 0.34f}, 0.3f, 1.0f),
                                                             plastic({0.2f, 0.7f, 0.3f}, 0.1f),
                                                             emissive,
                                                             textured,
                                                             plastic({0.6f, 0.6f, 0.9f}, 1.0f)}; // roughness 1: n = 0 -> 1
                       for (int i = 0; i < 6; ++i)
                           b.add(scene::uvSphere(0.55f, 16, 10), materials[i],
                                 glm::translate(glm::mat4(1), {-1.3f + 1.3f * float(i % 3), i < 3 ? 0.65f : -0.65f, 0}));
                       const int tex = addTexture(b.s, checkerImage(64), 10497);
                       b.s.materials[4].baseColorTexture.texture = tex;
                       return b.camera({0, 0, 4.8f}, {0, 0, 0}); // no light: the headlight
                   }});
    out.push_back({"LightingWithSphereMapTexgen", [] {
                       SceneBuilder b("LightingWithSphereMapTexgen");
                       scene::Material m = plastic({0.9f, 0.9f, 0.9f}, 0.4f);
                       scene::TexgenExtension tg;
                       tg.coords[0].mode = tg.coords[1].mode = scene::TexgenMode::SphereMap;
                       tg.combine = scene::Combine::Modulate;
                       m.texgen = tg;
                       b.add(scene::uvSphere(1.2f, 20, 14), m, glm::rotate(glm::mat4(1), 0.5f, glm::vec3(1, 0, 0.2f)));
                       b.s.materials[0].texgen->source.kind = scene::TextureSourceKind::Texture2D;
                       b.s.materials[0].texgen->source.texture = addTexture(b.s, ringImage(128), 33071);
                       return b.light(directional({-0.5f, -0.4f, -0.8f}, 0.9f))
                           .light(point({1.5f, 1.2f, 1.8f}, 2.0f, {0.4f, 0.6f, 1.0f}))
                           .camera({0.3f, 0.5f, 4.2f}, {0, 0, 0});
                   }});
    out.push_back({"NineLightsUseTheFirstEight", [] {
                       SceneBuilder b("NineLights");
                       b.add(scene::gridQuad({-2, 0, 2}, {4, 0, 0}, {0, 0, -4}, 24), plastic({0.8f, 0.8f, 0.8f}, 0.8f));
                       for (int i = 0; i < 8; ++i)
                           b.light(point({-1.6f + 0.45f * float(i), 0.6f, -1.0f + 0.25f * float(i)}, 0.08f,
                                         {0.5f + 0.5f * float(i % 2), 0.5f + 0.5f * float(i % 3 == 0), 1.0f}));
                       b.light(point({1.5f, 0.4f, 1.5f}, 3.0f)); // the ninth: bright, and dropped
                       return b.camera({0, 3.2f, 3.4f}, {0, 0, 0});
                   }});
    return out;
}

// ---- the two renderers ----

// What legacy renders clear to where the scene sets no background (docs/scene-format.md):
// GL's black, alpha 1.
const glm::vec4 kLegacyClear{0.0f, 0.0f, 0.0f, 1.0f};

gl_reference::Options glOptions(const scene::Scene& s) {
    gl_reference::Options o;
    o.width = o.height = kSize;
    o.view = cameraView(s, -1, 1.0f);
    o.clearColor = kLegacyClear; // what the renderer clears to
    return o;
}

RenderSettings obscuraSettings(LightingMode lighting) {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.color = ColorMode::Legacy;
    settings.lighting = lighting;
    return settings;
}

class GlLightingMatchesFixedFunctionGl : public GpuTest, public ::testing::WithParamInterface<LitCase> {};

TEST_P(GlLightingMatchesFixedFunctionGl, PixelByPixel) {
    const LitCase& c = GetParam();
    const scene::Scene s = c.build();
    const Rendered obscura = render(s, obscuraSettings(LightingMode::Gl));
    const Rgba8Image reference = gl_reference::renderWithGl(s, glOptions(s));
    const CoveredPsnr cmp = coveredPsnr(obscura.image, reference, kLegacyClear);
    std::cout << "[gl lighting vs OSMesa] " << c.name << ": PSNR " << cmp.psnr << " dB over " << cmp.pixels << " covered pixels ("
              << compareImages(obscura.image, reference).describe() << ")\n";
    const std::string base = outputDir() + "/gl_lighting_osmesa_" + c.name;
    writePng(base + "_obscura.png", obscura.image);
    writePng(base + "_gl.png", reference);
    writePng(base + "_diff.png", diffImage(obscura.image, reference));
    EXPECT_GT(nonBackgroundShare(reference), 0.1) << "the GL render should show the scene";
    EXPECT_GT(double(cmp.pixels), 0.1 * kSize * kSize);
    EXPECT_GE(cmp.psnr, kPsnrBound) << "images in " << base << "_*.png";
}

INSTANTIATE_TEST_SUITE_P(Cases, GlLightingMatchesFixedFunctionGl, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<LitCase>& info) { return info.param.name; });

class GlLightingDifferentialTest : public GpuTest {};

const LitCase& caseNamed(const std::string& name) {
    static const std::vector<LitCase> all = cases();
    for (const auto& c : all)
        if (c.name == name) return c;
    throw std::runtime_error("no case " + name);
}

TEST_F(GlLightingDifferentialTest, PerPixelLightingOfTheSameCoarseMeshesFailsTheBound) {
    // Fragment mode lights the same coarse spheres per pixel (and with its own specular form):
    // the comparison must see that it is not GL's Gouraud shading.
    const scene::Scene s = caseNamed("CoarseSpheres").build();
    const Rendered perPixel = render(s, obscuraSettings(LightingMode::Fragment));
    const Rgba8Image reference = gl_reference::renderWithGl(s, glOptions(s));
    const CoveredPsnr cmp = coveredPsnr(perPixel.image, reference, kLegacyClear);
    std::cout << "[gl lighting vs OSMesa] CoarseSpheres lit per pixel: PSNR " << cmp.psnr << " dB\n";
    EXPECT_LT(cmp.psnr, kPsnrBound);
}

TEST_F(GlLightingDifferentialTest, LightsFivePercentTooBrightFailTheBound) {
    for (const char* name : {"CoarseSpheres", "SpotConeEdgeOnFloor", "DoubleSidedQuadFromBehindWithVertexColors"}) {
        const scene::Scene s = caseNamed(name).build();
        const Rendered obscura = render(s, obscuraSettings(LightingMode::Gl));
        scene::Scene brighter = s;
        for (auto& l : brighter.lights) l.intensity *= 1.05f;
        const CoveredPsnr cmp = coveredPsnr(obscura.image, gl_reference::renderWithGl(brighter, glOptions(s)), kLegacyClear);
        std::cout << "[gl lighting vs OSMesa] " << name << " with GL's lights 5 % brighter: PSNR " << cmp.psnr << " dB\n";
        EXPECT_LT(cmp.psnr, kPsnrBound) << name;
    }
}

// ---- scenes of scenes/ with plain lit materials (texgen on top in three), in gl mode, against GL ----

class GlLightingSceneMatchesFixedFunctionGl : public GpuTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(GlLightingSceneMatchesFixedFunctionGl, PixelByPixel) {
    const scene::Scene s = scene::loadScene(sourcePath("scenes/" + GetParam()));
    const Rendered obscura = render(s, obscuraSettings(LightingMode::Gl));
    const Rgba8Image reference = gl_reference::renderWithGl(s, glOptions(s));
    const CoveredPsnr cmp = coveredPsnr(obscura.image, reference, kLegacyClear);
    const Rendered perPixel = render(s, obscuraSettings(LightingMode::Fragment));
    const CoveredPsnr fragment = coveredPsnr(perPixel.image, reference, kLegacyClear);
    std::cout << "[gl lighting vs OSMesa] scene " << GetParam() << ": gl mode PSNR " << cmp.psnr << " dB, fragment mode "
              << fragment.psnr << " dB over " << cmp.pixels << " covered pixels\n";
    const std::string base = outputDir() + "/gl_lighting_osmesa_scene_" + std::filesystem::path(GetParam()).stem().string();
    writePng(base + "_obscura.png", obscura.image);
    writePng(base + "_fragment.png", perPixel.image);
    writePng(base + "_gl.png", reference);
    writePng(base + "_diff.png", diffImage(obscura.image, reference));
    EXPECT_GT(nonBackgroundShare(reference), 0.1) << "the GL render should show the scene";
    EXPECT_GE(cmp.psnr, kPsnrBound) << "images in " << base << "_*.png";
    EXPECT_LT(fragment.psnr, kPsnrBound) << "per-pixel lighting should not pass for GL's";
}

INSTANTIATE_TEST_SUITE_P(Scenes, GlLightingSceneMatchesFixedFunctionGl,
                         ::testing::Values("effect_gouraud_lighting.gltf", "gltf_plain.gltf", "texgen_eye_linear_world.gltf",
                                           "texgen_projective.gltf", "texgen_texture_environment.gltf"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string n = std::filesystem::path(info.param).stem().string();
                             for (char& ch : n)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return n;
                         });

} // namespace
} // namespace obscura::test
