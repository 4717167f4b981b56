// Plain glTF files as glTF means them: the default mode of a file without OBSCURA_* extensions
// is pbr, a textured sample shows its texture in every lighting mode, and each material input
// (emissive strength, occlusion, the metallic-roughness texture's channels) does what the
// contract says (docs/scene-format.md, "Lighting of plain glTF materials").
#include <cmath>

#include <gtest/gtest.h>

#include "scene/geometry.h"
#include "scene/procedural.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

const char* kSamples[] = {"tests/data/pbr/box_textured_lit.gltf", "tests/data/pbr/metal_rough_spheres.gltf",
                          "tests/data/pbr/all_textures.gltf",     "tests/data/pbr/alpha_modes.gltf",
                          "tests/data/pbr/punctual_lights.gltf",  "scenes/gltf_plain.gltf"};

scene::Scene load(const std::string& relative) { return scene::loadScene(std::string(OBSCURA_SOURCE_DIR) + "/" + relative); }

TEST(PbrDefaults, PlainFilesAreLitInPbrAndObscuraScenesInFragment) {
    for (const char* path : kSamples) {
        const scene::Scene s = load(path);
        const RenderPlan plan = buildRenderPlan(s, {});
        EXPECT_EQ(plan.lighting, LightingMode::Pbr) << path;
        for (const char* map : {"iblSource", "specularEnvironment", "irradiance", "brdfTable"})
            EXPECT_TRUE(std::any_of(plan.maps.begin(), plan.maps.end(), [&](const PlannedMap& m) { return m.name() == map; }))
                << path << ": the plan builds no " << map;
        PlanOptions gl;
        gl.lighting = LightingMode::Gl;
        EXPECT_TRUE(buildRenderPlan(s, gl).maps.empty()) << path << ": gl mode builds no image-based light";
    }
    // The loader reads every material input of the all-textures sample.
    const scene::Scene all = load("tests/data/pbr/all_textures.gltf");
    ASSERT_EQ(all.materials.size(), 1u);
    EXPECT_FLOAT_EQ(all.materials[0].emissiveStrength, 2.0f); // KHR_materials_emissive_strength
    EXPECT_TRUE(all.materials[0].metallicRoughnessTexture && all.materials[0].occlusionTexture &&
                all.materials[0].emissiveTexture && all.materials[0].normalTexture);
    const scene::Scene showcase = load("scenes/showcase.gltf");
    const RenderPlan plan = buildRenderPlan(showcase, {});
    EXPECT_EQ(plan.lighting, LightingMode::Fragment);
    EXPECT_EQ(plan.findMap(scene::GeneratedMap::SpecularEnvironment), nullptr);
    PlanOptions pbr;
    pbr.lighting = LightingMode::Pbr; // an explicit mode wins
    EXPECT_EQ(buildRenderPlan(showcase, pbr).lighting, LightingMode::Pbr);
}

// Luminance with its local mean (a 5 x 5 box) taken away: the picture's structure, whatever
// lighting scales it by; 0 where the window touches the background (magenta in `mask`), so the
// silhouette, which every render shares, does not count.
std::vector<double> structureOf(const Rgba8Image& image, const Rgba8Image& mask) {
    const int w = int(image.width), h = int(image.height);
    auto background = [&](int x, int y) {
        const uint8_t* p = &mask.pixels[(size_t(y) * w + size_t(x)) * 4];
        return p[0] > 250 && p[1] < 5 && p[2] > 250;
    };
    std::vector<double> lum(size_t(w) * h), out(size_t(w) * h, 0.0);
    for (int i = 0; i < w * h; ++i)
        lum[size_t(i)] = 0.2126 * image.pixels[size_t(i) * 4] + 0.7152 * image.pixels[size_t(i) * 4 + 1] +
                         0.0722 * image.pixels[size_t(i) * 4 + 2];
    for (int y = 2; y < h - 2; ++y)
        for (int x = 2; x < w - 2; ++x) {
            double mean = 0;
            bool inside = true;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    mean += lum[size_t(y + dy) * w + size_t(x + dx)];
                    inside &= !background(x + dx, y + dy);
                }
            if (inside) out[size_t(y) * w + size_t(x)] = lum[size_t(y) * w + size_t(x)] - mean / 25;
        }
    return out;
}

