// The contract's points against Mesa's OpenGL fixed function (OSMesa, tools/gl_reference):
// cube lookups in "world" and "eye" space (OBSCURA_texgen.cubeSpace) with both cube sources
// and the default cube sampler (LINEAR) under a rotated camera; the stripes and the Phong map
// in scenes whose OBSCURA_environment has no source, GL given the maps computed on the CPU
// (tools/cpu_reference/map_reference, double precision from the contract's formulas); legacy renders
// of a plain glTF scene showing GL's default clear colour where nothing is drawn. Each
// comparison has a negative control that must fail: GL given the other space, another map,
// or the old grey background.
#include <array>
#include <cmath>
#include <functional>
#include <iostream>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "contract/contract_scenes.h"
#include "gl_reference.h"
#include "render/camera.h"
#include "map_reference.h"
#include "scene/procedural.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

constexpr uint32_t kSize = 256;
// The bounds of the texgen differential test (tests/texgen/texgen_osmesa_test.cpp): both
// renderers rasterise and filter with Mesa's code, so the same lookups agree to +-1 but for
// a few edge pixels.
CompareTolerance glTolerance() {
    CompareTolerance t;
    t.meanTolerance = 0.1;
    t.outlierShare = 0.001;
    return t;
}
constexpr double kPsnrBound = 40.0;

const glm::dmat3 kRotated = cameraRotation(35.0, -20.0, 25.0);

scene::Primitive spherePrimitive(float radius, int slices, int stacks, int material) {
    scene::Primitive p;
    p.material = material;
    for (int j = 0; j <= stacks; ++j)
        for (int i = 0; i <= slices; ++i) {
            const float theta = float(M_PI) * float(j) / float(stacks), phi = 2.0f * float(M_PI) * float(i) / float(slices);
            const glm::vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            scene::Vertex v;
            v.position = n * radius;
            v.normal = n;
            v.uv0 = {float(i) / float(slices), float(j) / float(stacks)};
            p.vertices.push_back(v);
        }
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            const uint32_t a = uint32_t(j * (slices + 1) + i), b = a + 1, c = a + uint32_t(slices + 1), d = c + 1;
            p.indices.insert(p.indices.end(), {a, c, b, b, c, d});
        }
    p.boundsMin = glm::vec3(-radius);
    p.boundsMax = glm::vec3(radius);
    return p;
}

// A scene file with material 0 carrying `texgen`, the camera rotated by `camera` at the
// origin and a unit sphere 3 units ahead of it (the box's mesh replaced after loading).
scene::Scene sphereScene(ContractScene& s, const nlohmann::json& texgen) {
    s.doc["materials"][0] = {{"name", "effect"}, {"extensions", {{"OBSCURA_texgen", texgen}}}};
    s.doc["materials"][0]["extensions"]["KHR_materials_unlit"] = nlohmann::json::object();
    s.doc["extensionsUsed"].push_back("OBSCURA_texgen");
    s.doc["extensionsUsed"].push_back("KHR_materials_unlit");
    scene::Scene scene = scene::loadScene(s.write());
    scene.meshes[0].primitives[0] = spherePrimitive(1.0f, 96, 64, 0);
    return scene;
}

gl_reference::Options glOptions(const scene::Scene& s, uint32_t width = kSize, uint32_t height = kSize) {
    gl_reference::Options o;
    o.width = width;
    o.height = height;
    o.view = cameraView(s, -1, float(width) / float(height));
    return o;
}

class ContractAgainstGl : public GpuTest {
protected:
    Rgba8Image renderLegacy(const scene::Scene& s, uint32_t width = kSize, uint32_t height = kSize,
                            std::optional<scene::Background> background = {}) {
        RenderSettings settings;
        settings.width = width;
        settings.height = height;
        settings.color = ColorMode::Legacy;
        settings.background = background;
        return render(s, settings).image;
    }
    // Compares, writes both images and the difference, and prints the figures.
    CompareResult compareWithGl(const Rgba8Image& obscura, const Rgba8Image& gl, const std::string& name) {
        const CompareResult c = compareImages(obscura, gl, glTolerance());
        std::cout << "[contract vs OSMesa] " << name << ": " << c.describe() << "\n";
        const std::string base = outputDir() + "/contract_osmesa_" + name;
        writePng(base + "_obscura.png", obscura);
        writePng(base + "_gl.png", gl);
        writePng(base + "_diff.png", diffImage(obscura, gl));
        return c;
    }
};

