// The scene as environment (render/maps/scene_cube_pass.h): each face of the cube rendered from
// a node against a single render of the same view by an ordinary camera, the face order and
// orientation, and the rebuild policy (static scenes build once).
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "image/srgb.h"
#include "raytrace/ray_scene.h"
#include "raytrace/ray_traced_cube.h"
#include "render/maps/map_passes.h"
#include "render/maps/scene_cube_pass.h"
#include "scene_builders.h"
#include "support/image_compare.h"
#include "support/test_gpu.h"
#include "util/error.h"

namespace obscura::test {
namespace {

// A closed room, one colour per wall (+X red, -X cyan, +Y white, -Y dark grey, +Z green, -Z
// blue), a few boxes, and a mirror ball at `mirrorAt` whose node is the environment's.
struct RoomScene {
    scene::Scene scene;
    int mirrorNode = -1;
};

RoomScene roomScene(glm::vec3 mirrorAt, int cubeSize = 96) {
    RoomScene r;
    scene::Scene& s = r.scene;
    s.source = "in-memory room";
    const glm::vec3 wallColors[6] = {{0.9f, 0.1f, 0.1f}, {0.1f, 0.8f, 0.8f}, {0.9f, 0.9f, 0.9f},
                                     {0.2f, 0.2f, 0.2f}, {0.1f, 0.8f, 0.1f}, {0.1f, 0.1f, 0.9f}};
    const glm::vec3 h(3.0f, 2.0f, 3.5f);
    for (int w = 0; w < 6; ++w) {
        s.materials.push_back(coloured(wallColors[w], true));
        // One wall: a thin box at the room's face (double-sided, so its inside shows).
        glm::vec3 half = h, centre(0);
        const int axis = w / 2;
        const float sign = (w % 2) ? -1.0f : 1.0f;
        half[axis] = 0.01f;
        centre[axis] = sign * h[axis];
        addPrimitive(s, boxPrimitive(half, int(s.materials.size() - 1)), translation(centre));
    }
    s.materials.push_back(coloured({0.9f, 0.6f, 0.1f}));
    addPrimitive(s, boxPrimitive({0.4f, 0.4f, 0.4f}, int(s.materials.size() - 1)), translation({1.5f, -0.5f, 0.8f}));
    s.materials.push_back(coloured({0.6f, 0.2f, 0.8f}));
    addPrimitive(s, spherePrimitive(0.5f, int(s.materials.size() - 1)), translation({-1.2f, 0.6f, -1.6f}));
    s.materials.push_back(coloured({0.2f, 0.5f, 0.9f}));
    addPrimitive(s, boxPrimitive({0.3f, 0.9f, 0.3f}, int(s.materials.size() - 1)), translation({0.4f, -0.2f, 2.1f}));

    scene::Material mirror;
    scene::TexgenExtension tg;
    tg.coords[0].mode = tg.coords[1].mode = tg.coords[2].mode = scene::TexgenMode::ReflectionMap;
    tg.source.kind = scene::TextureSourceKind::Generated;
    tg.source.generated = scene::GeneratedMap::CubeMap;
    tg.combine = scene::Combine::Replace;
    mirror.texgen = tg;
    s.materials.push_back(mirror);
    r.mirrorNode = addPrimitive(s, spherePrimitive(0.45f, int(s.materials.size() - 1)), translation(mirrorAt));

    scene::Light sun;
    sun.type = scene::Light::Type::Directional;
    sun.direction = glm::normalize(glm::vec3(-0.3f, -1.0f, -0.5f));
    s.lights.push_back(sun);
    s.environment =
        scene::parseEnvironment(nlohmann::json::parse(R"({"source": {"scene": {"node": )" + std::to_string(r.mirrorNode) +
                                                      R"(}}, "cubeMap": {"size": )" + std::to_string(cubeSize) + "}}"),
                                "test");
    return r;
}

Rgba8Image faceImage(SceneResources& resources, int face) {
    SceneCubePass* cube = resources.sceneCube();
    const auto texels = resources.maps()->readTexels(cube->image(), uint32_t(face));
    Rgba8Image img{cube->size(), cube->size(), std::vector<uint8_t>(texels.size())};
    for (size_t i = 0; i < texels.size(); ++i)
        img.pixels[i] =
            uint8_t(std::lround((i % 4 == 3 ? std::clamp(texels[i], 0.0f, 1.0f) : float(srgbEncode(texels[i]))) * 255.0f));
    return img;
}

Rgba8Image flipHorizontally(const Rgba8Image& in) {
    Rgba8Image out = in;
    for (uint32_t y = 0; y < in.height; ++y)
        for (uint32_t x = 0; x < in.width; ++x)
            for (int c = 0; c < 4; ++c)
                out.pixels[(size_t(y) * in.width + x) * 4 + c] = in.pixels[(size_t(y) * in.width + (in.width - 1 - x)) * 4 + c];
    return out;
}

class SceneCubeTest : public GpuTest {};

TEST_F(SceneCubeTest, EachFaceMatchesAnOrdinaryNinetyDegreeRenderOfTheSameView) {
    const glm::vec3 at(0.2f, 0.1f, -0.3f);
    RoomScene room = roomScene(at);
    SceneFrame frame = firstFrame(room.scene, 32);
    ASSERT_TRUE(frame.plan.sceneEnvironment);
    SceneResources& resources = frame.resources;
    ASSERT_NE(resources.sceneCube(), nullptr);

    // The reference: the same scene without the mirror node, an ordinary (right-handed) camera
    // at the node looking down each face's axis with the face's up vector.
    scene::Scene plain = room.scene;
    plain.instances.erase(plain.instances.begin() + room.mirrorNode);
    plain.environment.reset();
    const RenderPlan plainPlan = buildRenderPlan(plain, {});
    RenderOptions faceOptions;
    faceOptions.width = faceOptions.height = resources.sceneCube()->size();
    SceneResources referenceResources(context(), compiler(), plain, plainPlan);
    FrameRenderer reference(referenceResources, faceOptions);
    const float znear = float(std::max(glm::length(glm::dvec3(room.scene.boundsMax - room.scene.boundsMin)) * 1e-3, 1e-4));
    static const char* names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    double structure = 0;
    for (int f = 0; f < 6; ++f) {
        ViewSetup view = SceneCubePass::faceView(glm::dvec3(at), f, znear);
        for (int c = 0; c < 4; ++c) view.view[c][0] = -view.view[c][0]; // right -> -right: a proper rotation
        ASSERT_GT(glm::determinant(glm::dmat3(view.view)), 0.0);
        reference.setView(view);
        reference.renderFrame();
        // The cube's faces are a left-handed frame: a face is the camera's image mirrored left-right.
        const Rgba8Image expected = flipHorizontally(reference.readRgba8());
        const Rgba8Image actual = faceImage(resources, f);
        structure += nonBackgroundShare(actual); // not blank: some faces see objects and edges
        CompareTolerance tolerance;
        tolerance.meanTolerance = 1.0; // half-float texels, then sRGB-encoded here
        tolerance.outlierShare = 0.01; // edge pixels: the mirrored raster flips tie-breaking
        const CompareResult result = compareImages(actual, expected, tolerance);
        EXPECT_TRUE(result.passed) << "face " << names[f] << ": " << result.describe();
        if (!result.passed) {
            writePng(outputDir() + "/scene_cube_face" + std::to_string(f) + "_actual.png", actual);
            writePng(outputDir() + "/scene_cube_face" + std::to_string(f) + "_expected.png", expected);
        }
    }
    EXPECT_GT(structure, 0.3);
}

TEST_F(SceneCubeTest, FaceCentresSeeTheWallOnTheirAxis) {
    // The cube's centre is near the room's centre and the walls are on the axes: face f's centre
    // texel shows wall f (when no object is in between).
    RoomScene room = roomScene({0.0f, 0.0f, 0.0f}, 32);
    room.scene.instances.resize(6); // the walls only, then the mirror
    room.scene.instances.push_back({int(room.scene.meshes.size() - 1), room.mirrorNode, translation({0, 0, 0})});
    SceneFrame frame = firstFrame(room.scene, 16);
    SceneResources& resources = frame.resources;
    const glm::vec3 wallColors[6] = {{0.9f, 0.1f, 0.1f}, {0.1f, 0.8f, 0.8f}, {0.9f, 0.9f, 0.9f},
                                     {0.2f, 0.2f, 0.2f}, {0.1f, 0.8f, 0.1f}, {0.1f, 0.1f, 0.9f}};
    for (int f = 0; f < 6; ++f) {
        const auto texels = resources.maps()->readTexels(resources.sceneCube()->image(), uint32_t(f));
        const size_t centre = (size_t(16) * 32 + 16) * 4;
        const glm::vec3 c(texels[centre], texels[centre + 1], texels[centre + 2]);
        // The hue of the lit wall: its channel order matches the base colour's.
        const glm::vec3 w = wallColors[f];
        const float brightness = c.r + c.g + c.b;
        ASSERT_GT(brightness, 0.0f) << "face " << f;
        const glm::vec3 expectedShare = w / (w.r + w.g + w.b), share = c / brightness;
        EXPECT_LT(glm::length(expectedShare - share), 0.08f)
            << "face " << f << " sees (" << c.r << ", " << c.g << ", " << c.b << ")";
    }
}

TEST_F(SceneCubeTest, AStaticSceneBuildsTheCubeOnceAndLightsRebuildIt) {
    RoomScene room = roomScene({0.2f, 0.1f, -0.3f}, 32);
    SceneFrame frame = firstFrame(room.scene, 32);
    SceneResources& resources = frame.resources;
    FrameRenderer& renderer = frame.renderer;
    ViewSetup v = renderer.view();
    v.view = glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(0, 1, 0)) * v.view; // the camera turns
    renderer.setView(v);
    renderer.renderFrame();
    renderer.renderFrame();
    EXPECT_EQ(resources.sceneCube()->builds(), 1);
    for (const auto& m : resources.mapsJson())
        if (m["name"] == "cubeMap") {
            EXPECT_EQ(m["builds"], 1) << "the cube map follows the scene cube only";
        }
    auto lights = resources.lights();
    lights[0].direction = glm::normalize(glm::vec3(0.5f, -1.0f, 0.2f));
    resources.setLights(lights); // what the cube sees changed
    renderer.renderFrame();
    EXPECT_EQ(resources.sceneCube()->builds(), 2);
    for (const auto& m : resources.mapsJson())
        if (m["name"] == "cubeMap") {
            EXPECT_EQ(m["builds"], 2);
        }
    int cubePasses = 0;
    for (const auto& p : renderer.lastPasses()) cubePasses += p.name == "build sceneCube" ? 1 : 0;
    EXPECT_EQ(cubePasses, 1);
}

TEST_F(SceneCubeTest, TheRasterisedCubeSeesWhatTheRayTracedCubeSees) {
    // Two independent ways to the same six faces: the raster pass and the ray tracer
    // (shaders/raytrace_cube.comp). Their shading differs (GL lighting vs base colour times
    // ambient + Lambert), so per texel the chromaticity r:g:b of what is seen is compared.
    const glm::vec3 at(0.2f, 0.1f, -0.3f);
    RoomScene room = roomScene(at, 48);
    SceneFrame frame = firstFrame(room.scene, 16);
    SceneResources& resources = frame.resources;
    raytrace::RayScene rayScene(context(), room.scene, VK_SHADER_STAGE_COMPUTE_BIT);
    raytrace::RayTracedCube traced(context(), compiler(), rayScene, 48);
    CommandRunner runner(context());
    traced.build(runner, at, room.mirrorNode);
    int texels = 0, agree = 0;
    for (int f = 0; f < 6; ++f) {
        const auto raster = resources.maps()->readTexels(resources.sceneCube()->image(), uint32_t(f));
        const auto rt = resources.maps()->readTexels(traced.image(), uint32_t(f));
        for (size_t i = 0; i < raster.size(); i += 4) {
            const glm::vec3 a(raster[i], raster[i + 1], raster[i + 2]), b(rt[i], rt[i + 1], rt[i + 2]);
            const float sa = a.r + a.g + a.b, sb = b.r + b.g + b.b;
            texels++;
            if (sa > 0 && sb > 0 && glm::length(a / sa - b / sb) < 0.1f) agree++;
        }
    }
    // Silhouette texels may see different objects (raster coverage vs ray through the centre).
    EXPECT_GT(double(agree) / texels, 0.97) << agree << " of " << texels << " texels agree";
}

TEST_F(SceneCubeTest, ANodeWithoutAMeshIsAnInputError) {
    RoomScene room = roomScene({0.0f, 0.0f, 0.0f}, 32);
    room.scene.environment->sceneNode = 999;
    const RenderPlan plan = buildRenderPlan(room.scene, {});
    EXPECT_THROW({ SceneResources resources(context(), compiler(), room.scene, plan); }, InputError);
}

} // namespace
} // namespace obscura::test