// Correlation of the two structures inside the object: 1 for the same picture lit differently,
// about 0 for a picture that lost its texture.
double structureCorrelation(const Rgba8Image& a, const Rgba8Image& b) {
    const auto sa = structureOf(a, b), sb = structureOf(b, b);
    double ab = 0, aa = 0, bb = 0;
    for (size_t i = 0; i < sa.size(); ++i) ab += sa[i] * sb[i], aa += sa[i] * sa[i], bb += sb[i] * sb[i];
    return ab / std::sqrt(std::max(aa * bb, 1e-30));
}

// The texture's contrast inside the object: the structure's RMS over the mean luminance. A
// texture that reaches the picture only through a small term (the ambient, 0.1) under an untextured
// one has the right structure but little of it.
double textureContrast(const Rgba8Image& image, const Rgba8Image& mask) {
    const auto st = structureOf(image, mask);
    double sum = 0, lum = 0;
    int n = 0;
    for (size_t i = 0; i < st.size(); ++i) {
        if (st[i] == 0.0) continue;
        sum += st[i] * st[i];
        lum += 0.2126 * image.pixels[i * 4] + 0.7152 * image.pixels[i * 4 + 1] + 0.0722 * image.pixels[i * 4 + 2];
        ++n;
    }
    return n ? std::sqrt(sum / n) / std::max(lum / n, 1.0) : 0.0;
}

class PbrSamples : public GpuTest {};

// The first file a new user renders, and the same box as a dielectric: the texture must show in
// every mode (the structure of the lit picture is the unlit one's), and without the texture the
// check must fail (the control).
TEST_F(PbrSamples, TexturedSamplesShowTheirTextureInEveryMode) {
    scene::Scene dielectric = load("tests/data/pbr/box_textured_lit.gltf");
    dielectric.materials[0].metallic = 0.0f;
    dielectric.materials[0].roughness = 0.5f;
    const std::pair<const char*, scene::Scene> files[] = {{"box_textured_lit.gltf", load("tests/data/pbr/box_textured_lit.gltf")},
                                                          {"box_textured_lit.gltf as a dielectric", dielectric}};
    for (const auto& [name, file] : files) {
        scene::Scene unlit = file;
        for (auto& m : unlit.materials) m.unlit = true;
        RenderSettings settings;
        settings.width = settings.height = 160;
        settings.background = scene::Background{scene::Background::Kind::Color, {1, 0, 1, 1}};
        const Rgba8Image reference = render(unlit, settings).image;
        scene::Scene untextured = file;
        for (auto& m : untextured.materials) m.baseColorTexture = {};
        for (LightingMode mode : {LightingMode::Pbr, LightingMode::Fragment, LightingMode::Gl}) {
            settings.lighting = mode;
            const Rgba8Image image = render(file, settings).image;
            const double lit = structureCorrelation(image, reference);
            const double lost = structureCorrelation(render(untextured, settings).image, reference);
            const double contrast = textureContrast(image, reference) / textureContrast(reference, reference);
            std::printf("%s, %s: structure correlation with the unlit texture %.3f (without the texture %.3f), "
                        "relative contrast %.3f\n",
                        name, toString(mode), lit, lost, contrast);
            EXPECT_GT(lit, 0.6) << name << " in " << toString(mode) << " mode does not show its texture";
            EXPECT_GT(contrast, 0.5) << name << " in " << toString(mode) << " mode shows its texture faintly";
            EXPECT_LT(lost, 0.3) << "control: " << name << " without its texture should not pass";
        }
    }
}

// Every sample renders in its default mode with something on it (not one flat colour).
TEST_F(PbrSamples, EverySampleRendersInItsDefaultMode) {
    for (const char* path : kSamples) {
        const scene::Scene s = load(path);
        RenderSettings settings;
        settings.width = settings.height = 96;
        settings.lighting = defaultLightingMode(s);
        const Rgba8Image image = render(s, settings).image;
        int lo = 255, hi = 0;
        for (size_t i = 0; i < image.pixels.size(); i += 4) {
            const int v = (image.pixels[i] + image.pixels[i + 1] + image.pixels[i + 2]) / 3;
            lo = std::min(lo, v), hi = std::max(hi, v);
        }
        EXPECT_GT(hi - lo, 40) << path << ": a flat image";
    }
}