// Six smooth faces with a coarse checker, each its own hue, so a lookup on the wrong face or
// at the wrong place shows.
Rgba8Image cubeFace(int face) {
    Rgba8Image img;
    img.width = img.height = 32;
    img.pixels.resize(32 * 32 * 4);
    const std::array<glm::vec3, 6> hue{glm::vec3(0.9f, 0.2f, 0.2f), {0.2f, 0.8f, 0.8f}, {0.2f, 0.9f, 0.2f},
                                       {0.8f, 0.2f, 0.8f},          {0.2f, 0.3f, 0.9f}, {0.9f, 0.8f, 0.2f}};
    for (uint32_t y = 0; y < 32; ++y)
        for (uint32_t x = 0; x < 32; ++x) {
            const bool dark = ((x / 8) + (y / 8)) % 2 == 1;
            const float ramp = 0.55f + 0.45f * float(x + y) / 62.0f;
            for (int c = 0; c < 3; ++c)
                img.pixels[(y * 32 + x) * 4 + uint32_t(c)] =
                    uint8_t(std::lround(255 * hue[size_t(face)][c] * ramp * (dark ? 0.45f : 1.0f)));
            img.pixels[(y * 32 + x) * 4 + 3] = 255;
        }
    return img;
}

scene::Image floatImage(uint32_t width, uint32_t height, const std::function<glm::dvec3(uint32_t, uint32_t)>& texel) {
    return scene::rgba32fImage(width, height, [&](uint32_t x, uint32_t y) { return glm::vec4(glm::vec3(texel(x, y)), 1.0f); });
}

const scene::Sampler kTrilinearClamp{9729, 9987, 33071, 33071}; // how Obscura samples its generated maps

enum class CubeSource { SixFaces, GeneratedCubeMap };

struct CubeScene {
    scene::Scene scene;
    gl_reference::Options gl;
};

CubeScene cubeScene(CubeSource source, const std::string& space) {
    ContractScene s(std::string("cube_") + (source == CubeSource::SixFaces ? "faces_" : "generated_") + space, kRotated, 0.8, 1.0,
                    kRotated * glm::dvec3(0, 0, -3));
    nlohmann::json texgen = {{"s", {{"mode", "REFLECTION_MAP"}}},
                             {"t", {{"mode", "REFLECTION_MAP"}}},
                             {"r", {{"mode", "REFLECTION_MAP"}}},
                             {"combine", "REPLACE"}};
    if (space != "default") texgen["cubeSpace"] = space;
    // A texture matrix of the program's own (a turn about y) on top of the space's rotation.
    const glm::dmat3 turn = cameraRotation(40.0, 0.0, 0.0);
    nlohmann::json matrix = nlohmann::json::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) matrix.push_back(c < 3 && r < 3 ? turn[c][r] : double(c == r));
    texgen["textureMatrix"] = matrix;
    if (source == CubeSource::SixFaces) {
        nlohmann::json faces = nlohmann::json::array();
        for (int f = 0; f < 6; ++f) faces.push_back(s.image("face" + std::to_string(f) + ".png", cubeFace(f)));
        texgen["cubeTexture"] = {{"faces", faces}}; // no sampler: the contract's LINEAR default
    } else {
        s.environment({{"source", {{"procedural", "sky"}}}, {"cubeMap", {{"size", 64}}}, {"format", "rgba32f"}});
        texgen["generated"] = "cubeMap";
    }
    CubeScene out{sphereScene(s, texgen), {}};
    out.gl = glOptions(out.scene);
    if (source == CubeSource::GeneratedCubeMap) { // the six faces from the sky formula, on the CPU
        gl_reference::MapImages faces;
        const glm::dvec3 sun = glm::normalize(glm::dvec3(0.4, 0.6, -0.7));
        for (int f = 0; f < 6; ++f)
            faces.images.push_back(floatImage(
                64, 64, [&](uint32_t i, uint32_t j) { return reference::cubeMapTexel(f, int(i), int(j), 64, 1, sun); }));
        faces.sampler = kTrilinearClamp;
        out.gl.generatedMaps[scene::GeneratedMap::CubeMap] = faces;
    }
    return out;
}

