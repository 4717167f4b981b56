// The compute-built maps against their double-precision CPU references
// (tools/cpu_reference/map_reference.h), plus the singular rim and cube seams.
#include <cmath>
#include <tuple>

#include <gtest/gtest.h>

#include "render/maps/map_passes.h"
#include "map_reference.h"
#include "support/box_filter.h"
#include "support/direction_cube.h"
#include "support/test_gpu.h"

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

namespace obscura::test {
namespace {

scene::Scene environmentScene(const std::string& extensionJson, const std::string& generated, bool cube) {
    // A tiny sphere sampling the map, so the plan builds it.
    scene::Scene s;
    s.source = "in-memory map scene";
    scene::Mesh mesh;
    scene::Primitive p;
    p.vertices = {{{-1, -1, 0}, {0, 0, 1}}, {{1, -1, 0}, {0, 0, 1}}, {{0, 1, 0}, {0, 0, 1}}};
    p.indices = {0, 1, 2};
    p.material = 0;
    p.boundsMin = {-1, -1, 0};
    p.boundsMax = {1, 1, 0};
    mesh.primitives.push_back(p);
    s.meshes.push_back(mesh);
    s.instances.push_back({0, 0, glm::mat4(1)});
    s.boundsMin = {-1, -1, 0};
    s.boundsMax = {1, 1, 0};
    scene::Material m;
    scene::TexgenExtension tg;
    const scene::TexgenMode mode = cube ? scene::TexgenMode::ReflectionMap : scene::TexgenMode::SphereMap;
    tg.coords[0].mode = tg.coords[1].mode = mode;
    if (cube) tg.coords[2].mode = mode;
    tg.source.kind = scene::TextureSourceKind::Generated;
    tg.source.generated = *scene::generatedMapFromString(generated);
    m.texgen = tg;
    s.materials.push_back(m);
    s.environment = scene::parseEnvironment(nlohmann::json::parse(extensionJson), "test");
    return s;
}

class MapTest : public GpuTest {
protected:
    // The scene's maps built by its first frame (a 32 x 32 target).
    SceneFrame build(const scene::Scene& s, const PlanOptions& options = {}) { return firstFrame(s, 32, options); }
};

const glm::dvec3 kSun = glm::normalize(glm::dvec3(0.4, 0.6, -0.7));

TEST_F(MapTest, SphereMapMatchesCpuReferenceEverywhereIncludingTheRim) {
    SceneFrame b = build(
        environmentScene(R"({"source": {"procedural": "sky"}, "sphereMap": {"size": 64}, "samples": 2, "format": "rgba32f"})",
                         "sphereMap", false));
    const Image& map = b.resources.maps()->image(scene::GeneratedMap::SphereMap);
    const auto texels = b.resources.maps()->readTexels(map, 0);
    const glm::dmat3 eyeToWorld = glm::transpose(glm::dmat3(b.renderer.view().view));
    double worst = 0;
    int sunTexels = 0;
    for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) {
            const glm::dvec3 expected = reference::sphereMapTexel(i, j, 64, 2, eyeToWorld, kSun);
            for (int c = 0; c < 3; ++c) {
                const double got = texels[(size_t(j) * 64 + i) * 4 + c];
                ASSERT_TRUE(std::isfinite(got));
                // The sun disc's hard edge flips single supersamples; allow those texels 1/4 of the sun's value.
                const double tolerance = expected[c] > 1.0 || got > 1.0 ? 10.0 / 4 + 1e-3 : 2e-4;
                worst = std::max(worst, std::fabs(got - expected[c]) > tolerance ? 1.0 : std::fabs(got - expected[c]));
            }
            sunTexels += expected.r > 1.0;
        }
    EXPECT_LT(worst, 2e-4) << "largest absolute error outside the sun disc (RGBA32F)";
    // Outside the disc every texel takes the rim's colour, r = (0,0,-1): no dark ring.
    const glm::dvec3 rim = reference::skyColor(glm::normalize(eyeToWorld * glm::dvec3(0, 0, -1)), kSun);
    EXPECT_NEAR(texels[0], rim.r, 1e-4);
    EXPECT_NEAR(texels[(63 * 64 + 63) * 4 + 1], rim.g, 1e-4);
}

TEST_F(MapTest, CubeMapMatchesCpuReferenceAndIsSeamlessAcrossFaceEdges) {
    SceneFrame b = build(
        environmentScene(R"({"source": {"procedural": "sky"}, "cubeMap": {"size": 32}, "format": "rgba32f"})", "cubeMap", true));
    const Image& map = b.resources.maps()->image(scene::GeneratedMap::CubeMap);
    std::vector<std::vector<float>> faces;
    for (uint32_t f = 0; f < 6; ++f) faces.push_back(b.resources.maps()->readTexels(map, f));
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < 32; ++j)
            for (int i = 0; i < 32; ++i) {
                const glm::dvec3 expected = reference::cubeMapTexel(f, i, j, 32, 1, kSun);
                if (expected.r > 1.0) continue; // the sun disc: exact membership is a coin toss at its edge
                for (int c = 0; c < 3; ++c)
                    ASSERT_NEAR(faces[f][(size_t(j) * 32 + i) * 4 + c], expected[c], 2e-5)
                        << "face " << f << " texel " << i << "," << j;
            }
    // Seam: the last column of +Z (face 4) and the first column of +X (face 0) look at directions
    // one texel apart across the shared edge; away from the sun their colours differ only by the
    // sky's gradient over one texel.
    double worstSeam = 0;
    for (int j = 0; j < 32; ++j)
        for (int c = 0; c < 3; ++c)
            worstSeam = std::max(
                worstSeam, double(std::fabs(faces[4][(size_t(j) * 32 + 31) * 4 + c] - faces[0][(size_t(j) * 32 + 0) * 4 + c])));
    EXPECT_LT(worstSeam, 0.05);
    // Corners are finite and continuous too: the three texels meeting at (+1,+1,+1).
    const float a = faces[0][(0 * 32 + 0) * 4], bb = faces[2][(31 * 32 + 31) * 4], c = faces[4][(0 * 32 + 31) * 4];
    EXPECT_TRUE(std::isfinite(a) && std::isfinite(bb) && std::isfinite(c));
    EXPECT_LT(std::max({std::fabs(a - bb), std::fabs(bb - c), std::fabs(a - c)}), 0.05f);
}

