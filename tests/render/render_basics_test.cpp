// Orientation, winding, texture origin, cameras and determinism, on scenes built in code
// so each test controls exactly what it checks.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/image_compare.h"
#include "support/test_gpu.h"

#include <glm/gtc/matrix_transform.hpp>

namespace obscura::test {
namespace {

// A unit quad in the XY plane facing +Z, UV (0,0) at its top-left corner (glTF: v down).
scene::Primitive quad(float size, bool clockwise = false) {
    scene::Primitive p;
    const float h = size / 2;
    p.vertices = {{{-h, h, 0}, {0, 0, 1}, {0, 0}},
                  {{h, h, 0}, {0, 0, 1}, {1, 0}},
                  {{-h, -h, 0}, {0, 0, 1}, {0, 1}},
                  {{h, -h, 0}, {0, 0, 1}, {1, 1}}};
    p.indices = clockwise ? std::vector<uint32_t>{0, 1, 2, 1, 3, 2} : std::vector<uint32_t>{0, 2, 1, 1, 2, 3};
    p.material = 0;
    p.boundsMin = {-h, -h, 0};
    p.boundsMax = {h, h, 0};
    return p;
}

// Four coloured quadrants: red top-left (UV 0,0), green top-right, blue bottom-left, yellow bottom-right.
scene::Image quadrantImage() {
    scene::Image img;
    img.width = img.height = 4;
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 4; ++x) {
            const int q = (x >= 2) + 2 * (y >= 2);
            const uint8_t colors[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}};
            img.rgba8.insert(img.rgba8.end(), colors[q], colors[q] + 4);
        }
    return img;
}

scene::Scene quadScene(bool clockwise, bool textured, scene::Camera::Type cameraType) {
    scene::Scene s;
    s.source = "in-memory quad";
    scene::Mesh mesh;
    mesh.primitives.push_back(quad(2.0f, clockwise));
    s.meshes.push_back(mesh);
    s.instances.push_back({0, 0, glm::mat4(1)});
    scene::Material m;
    m.unlit = true;
    if (textured) {
        s.images.push_back(quadrantImage());
        s.samplers.push_back({9728, 9728, 33071, 33071}); // nearest, clamp
        s.textures.push_back({0, 0});
        m.baseColorTexture.texture = 0;
    }
    s.materials.push_back(m);
    scene::Camera cam;
    cam.type = cameraType;
    cam.world = glm::translate(glm::mat4(1), glm::vec3(0, 0, 3));
    cam.yfov = 1.2f;
    cam.znear = 0.1f;
    cam.zfar = 10.0f;
    cam.xmag = cam.ymag = 1.5f;
    s.cameras.push_back(cam);
    s.boundsMin = {-1, -1, 0};
    s.boundsMax = {1, 1, 0};
    return s;
}