TEST_F(ContractAgainstGl, CubeLookupsInWorldAndEyeSpace) {
    for (CubeSource source : {CubeSource::SixFaces, CubeSource::GeneratedCubeMap})
        for (const std::string space : {"default", "world", "eye"}) {
            const std::string name = std::string(source == CubeSource::SixFaces ? "six_faces_" : "generated_cube_map_") + space;
            SCOPED_TRACE(name);
            CubeScene c = cubeScene(source, space);
            const auto& tg = *c.scene.materials[0].texgen;
            EXPECT_EQ(tg.cubeSpace, space == "eye" ? scene::CubeSpace::Eye : scene::CubeSpace::World);
            const Rgba8Image obscura = renderLegacy(c.scene);
            // GL as a program sets it: for "world" the texture matrix times the inverse view
            // rotation (tools/gl_reference), for "eye" the texture matrix alone.
            const CompareResult cmp = compareWithGl(obscura, gl_reference::renderWithGl(c.scene, c.gl), name);
            EXPECT_GT(nonBackgroundShare(obscura), 0.2) << "the sphere should fill much of the view";
            EXPECT_TRUE(cmp.passed) << cmp.describe();
            EXPECT_GE(cmp.psnr, kPsnrBound) << cmp.describe();

            // Negative control: GL given the other space must not match.
            scene::Scene other = c.scene;
            other.materials[0].texgen->cubeSpace =
                tg.cubeSpace == scene::CubeSpace::Eye ? scene::CubeSpace::World : scene::CubeSpace::Eye;
            const CompareResult wrong = compareWithGl(obscura, gl_reference::renderWithGl(other, c.gl), name + "_other_space");
            EXPECT_FALSE(wrong.passed) << wrong.describe();
            EXPECT_LT(wrong.psnr, kPsnrBound) << wrong.describe();
        }
}

TEST_F(ContractAgainstGl, CubeTextureWithoutSamplerIsLinearNotTrilinear) {
    CubeScene c = cubeScene(CubeSource::SixFaces, "eye");
    // Far away and small, so that the lookups minify and a mipmap level would be sampled.
    c.scene.instances[0].world = glm::mat4(glm::translate(glm::dmat4(1.0), kRotated * glm::dvec3(0, 0, -14)));
    c.gl = glOptions(c.scene);
    const Rgba8Image obscura = renderLegacy(c.scene);
    const CompareResult linear = compareWithGl(obscura, gl_reference::renderWithGl(c.scene, c.gl), "cube_sampler_linear");
    EXPECT_TRUE(linear.passed) << linear.describe();
    EXPECT_GE(linear.psnr, kPsnrBound) << linear.describe();
    // Negative control: GL with a trilinear sampler (mipmaps generated) for the same faces.
    scene::Scene trilinear = c.scene;
    trilinear.samplers.push_back({9729, 9987, 33071, 33071});
    trilinear.materials[0].texgen->source.cubeSampler = int(trilinear.samplers.size() - 1);
    const CompareResult wrong = compareWithGl(obscura, gl_reference::renderWithGl(trilinear, c.gl), "cube_sampler_trilinear");
    EXPECT_FALSE(wrong.passed) << wrong.describe();
    EXPECT_LT(wrong.psnr, linear.psnr - 6.0)
        << "trilinear should be visibly further from Obscura's default: " << wrong.describe();
}