TEST_F(MapTest, PhongMapAndStripesMatchCpuReference) {
    scene::Scene s = environmentScene(
        R"({"source": {"procedural": "sky"}, "phongMap": {"size": 32, "shininess": 20, "specular": [1, 0.5, 0.25]}, "stripes": {"size": 64, "width": 0.3}, "samples": 3, "format": "rgba32f"})",
        "phongMap", false);
    scene::Material stripes = s.materials[0];
    stripes.texgen->source.generated = scene::GeneratedMap::ContourStripes;
    s.materials.push_back(stripes);
    s.meshes[0].primitives.push_back(s.meshes[0].primitives[0]);
    s.meshes[0].primitives[1].material = 1;
    s.meshes[0].primitives[0].material = 0;
    SceneFrame b = build(s);
    const auto phong = b.resources.maps()->readTexels(b.resources.maps()->image(scene::GeneratedMap::PhongMap), 0);
    const glm::dvec3 L(0, 0, 1); // no light in the scene: the headlight
    for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 32; ++i) {
            const glm::dvec3 e = reference::phongMapTexel(i, j, 32, 3, L, {1, 0.5, 0.25}, 20);
            for (int c = 0; c < 3; ++c) ASSERT_NEAR(phong[(size_t(j) * 32 + i) * 4 + c], e[c], 1e-5);
        }
    const auto stripeTexels = b.resources.maps()->readTexels(b.resources.maps()->image(scene::GeneratedMap::ContourStripes), 0);
    for (int i = 0; i < 64; ++i)
        ASSERT_NEAR(stripeTexels[size_t(i) * 4], reference::contourStripeTexel(i, 64, 3, 0.3), 1.0 / 255 + 1e-6);
}

