// The Box-like test assets rendered on lavapipe and checked by pixel probes: orientation
// (+Y up in the image), texture origin (UV (0,0) is the image's top-left), winding (back
// faces culled), and both camera kinds. Probe positions come from the scene's own camera,
// projected here with GL conventions (docs/scene-format.md), not with the renderer's code.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "support/image_compare.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

struct Pixel {
    int r, g, b;
};

Pixel at(const Rgba8Image& image, int x, int y) {
    const uint8_t* p = &image.pixels[(size_t(y) * image.width + size_t(x)) * 4];
    return {p[0], p[1], p[2]};
}

::testing::AssertionResult isColor(const Rgba8Image& image, glm::ivec2 xy, Pixel want, int tolerance = 4) {
    if (xy.x < 0 || xy.y < 0 || xy.x >= int(image.width) || xy.y >= int(image.height))
        return ::testing::AssertionFailure() << "probe (" << xy.x << ", " << xy.y << ") is off the image";
    const Pixel got = at(image, xy.x, xy.y);
    if (std::abs(got.r - want.r) <= tolerance && std::abs(got.g - want.g) <= tolerance && std::abs(got.b - want.b) <= tolerance)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "pixel (" << xy.x << ", " << xy.y << ") is (" << got.r << ", " << got.g << ", "
                                         << got.b << "), expected (" << want.r << ", " << want.g << ", " << want.b << ")";
}

// Where a world point lands in the image, through the scene's first (perspective) camera:
// GL eye space, y up; image row 0 is the top.
glm::ivec2 project(const scene::Camera& camera, glm::vec3 world, uint32_t width, uint32_t height) {
    const glm::vec4 eye = glm::inverse(camera.world) * glm::vec4(world, 1);
    const float aspect = camera.aspectRatio > 0 ? camera.aspectRatio : float(width) / float(height);
    const float f = 1.0f / std::tan(camera.yfov / 2);
    const float x = (f / aspect) * eye.x / -eye.z, y = f * eye.y / -eye.z;
    return {int(std::floor((x * 0.5f + 0.5f) * float(width))), int(std::floor((0.5f - y * 0.5f) * float(height)))};
}

class LoaderRender : public GpuTest {};

TEST_F(LoaderRender, BoxVertexColorsShowsTheThreeNearFacesRightSideUp) {
    RenderSettings settings;
    settings.width = settings.height = 128;
    const Rendered r = render("tests/data/box_vertex_colors.gltf", settings);
    const auto& cam = r.scene.cameras.at(0);
    // The camera at (2.2, 1.8, 3) sees +X, +Y and +Z; culling with the wrong winding would show the far faces.
    EXPECT_TRUE(isColor(r.image, project(cam, {0.5f, 0, 0}, 128, 128), {255, 0, 0})) << "+X face, red";
    EXPECT_TRUE(isColor(r.image, project(cam, {0, 0.5f, 0}, 128, 128), {0, 255, 0})) << "+Y face, green, at the top";
    EXPECT_TRUE(isColor(r.image, project(cam, {0, 0, 0.5f}, 128, 128), {0, 0, 255})) << "+Z face, blue";
    EXPECT_LT(project(cam, {0, 0.5f, 0}, 128, 128).y, project(cam, {0, 0, 0.5f}, 128, 128).y) << "probe layout";
    EXPECT_GT(nonBackgroundShare(r.image), 0.1);
}

TEST_F(LoaderRender, BoxTexturedPutsUvOriginAtTheFacesTopLeft) {
    RenderSettings settings;
    settings.width = settings.height = 128;
    const Rendered r = render("tests/data/box_textured.gltf", settings);
    const auto& cam = r.scene.cameras.at(0);
    // +Z face seen head-on: quadrants of tests/data/textures/quadrants.png (nearest filtering)
    EXPECT_TRUE(isColor(r.image, project(cam, {-0.25f, 0.25f, 0.5f}, 128, 128), {255, 0, 0})) << "top-left red";
    EXPECT_TRUE(isColor(r.image, project(cam, {0.25f, 0.25f, 0.5f}, 128, 128), {0, 255, 0})) << "top-right green";
    EXPECT_TRUE(isColor(r.image, project(cam, {-0.25f, -0.25f, 0.5f}, 128, 128), {0, 0, 255})) << "bottom-left blue";
    EXPECT_TRUE(isColor(r.image, project(cam, {0.25f, -0.25f, 0.5f}, 128, 128), {255, 255, 0})) << "bottom-right yellow";
}

TEST_F(LoaderRender, LitBoxIsRedInTheMiddleAndBackgroundAtTheCorners) {
    RenderSettings settings;
    settings.width = settings.height = 96;
    const Rendered r = render("tests/data/box.gltf", settings);
    const Pixel centre = at(r.image, 48, 48), corner = at(r.image, 1, 1);
    EXPECT_GT(centre.r, 60) << "lit red face";
    EXPECT_LT(centre.g, centre.r / 4);
    EXPECT_LT(centre.b, centre.r / 4);
    EXPECT_NE(centre.r, corner.r) << "the corner shows the background";
}

TEST_F(LoaderRender, GlbAndGltfRenderTheSamePixels) {
    RenderSettings settings;
    settings.width = settings.height = 64;
    const Rendered a = render("tests/data/box.gltf", settings);
    const Rendered b = render("tests/data/box.glb", settings);
    EXPECT_TRUE(a.image.pixels == b.image.pixels) << compareImages(a.image, b.image).describe();
}

TEST_F(LoaderRender, OrthographicCameraShowsTheQuadAtItsTrueSize) {
    RenderSettings settings;
    settings.width = settings.height = 100;
    settings.camera = 1; // xmag = ymag = 1 around (0.5, 0.5): the unit quad fills the middle half
    const Rendered r = render("tests/data/cameras.gltf", settings);
    EXPECT_TRUE(isColor(r.image, {50, 50}, {255, 255, 255})) << "quad centre, unlit white";
    EXPECT_TRUE(isColor(r.image, {27, 27}, {255, 255, 255})) << "just inside the quad's top-left corner";
    EXPECT_TRUE(isColor(r.image, {72, 72}, {255, 255, 255})) << "just inside the bottom-right corner";
    EXPECT_FALSE(isColor(r.image, {22, 50}, {255, 255, 255})) << "left of the quad";
    EXPECT_FALSE(isColor(r.image, {50, 78}, {255, 255, 255})) << "below the quad";
}

TEST_F(LoaderRender, PerspectiveCameraFramesTheQuadByItsYfov) {
    RenderSettings settings;
    settings.width = 150;
    settings.height = 100; // the camera's own aspect ratio, 1.5
    settings.camera = 0;
    const Rendered r = render("tests/data/cameras.gltf", settings);
    const auto& cam = r.scene.cameras.at(0);
    const glm::ivec2 topLeft = project(cam, {0, 1, 0}, 150, 100), bottomRight = project(cam, {1, 0, 0}, 150, 100);
    EXPECT_TRUE(isColor(r.image, (topLeft + bottomRight) / 2, {255, 255, 255}));
    EXPECT_TRUE(isColor(r.image, topLeft + glm::ivec2(2, 2), {255, 255, 255}));
    EXPECT_TRUE(isColor(r.image, bottomRight - glm::ivec2(3, 3), {255, 255, 255}));
    EXPECT_FALSE(isColor(r.image, topLeft - glm::ivec2(3, 3), {255, 255, 255}));
    EXPECT_FALSE(isColor(r.image, bottomRight + glm::ivec2(2, 2), {255, 255, 255}));
}

} // namespace
} // namespace obscura::test