TEST_F(ContractAgainstGl, StripesWithoutAnEnvironmentSource) {
    ContractScene s("stripes_only", kRotated, 0.8, 1.0, kRotated * glm::dvec3(0, 0, -3));
    s.environment({{"stripes", {{"size", 64}, {"width", 0.3}}}}); // no source: none needed
    const nlohmann::json texgen = {
        {"s", {{"mode", "OBJECT_LINEAR"}, {"plane", {1.5, 0.8, 0.0, 0.25}}}}, {"generated", "stripes"}, {"combine", "REPLACE"}};
    const scene::Scene scene = sphereScene(s, texgen);
    ASSERT_FALSE(scene.environment->hasSource);
    const Rgba8Image obscura = renderLegacy(scene);
    auto stripes = [](double width) {
        gl_reference::MapImages m;
        scene::Image img;
        img.width = 64;
        img.height = 1;
        for (int i = 0; i < 64; ++i) {
            const uint8_t v = uint8_t(std::lround(255 * reference::contourStripeTexel(i, 64, 1, width)));
            img.rgba8.insert(img.rgba8.end(), {v, v, v, 255});
        }
        m.images.push_back(img);
        m.sampler = {9729, 9987, 10497, 33071}; // repeat in s, trilinear (docs/scene-format.md)
        return m;
    };
    gl_reference::Options o = glOptions(scene);
    o.generatedMaps[scene::GeneratedMap::ContourStripes] = stripes(0.3);
    const CompareResult cmp = compareWithGl(obscura, gl_reference::renderWithGl(scene, o), "stripes_only");
    EXPECT_GT(nonBackgroundShare(obscura), 0.2);
    EXPECT_TRUE(cmp.passed) << cmp.describe();
    EXPECT_GE(cmp.psnr, kPsnrBound) << cmp.describe();
    o.generatedMaps[scene::GeneratedMap::ContourStripes] = stripes(0.5); // negative control: another width
    const CompareResult wrong = compareWithGl(obscura, gl_reference::renderWithGl(scene, o), "stripes_only_wrong_width");
    EXPECT_LT(wrong.psnr, kPsnrBound) << wrong.describe();
}