glm::ivec4 pixel(const Rgba8Image& img, uint32_t x, uint32_t y) {
    const uint8_t* p = &img.pixels[(size_t(y) * img.width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
}

class RenderBasics : public GpuTest {};

TEST_F(RenderBasics, TextureOriginIsTopLeftAndImageIsUpright) {
    for (auto type : {scene::Camera::Type::Perspective, scene::Camera::Type::Orthographic}) {
        Rendered r = render(quadScene(false, true, type));
        const uint32_t w = r.image.width, h = r.image.height;
        // The quad covers the centre; sample each quadrant a little inside the centre.
        EXPECT_EQ(pixel(r.image, w / 2 - 10, h / 2 - 10), glm::ivec4(255, 0, 0, 255)) << "top-left should be red (UV 0,0)";
        EXPECT_EQ(pixel(r.image, w / 2 + 10, h / 2 - 10), glm::ivec4(0, 255, 0, 255)) << "top-right should be green";
        EXPECT_EQ(pixel(r.image, w / 2 - 10, h / 2 + 10), glm::ivec4(0, 0, 255, 255)) << "bottom-left should be blue";
        EXPECT_EQ(pixel(r.image, w / 2 + 10, h / 2 + 10), glm::ivec4(255, 255, 0, 255)) << "bottom-right should be yellow";
    }
}

TEST_F(RenderBasics, CounterClockwiseIsFrontAndBackFacesAreCulled) {
    Rendered front = render(quadScene(false, false, scene::Camera::Type::Perspective));
    Rendered back = render(quadScene(true, false, scene::Camera::Type::Perspective));
    const uint32_t c = front.image.width / 2;
    EXPECT_EQ(pixel(front.image, c, c), glm::ivec4(255, 255, 255, 255)) << "a counter-clockwise quad faces the camera";
    EXPECT_NE(pixel(back.image, c, c), glm::ivec4(255, 255, 255, 255)) << "a clockwise single-sided quad is culled";
}

TEST_F(RenderBasics, DoubleSidedBackFacesAreDrawn) {
    scene::Scene s = quadScene(true, false, scene::Camera::Type::Perspective);
    s.materials[0].doubleSided = true;
    Rendered r = render(s);
    const uint32_t c = r.image.width / 2;
    EXPECT_EQ(pixel(r.image, c, c), glm::ivec4(255, 255, 255, 255));
}

TEST_F(RenderBasics, PerspectiveAndOrthographicCamerasFrameAsSpecified) {
    // Orthographic ymag 1.5 shows y in [-1.5, 1.5]: the 2-unit quad covers 2/3 of the height.
    Rendered ortho = render(quadScene(false, false, scene::Camera::Type::Orthographic));
    uint32_t rows = 0;
    for (uint32_t y = 0; y < ortho.image.height; ++y) rows += pixel(ortho.image, ortho.image.width / 2, y).r == 255;
    EXPECT_NEAR(double(rows) / ortho.image.height, 2.0 / 3.0, 0.02);
    // Perspective yfov 1.2 at distance 3: visible half-height 3 tan(0.6) = 2.052.
    Rendered persp = render(quadScene(false, false, scene::Camera::Type::Perspective));
    rows = 0;
    for (uint32_t y = 0; y < persp.image.height; ++y) rows += pixel(persp.image, persp.image.width / 2, y).r == 255;
    EXPECT_NEAR(double(rows) / persp.image.height, 1.0 / (3.0 * std::tan(0.6)), 0.02);
}

TEST_F(RenderBasics, SameSceneRendersToIdenticalPixelsTwice) {
    Rendered a = render("scenes/showcase.gltf");
    Rendered b = render("scenes/showcase.gltf");
    ASSERT_EQ(a.image.pixels.size(), b.image.pixels.size());
    EXPECT_TRUE(a.image.pixels == b.image.pixels);
}

TEST_F(RenderBasics, MsaaSmoothsEdges) {
    RenderSettings s;
    s.samples = 4;
    Rendered msaa = render(quadScene(false, false, scene::Camera::Type::Perspective), s);
    // A 45-degree edge is not present here, but the quad border pixels stay binary without MSAA;
    // with a rotated instance they get intermediate values.
    scene::Scene rotated = quadScene(false, false, scene::Camera::Type::Perspective);
    rotated.instances[0].world = glm::rotate(glm::mat4(1), 0.5f, glm::vec3(0, 0, 1));
    Rendered plain = render(rotated);
    Rendered smooth = render(rotated, s);
    auto intermediate = [](const Rgba8Image& img) {
        size_t n = 0;
        for (size_t p = 0; p < img.pixels.size(); p += 4)
            n += img.pixels[p] > 70 && img.pixels[p] < 245; // background is 63 (sRGB of 0.05)
        return n;
    };
    EXPECT_EQ(intermediate(plain.image), 0u);
    EXPECT_GT(intermediate(smooth.image), 100u);
    EXPECT_GT(nonBackgroundShare(msaa.image), 0.1);
}

// A viewer resize: the same renderer gives the image a fresh renderer at the new size gives,
// and the device memory grows by exactly the new target's bytes less the old one's (so
// nothing of the scene, its textures or its maps was uploaded again), with no new pipeline.
TEST_F(RenderBasics, ResizeRemakesOnlyTheTarget) {
    scene::Scene s = scene::loadScene(sourcePath("scenes/showcase.gltf"));
    RenderPlan plan = buildRenderPlan(s, PlanOptions{});
    RenderOptions small;
    small.width = 96;
    small.height = 64;
    SceneResources resources(context(), compiler(), s, plan);
    FrameRenderer renderer(resources, small);
    renderer.renderFrame();
    const uint32_t pipelines = renderer.counters().pipelinesCreated;
    const int64_t oldTarget = renderer.target().bytes();
    const int64_t before = context().allocatedBytes();
    renderer.resizeTarget(160, 120);
    EXPECT_EQ(context().allocatedBytes() - before, renderer.target().bytes() - oldTarget);
    EXPECT_EQ(renderer.target().width, 160u);
    EXPECT_EQ(renderer.target().height, 120u);
    renderer.setView(cameraView(s, -1, 160.0f / 120.0f));
    renderer.renderFrame();
    EXPECT_EQ(renderer.counters().pipelinesCreated, pipelines);
    const Rgba8Image resized = renderer.readRgba8();

    RenderSettings fresh;
    fresh.width = 160;
    fresh.height = 120;
    const Rendered reference = render(s, fresh);
    ASSERT_EQ(resized.pixels.size(), reference.image.pixels.size());
    EXPECT_TRUE(resized.pixels == reference.image.pixels);
}

// What outlives a target is shared: a second target of the same SceneResources uploads no
// texture, rebuilds no map (the same camera rotation), and draws what a renderer of its own
// draws; the first target's frames are unchanged by it.
TEST_F(RenderBasics, TwoTargetsShareOneSceneResources) {
    scene::Scene s = scene::loadScene(sourcePath("scenes/showcase.gltf"));
    RenderPlan plan = buildRenderPlan(s, PlanOptions{});
    SceneResources resources(context(), compiler(), s, plan);
    RenderOptions first;
    first.width = 96;
    first.height = 64;
    FrameRenderer a(resources, first);
    a.renderFrame();
    const Rgba8Image aBefore = a.readRgba8();
    auto mapBuilds = [&] {
        int builds = 0;
        for (const auto& m : resources.mapsJson()) builds += m["builds"].get<int>();
        return builds;
    };
    const int buildsBefore = mapBuilds();
    ASSERT_GT(buildsBefore, 0) << "showcase builds maps";
    const int64_t textureBytes = resources.gpuScene().textureBytes();

    RenderOptions second;
    second.width = 128;
    second.height = 96;
    FrameRenderer b(resources, second);
    b.renderFrame();
    EXPECT_EQ(resources.gpuScene().textureBytes(), textureBytes);
    EXPECT_EQ(mapBuilds(), buildsBefore);

    RenderSettings fresh;
    fresh.width = 128;
    fresh.height = 96;
    const Rendered reference = render(s, fresh);
    const Rgba8Image bImage = b.readRgba8();
    ASSERT_EQ(bImage.pixels.size(), reference.image.pixels.size());
    EXPECT_TRUE(bImage.pixels == reference.image.pixels);
    a.renderFrame();
    EXPECT_TRUE(a.readRgba8().pixels == aBefore.pixels);
}

} // namespace
} // namespace obscura::test