// The same sky as an equirectangular float image and as six cube faces: the sphere map built
// from either source matches the one from the analytic sky, within the images' sampling error.
TEST_F(MapTest, EquirectAndCubeFaceSourcesGiveTheSkysSphereMap) {
    const glm::dvec3 sun = kSun;
    scene::Scene base = environmentScene(R"({"source": {"procedural": "sky"}, "sphereMap": {"size": 32}, "format": "rgba32f"})",
                                         "sphereMap", false);
    // Equirect 512 x 256: u = 1/2 + atan2(x, -z) / 2pi, v = acos(y) / pi (docs/scene-format.md).
    scene::Image equirect;
    equirect.width = 512;
    equirect.height = 256;
    for (uint32_t y = 0; y < equirect.height; ++y)
        for (uint32_t x = 0; x < equirect.width; ++x) {
            const double phi = ((x + 0.5) / equirect.width - 0.5) * 2 * M_PI, theta = (y + 0.5) / equirect.height * M_PI;
            const glm::dvec3 d(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
            glm::dvec3 c = reference::skyColor(d, glm::dvec3(0.0)); // a zero sun direction: no sun disc, smooth sky only
            equirect.rgba32f.insert(equirect.rgba32f.end(), {float(c.r), float(c.g), float(c.b), 1.0f});
        }
    scene::Scene fromEquirect = base;
    fromEquirect.images.push_back(equirect);
    fromEquirect.environment->sourceKind = scene::EnvironmentSourceKind::Equirect;
    fromEquirect.environment->equirectImage = 0;
    // Six 8-bit faces (legacy colour, so no sRGB decode) of the same smooth sky.
    scene::Scene fromFaces = base;
    for (int f = 0; f < 6; ++f) {
        scene::Image face;
        face.width = face.height = 64;
        for (int j = 0; j < 64; ++j)
            for (int i = 0; i < 64; ++i) {
                const glm::dvec3 d =
                    glm::normalize(reference::cubeDirection(f, glm::dvec2((i + 0.5) / 32 - 1, (j + 0.5) / 32 - 1)));
                const glm::dvec3 c = reference::skyColor(d, glm::dvec3(0.0));
                for (int k = 0; k < 3; ++k) face.rgba8.push_back(uint8_t(std::lround(std::clamp(c[k], 0.0, 1.0) * 255)));
                face.rgba8.push_back(255);
            }
        fromFaces.images.push_back(face);
        fromFaces.environment->cubeFaces[size_t(f)] = f;
    }
    fromFaces.environment->sourceKind = scene::EnvironmentSourceKind::CubeFaces;
    // Bounds: the sky's steepest gradient (8 (G - H) = 4.4 per unit of y just below the horizon)
    // times half a source texel (pi/256 for the equirect, 1/32 for a 64-texel face): 0.03 and
    // 0.07, which the measured errors (0.033, 0.067) reach; the bounds below leave 50 % headroom.
    for (auto [scene, tolerance, label] :
         {std::tuple{&fromEquirect, 0.05, "equirect"}, std::tuple{&fromFaces, 0.1, "cube faces"}}) {
        PlanOptions options;
        options.color = ColorMode::Legacy;
        SceneFrame b = build(*scene, options);
        const auto texels = b.resources.maps()->readTexels(b.resources.maps()->image(scene::GeneratedMap::SphereMap), 0);
        const glm::dmat3 eyeToWorld = glm::transpose(glm::dmat3(b.renderer.view().view));
        double worst = 0;
        for (int j = 0; j < 32; ++j)
            for (int i = 0; i < 32; ++i) {
                const glm::dvec3 e = reference::sphereMapTexel(i, j, 32, 1, eyeToWorld, glm::dvec3(0.0));
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(texels[(size_t(j) * 32 + i) * 4 + c] - e[c]));
            }
        EXPECT_LT(worst, tolerance) << label << " source";
        EXPECT_GT(worst, 0.0) << label << ": an image source cannot be exact";
    }
    (void)sun;
}