// One quad facing the camera, lit by nothing but a uniform environment of the given radiance.
scene::Scene quadScene(const scene::Material& m, glm::vec3 environment, bool light = false) {
    scene::Scene s;
    s.source = "in-memory pbr quad";
    s.materials.push_back(m);
    scene::Primitive quad = scene::gridQuad({-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 4);
    quad.material = 0;
    s.meshes.push_back({"quad", {quad}});
    s.instances.push_back({0, 0, glm::mat4(1)});
    s.cameras.push_back(scene::cameraLookingAt({0, 0, 2.5f}, {0, 0, 0}, 0.7f, 0.5f, 20.0f));
    s.boundsMin = glm::vec3(-1);
    s.boundsMax = glm::vec3(1);
    scene::EnvironmentExtension env;
    env.sourceKind = scene::EnvironmentSourceKind::Uniform;
    env.uniformRadiance = environment;
    s.environment = env;
    if (light) {
        scene::Light l;
        l.direction = glm::normalize(glm::vec3(0.2f, -0.3f, -1.0f));
        l.intensity = 1.5f;
        s.lights.push_back(l);
    }
    return s;
}

int addTexture(scene::Scene& s, glm::u8vec4 texel) {
    s.images.push_back(scene::rgba8Image(8, 8, [texel](uint32_t, uint32_t) { return texel; }));
    s.textures.push_back({int(s.images.size()) - 1, -1});
    return int(s.textures.size()) - 1;
}

glm::vec4 centre(const Rendered& r) {
    const size_t i = (size_t(r.floatImage.height / 2) * r.floatImage.width + r.floatImage.width / 2) * 4;
    return {r.floatImage.pixels[i], r.floatImage.pixels[i + 1], r.floatImage.pixels[i + 2], r.floatImage.pixels[i + 3]};
}

RenderSettings floatSettings(LightingMode mode) {
    RenderSettings settings;
    settings.width = settings.height = 32;
    settings.floatTarget = true;
    settings.lighting = mode;
    return settings;
}

// KHR_materials_emissive_strength multiplies the emissive factor and the emissive texel (sRGB).
// A black metal reflects nothing (F0 = 0, c_diff = 0), so the pixel is the emission alone.
TEST_F(PbrSamples, EmissiveStrengthAndTextureScaleTheEmission) {
    scene::Material m;
    m.baseColorFactor = glm::vec4(0, 0, 0, 1);
    m.metallic = 1;
    m.emissiveFactor = {0.2f, 0.3f, 0.4f};
    m.emissiveStrength = 2.5f;
    for (LightingMode mode : {LightingMode::Pbr, LightingMode::Fragment}) {
        scene::Scene s = quadScene(m, glm::vec3(0.0f));
        const glm::vec4 plain = centre(render(s, floatSettings(mode)));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(plain[c], m.emissiveFactor[c] * 2.5f, 1e-3) << toString(mode);
        // A texel of 0.5 in sRGB is 0.214 linear.
        s.materials[0].emissiveTexture.texture = addTexture(s, {128, 128, 128, 255});
        const glm::vec4 textured = centre(render(s, floatSettings(mode)));
        const double linear = std::pow((128 / 255.0 + 0.055) / 1.055, 2.4);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(textured[c], m.emissiveFactor[c] * 2.5f * linear, 2e-3) << toString(mode);
    }
}

// In pbr the occlusion texel scales the image-based light only: 1 + strength (R - 1).
TEST_F(PbrSamples, OcclusionScalesTheImageBasedLightAndNotThePunctualLights) {
    scene::Material m;
    m.baseColorFactor = glm::vec4(0.8f, 0.6f, 0.4f, 1);
    m.metallic = 0;
    m.roughness = 0.6f;
    scene::Scene s = quadScene(m, glm::vec3(1.0f));
    const glm::vec4 open = centre(render(s, floatSettings(LightingMode::Pbr)));
    s.materials[0].occlusionTexture.texture = addTexture(s, {51, 0, 0, 255}); // R = 0.2 (linear)
    s.materials[0].occlusionStrength = 0.5f;                                  // 1 + 0.5 (0.2 - 1) = 0.6
    const glm::vec4 occluded = centre(render(s, floatSettings(LightingMode::Pbr)));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(occluded[c], open[c] * 0.6f, 2e-3 + 0.01f * open[c]);
    // No environment (radiance 0), a sun: the occlusion texture changes nothing.
    scene::Scene lit = quadScene(m, glm::vec3(0.0f), true);
    const glm::vec4 sunOnly = centre(render(lit, floatSettings(LightingMode::Pbr)));
    lit.materials[0].occlusionTexture.texture = addTexture(lit, {51, 0, 0, 255});
    const glm::vec4 sunOccluded = centre(render(lit, floatSettings(LightingMode::Pbr)));
    EXPECT_GT(sunOnly.r, 0.05f);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sunOccluded[c], sunOnly[c], 1e-4);
}