TEST_F(ContractAgainstGl, PhongMapWithoutAnEnvironmentSource) {
    ContractScene s("phong_map_only", kRotated, 0.8, 1.0, kRotated * glm::dvec3(0, 0, -3));
    s.environment({{"phongMap", {{"size", 128}, {"shininess", 12}, {"specular", {1.0, 0.9, 0.7}}}}, {"format", "rgba32f"}});
    // A directional light shining along (-0.3, -0.5, -1) in the world.
    const glm::dvec3 travel = glm::normalize(glm::dvec3(-0.3, -0.5, -1.0));
    const glm::dvec3 z = -travel, x = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), z)), y = glm::cross(z, x);
    s.doc["extensionsUsed"].push_back("KHR_lights_punctual");
    s.doc["extensions"]["KHR_lights_punctual"] = {{"lights", {{{"type", "directional"}}}}};
    s.doc["nodes"].push_back(
        {{"matrix", matrixJson(glm::dmat3(x, y, z), {0, 0, 0})}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    s.doc["scenes"][0]["nodes"].push_back(int(s.doc["nodes"].size() - 1));
    const nlohmann::json texgen = {
        {"s", {{"mode", "SPHERE_MAP"}}}, {"t", {{"mode", "SPHERE_MAP"}}}, {"generated", "phongMap"}, {"combine", "REPLACE"}};
    const scene::Scene scene = sphereScene(s, texgen);
    ASSERT_FALSE(scene.environment->hasSource);
    const Rgba8Image obscura = renderLegacy(scene);
    size_t highlight = 0; // black but for the highlight: the map's bright texels must show
    for (size_t p = 0; p < obscura.pixels.size(); p += 4) highlight += obscura.pixels[p] > 128;
    EXPECT_GT(highlight, size_t(kSize * kSize / 100));
    gl_reference::Options o = glOptions(scene);
    // L: the unit direction from the eye towards the light, in eye space.
    const glm::dvec3 towardsLight = glm::normalize(glm::dmat3(o.view.view) * -travel);
    auto phongMap = [](glm::dvec3 light) {
        gl_reference::MapImages m;
        m.images.push_back(floatImage(128, 128, [&](uint32_t i, uint32_t j) {
            return reference::phongMapTexel(int(i), int(j), 128, 1, light, {1.0, 0.9, 0.7}, 12.0);
        }));
        m.sampler = kTrilinearClamp;
        return m;
    };
    o.generatedMaps[scene::GeneratedMap::PhongMap] = phongMap(towardsLight);
    const CompareResult cmp = compareWithGl(obscura, gl_reference::renderWithGl(scene, o), "phong_map_only");
    EXPECT_TRUE(cmp.passed) << cmp.describe();
    EXPECT_GE(cmp.psnr, kPsnrBound) << cmp.describe();
    // Negative control: the highlight of a light mirrored left-right.
    o.generatedMaps[scene::GeneratedMap::PhongMap] = phongMap(towardsLight * glm::dvec3(-1, 1, 1));
    const CompareResult wrong = compareWithGl(obscura, gl_reference::renderWithGl(scene, o), "phong_map_only_mirrored_light");
    EXPECT_LT(wrong.psnr, kPsnrBound) << wrong.describe();
}

TEST_F(ContractAgainstGl, LegacyPlainGltfShowsGlsDefaultClearColour) {
    const scene::Scene scene = scene::loadScene(sourcePath("scenes/gltf_plain.gltf"));
    constexpr uint32_t w = 320, h = 240;
    gl_reference::Options o = glOptions(scene, w, h);
    o.clearColor = {0, 0, 0, 0}; // a GL program that never called glClearColor
    const Rgba8Image gl = gl_reference::renderWithGl(scene, o);
    o.clearColor = {1, 1, 1, 1};
    const Rgba8Image glWhite = gl_reference::renderWithGl(scene, o);
    // Where nothing is drawn GL shows its clear colour: the pixels that follow it. Pixels next to
    // geometry are left out (the two rasterisers may disagree about an edge pixel).
    std::vector<char> background(size_t(w) * h);
    for (size_t p = 0; p < background.size(); ++p)
        background[p] = gl.pixels[p * 4] != glWhite.pixels[p * 4] || gl.pixels[p * 4 + 1] != glWhite.pixels[p * 4 + 1] ||
                        gl.pixels[p * 4 + 2] != glWhite.pixels[p * 4 + 2];
    auto interior = [&](uint32_t x, uint32_t y) {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int64_t xx = int64_t(x) + dx, yy = int64_t(y) + dy;
                if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
                if (!background[size_t(yy) * w + size_t(xx)]) return false;
            }
        return true;
    };
    auto mismatches = [&](const Rgba8Image& obscura, size_t& compared) {
        size_t bad = 0;
        compared = 0;
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x) {
                if (!interior(x, y)) continue;
                compared++;
                const size_t p = (size_t(y) * w + x) * 4;
                bool same = obscura.pixels[p + 3] == 255; // the contract's alpha 1 (the PNG is opaque)
                for (int c = 0; c < 3; ++c) same = same && obscura.pixels[p + size_t(c)] == gl.pixels[p + size_t(c)];
                bad += !same;
            }
        return bad;
    };
    size_t compared = 0;
    EXPECT_EQ(mismatches(renderLegacy(scene, w, h), compared), 0u) << "background pixels differ from GL's default clear";
    EXPECT_GT(compared, size_t(w * h / 5)) << "the view should show much background";
    // Negative control: the grey that every render cleared to before.
    const size_t grey = mismatches(
        renderLegacy(scene, w, h, scene::Background{scene::Background::Kind::Color, {0.05f, 0.05f, 0.05f, 1}}), compared);
    EXPECT_EQ(grey, compared);
}

} // namespace
} // namespace obscura::test