// A cube map built from six faces that encode their own direction (tests/support/direction_cube.h,
// GL's face table written out independently of the renderer): every face, +Y included, is
// asymmetric, so a face built mirrored or rotated shows. At equal sizes each built texel looks
// up its source texel's centre exactly, so the only error is the source's 8-bit rounding
// (0.5/255) and float rounding of the direction (1e-4 allowed).
TEST_F(MapTest, CubeMapFromAsymmetricFacesReproducesEveryFaceInPlace) {
    constexpr uint32_t N = 32;
    scene::Scene s =
        environmentScene(R"({"source": {"procedural": "sky"}, "cubeMap": {"size": 32}, "format": "rgba32f"})", "cubeMap", true);
    for (int f = 0; f < 6; ++f) {
        s.images.push_back(directionCubeFace(N, f));
        s.environment->cubeFaces[size_t(f)] = f;
    }
    s.environment->sourceKind = scene::EnvironmentSourceKind::CubeFaces;
    PlanOptions options;
    options.color = ColorMode::Legacy; // the faces as stored, no sRGB decode
    SceneFrame b = build(s, options);
    const Image& map = b.resources.maps()->image(scene::GeneratedMap::CubeMap);
    for (uint32_t f = 0; f < 6; ++f) {
        const auto texels = b.resources.maps()->readTexels(map, f);
        double worst = 0;
        std::string where;
        for (uint32_t j = 0; j < N; ++j)
            for (uint32_t i = 0; i < N; ++i) {
                const glm::dvec3 e =
                    directionColor(glCubeFaceDirection(int(f), 2.0 * (i + 0.5) / N - 1.0, 2.0 * (j + 0.5) / N - 1.0));
                for (int c = 0; c < 3; ++c) {
                    const double d = std::fabs(texels[(size_t(j) * N + i) * 4 + size_t(c)] - e[c]);
                    if (d > worst) worst = d, where = "texel " + std::to_string(i) + "," + std::to_string(j);
                }
            }
        EXPECT_LT(worst, 0.5 / 255 + 1e-4) << "face " << f << " (+X -X +Y -Y +Z -Z), worst at " << where;
    }
}

// Every mip level of a generated map is the mean of the 2x2 texels of the level above it (2x1
// for a row), as glGenerateMipmap makes it for even sizes: the level above read back and
// averaged here in double precision. Tolerance: the texel format's rounding of that mean (half
// a unit of an 8-bit value; one unit in the last place of a half float, 2^-10 relative, as
// Vulkan leaves the rounding mode of a conversion to a narrower float to the implementation)
// and float32 filtering's rounding.
void expectEveryLevelIsTheMeanOfTheLevelAbove(MapPasses& maps, const Image& map, double relative, double absolute) {
    ASSERT_EQ(map.desc.mipLevels, mipLevelCount(map.desc.width, map.desc.height)) << "the full chain";
    for (uint32_t layer = 0; layer < map.desc.layers; ++layer) {
        std::vector<float> above = maps.readTexels(map, layer, 0);
        for (uint32_t level = 1; level < map.desc.mipLevels; ++level) {
            const uint32_t aw = std::max(1u, map.desc.width >> (level - 1)), ah = std::max(1u, map.desc.height >> (level - 1));
            const uint32_t w = std::max(1u, aw / 2);
            const std::vector<float> texels = maps.readTexels(map, layer, level);
            const std::vector<double> means = boxFilteredLevel(
                aw, ah, [&](uint32_t x, uint32_t y, int c) { return above[(size_t(y) * aw + x) * 4 + size_t(c)]; });
            ASSERT_EQ(texels.size(), means.size());
            for (size_t k = 0; k < means.size(); ++k)
                ASSERT_NEAR(texels[k], means[k], relative * std::fabs(means[k]) + absolute)
                    << "layer " << layer << " level " << level << " texel " << (k / 4) % w << "," << k / 4 / w << " channel "
                    << k % 4;
            above = texels;
        }
    }
}