// The metallic-roughness texture: B is metal, G is rough, each times its factor (linear texels).
TEST_F(PbrSamples, MetallicRoughnessTextureReadsBlueAsMetalAndGreenAsRough) {
    for (LightingMode mode : {LightingMode::Pbr, LightingMode::Fragment}) {
        scene::Material factors;
        factors.baseColorFactor = glm::vec4(0.9f, 0.5f, 0.2f, 1);
        factors.metallic = 0.8f * (200 / 255.0f);
        factors.roughness = 0.9f * (64 / 255.0f);
        const glm::vec4 expected = centre(render(quadScene(factors, glm::vec3(0.7f), true), floatSettings(mode)));
        scene::Material textured = factors;
        textured.metallic = 0.8f;
        textured.roughness = 0.9f;
        scene::Scene s = quadScene(textured, glm::vec3(0.7f), true);
        s.materials[0].metallicRoughnessTexture.texture = addTexture(s, {10, 64, 200, 255}); // R is not read
        const glm::vec4 got = centre(render(s, floatSettings(mode)));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 2e-3) << toString(mode);
        // Control: the channels swapped (metal 64, rough 200) draw another colour.
        scene::Scene swapped = quadScene(textured, glm::vec3(0.7f), true);
        swapped.materials[0].metallicRoughnessTexture.texture = addTexture(swapped, {10, 200, 64, 255});
        EXPECT_GT(glm::length(glm::vec3(centre(render(swapped, floatSettings(mode)))) - glm::vec3(expected)), 0.02f)
            << toString(mode);
    }
}

// A normal texture's +Y is "up" in the image (glTF: towards decreasing v). A quad whose v runs
// down the world's y, its texels tilted towards +Y, lit from +y: computed tangents must draw what
// glTF's own TANGENT gives (w chosen so cross(N, T) w is +y), brighter than the flat normal; the
// opposite tilt darker.
TEST_F(PbrSamples, ComputedTangentsFollowGltfsNormalTextureConvention) {
    // u along +x, v along -y: the front (edgeU x edgeV) faces -z, the camera looks from -z.
    scene::Primitive quad = scene::gridQuad({-1, 1, 0}, {2, 0, 0}, {0, -2, 0}, 2);
    auto sceneWith = [&](glm::u8vec4 texel, bool gltfTangents) {
        scene::Scene s;
        s.source = "in-memory normal texture quad";
        scene::Material m;
        m.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1);
        m.metallic = 0;
        m.roughness = 1;
        s.images.push_back(scene::rgba8Image(8, 8, [texel](uint32_t, uint32_t) { return texel; }));
        s.textures.push_back({0, -1});
        m.normalTexture.texture = 0;
        s.materials.push_back(m);
        scene::Primitive p = quad;
        p.material = 0;
        p.hasTangents = gltfTangents;
        for (auto& v : p.vertices) v.tangent = glm::vec4(1, 0, 0, -1); // glTF: cross((0,0,-1), x) (-1) = +y
        if (!gltfTangents) scene::computeTangents(p);
        s.meshes.push_back({"quad", {p}});
        s.instances.push_back({0, 0, glm::mat4(1)});
        s.cameras.push_back(scene::cameraLookingAt({0, 0, -2.5f}, {0, 0, 0}, 0.7f, 0.5f, 20.0f));
        s.boundsMin = glm::vec3(-1);
        s.boundsMax = glm::vec3(1);
        scene::Light l;
        l.direction = glm::normalize(glm::vec3(0, -1, 1)); // travels down and away: comes from +y, -z
        s.lights.push_back(l);
        return s;
    };
    const glm::u8vec4 flat{128, 128, 255, 255}, up{128, 210, 200, 255}, down{128, 46, 200, 255};
    for (LightingMode mode : {LightingMode::Fragment, LightingMode::Pbr}) {
        const float lit = centre(render(sceneWith(up, false), floatSettings(mode))).g;
        const float given = centre(render(sceneWith(up, true), floatSettings(mode))).g;
        const float level = centre(render(sceneWith(flat, false), floatSettings(mode))).g;
        const float away = centre(render(sceneWith(down, false), floatSettings(mode))).g;
        EXPECT_NEAR(lit, given, 1e-4f) << toString(mode) << ": computed tangents differ from glTF's TANGENT";
        EXPECT_GT(lit, level * 1.1f) << toString(mode) << ": a normal tilted to +Y should face the light from +y";
        EXPECT_LT(away, level * 0.9f) << toString(mode);
    }
}

} // namespace
} // namespace obscura::test