TEST_F(MapTest, MipLevelsOfCubeSphereAndStripeMapsAreBoxFilteredFromLevelZero) {
    scene::Scene s = environmentScene(
        R"({"source": {"procedural": "sky"}, "cubeMap": {"size": 32}, "stripes": {"size": 64, "width": 0.3}, "format": "rgba32f"})",
        "cubeMap", true);
    scene::Material stripes = s.materials[0];
    stripes.texgen = scene::TexgenExtension{};
    stripes.texgen->coords[0].mode = scene::TexgenMode::ObjectLinear;
    stripes.texgen->source.kind = scene::TextureSourceKind::Generated;
    stripes.texgen->source.generated = scene::GeneratedMap::ContourStripes;
    s.materials.push_back(stripes);
    s.meshes[0].primitives.push_back(s.meshes[0].primitives[0]);
    s.meshes[0].primitives[1].material = 1;
    SceneFrame b = build(s);
    MapPasses& maps = *b.resources.maps();
    expectEveryLevelIsTheMeanOfTheLevelAbove(maps, maps.image(scene::GeneratedMap::CubeMap), 1e-6, 1e-7);
    // A row of 64 texels, 7 levels.
    const Image& stripeMap = maps.image(scene::GeneratedMap::ContourStripes);
    const bool eightBit = stripeMap.desc.format == VK_FORMAT_R8G8B8A8_UNORM;
    expectEveryLevelIsTheMeanOfTheLevelAbove(maps, stripeMap, eightBit ? 0 : 1e-6, eightBit ? 0.5 / 255 + 1e-6 : 1e-7);

    SceneFrame half = build(environmentScene(
        R"({"source": {"procedural": "sky"}, "sphereMap": {"size": 64}, "format": "rgba16f"})", "sphereMap", false));
    expectEveryLevelIsTheMeanOfTheLevelAbove(*half.resources.maps(), half.resources.maps()->image(scene::GeneratedMap::SphereMap),
                                             1.0 / 1024, 1e-6);
}

TEST_F(MapTest, SceneWithoutEnvironmentDispatchesNoComputePass) {
    Rendered r = render("scenes/gltf_plain.gltf");
    EXPECT_TRUE(r.plan.maps.empty());
    for (const auto& p : r.passes) EXPECT_NE(p.kind, "compute") << p.name;
}

TEST_F(MapTest, ViewDependentMapsAreRebuiltOnlyWhenTheCameraTurns) {
    SceneFrame b = build(environmentScene(R"({"source": {"procedural": "sky"}, "sphereMap": {"size": 16}})", "sphereMap", false));
    auto builds = [&] { return b.resources.mapsJson()[0]["builds"].get<int>(); };
    EXPECT_EQ(builds(), 1);
    b.renderer.renderFrame();
    EXPECT_EQ(builds(), 1) << "same view: the sphere map is reused";
    ViewSetup moved = b.renderer.view();
    moved.view = glm::translate(glm::dmat4(1.0), glm::dvec3(0.5, 0, 0)) * moved.view;
    b.renderer.setView(moved);
    b.renderer.renderFrame();
    EXPECT_EQ(builds(), 1) << "a translation does not change a sphere map";
    ViewSetup turned = b.renderer.view();
    turned.view = glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(0, 1, 0)) * turned.view;
    b.renderer.setView(turned);
    b.renderer.renderFrame();
    EXPECT_EQ(builds(), 2) << "a rotation rebuilds it";
}

} // namespace
} // namespace obscura::test
