// The order the scene's draws are recorded in (render/scene_draws.h orderDraws): opaque ones
// front to back, so the depth test rejects the fragments they hide before those are shaded,
// then blended ones back to front; each group alone where the scene pass asks for one. The
// expected orders are worked out by hand from the draws' eye-space depths.
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "render/camera.h"
#include "render/scene_draws.h"
#include "scene/gltf_loader.h"
#include "support/image_compare.h"

namespace obscura::test {
namespace {

// A view with a perspective projection (60 degrees, square, infinite far plane).
ViewSetup perspective(glm::dmat4 view = glm::dmat4(1.0)) {
    ViewSetup v;
    v.view = view;
    v.projection = vulkanPerspective(1.0472f, 1.0f, 0.1f, 0.0f);
    return v;
}

// gltf_plain.gltf's materials (0 ground, 1 red plastic, 2 gold, 3 uv grid) with 2 and 3 made
// blended, one mesh per material; the draws stand on the view axis, instance i at world z[i].
struct DrawScene {
    scene::Scene scene;
    RenderPlan plan;
    std::vector<DrawItem> draws;

    DrawScene(const std::vector<int>& materials, const std::vector<float>& z) {
        scene = scene::loadScene(sourcePath("scenes/gltf_plain.gltf"));
        scene.materials[2].alphaMode = scene::AlphaMode::Blend;
        scene.materials[3].alphaMode = scene::AlphaMode::Blend;
        plan = buildRenderPlan(scene, {});
        scene.instances.clear();
        for (size_t i = 0; i < z.size(); ++i) {
            scene::MeshInstance inst;
            inst.mesh = materials[i];
            inst.node = int(i);
            inst.world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, z[i]));
            scene.instances.push_back(inst);
            DrawItem d;
            d.material = materials[i];
            d.instance = int(i);
            d.boundsMin = glm::vec3(-0.5f);
            d.boundsMax = glm::vec3(0.5f);
            draws.push_back(d);
        }
    }
    std::vector<int> order(const ViewSetup& view, DrawGroups groups = DrawGroups::OpaqueAndBlended,
                           DrawOrdering ordering = {}) const {
        std::vector<int> out;
        DrawFilter filter;
        filter.groups = groups;
        filter.ordering = ordering;
        for (const OrderedDraw& o : orderDraws(scene, plan, draws, view, filter)) out.push_back(o.item->instance);
        return out;
    }
};

TEST(DrawOrder, OpaqueFrontToBackThenBlendedBackToFront) {
    // Draw:        0     1     2      3      4     5
    // material:    0     1     2(b)   3(b)   0     1
    // world z:    -5    -2    -3     -8     -9    -2
    const DrawScene s({0, 1, 2, 3, 0, 1}, {-5, -2, -3, -8, -9, -2});
    ASSERT_NE(s.plan.pipelineOf(0), s.plan.pipelineOf(1)) << s.plan.describe(); // textured, untextured
    const ViewSetup ahead = perspective();                                      // the eye at the origin, looking down -z
    // Opaque nearest first: 1 and 5 (z -2, one pipeline, the scene's order), 0 (-5), 4 (-9);
    // blended farthest first: 3 (-8), 2 (-3).
    EXPECT_EQ(s.order(ahead), (std::vector<int>{1, 5, 0, 4, 3, 2}));
    EXPECT_EQ(s.order(ahead, DrawGroups::Opaque), (std::vector<int>{1, 5, 0, 4}));
    EXPECT_EQ(s.order(ahead, DrawGroups::Blended), (std::vector<int>{3, 2}));

    // The eye turned round (looking down +z, from z = -10): the depths follow the view.
    const ViewSetup behind = perspective(glm::lookAt(glm::dvec3(0, 0, -10), glm::dvec3(0, 0, 0), glm::dvec3(0, 1, 0)));
    EXPECT_EQ(s.order(behind), (std::vector<int>{4, 0, 1, 5, 2, 3}));
}

TEST(DrawOrder, EqualDepthsGroupByPipeline) {
    // Four opaque draws at one depth, materials 1 0 1 0: grouped by pipeline, each group in
    // the scene's order.
    const DrawScene s({1, 0, 1, 0}, {-4, -4, -4, -4});
    const bool untexturedFirst = s.plan.pipelineOf(1) < s.plan.pipelineOf(0);
    EXPECT_EQ(s.order(perspective()), untexturedFirst ? (std::vector<int>{0, 2, 1, 3}) : (std::vector<int>{1, 3, 0, 2}));
}

TEST(DrawOrder, OrderingsAGlProgramWouldHave) {
    // Opaque draws 0 1 2 3 (materials 0 1 0 1) at z -9 -2 -5 -3.
    const DrawScene s({0, 1, 0, 1}, {-9, -2, -5, -3});
    // Front to back (the default): 1 (-2), 3 (-3), 2 (-5), 0 (-9).
    EXPECT_EQ(s.order(perspective()), (std::vector<int>{1, 3, 2, 0}));
    // In the scene's order, as GL draws the file.
    EXPECT_EQ(s.order(perspective(), DrawGroups::Opaque, {.frontToBack = false}), (std::vector<int>{0, 1, 2, 3}));
    // By pipeline (two binds), front to back within each: {1, 3} and {2, 0}, the pipelines in plan order.
    const bool firstIsMaterial0 = s.plan.pipelineOf(0) < s.plan.pipelineOf(1);
    EXPECT_EQ(s.order(perspective(), DrawGroups::Opaque, {.byPipeline = true}),
              firstIsMaterial0 ? (std::vector<int>{2, 0, 1, 3}) : (std::vector<int>{1, 3, 2, 0}));
}

TEST(DrawOrder, DrawsOutsideTheViewAreCulled) {
    // Unit boxes at z -5 (ahead), +5 (behind the eye), -0.05 (straddling the near plane at 0.1,
    // the box holds the eye), and at x = 40 z = -5 (far outside the 60-degree view, to the right).
    DrawScene s({0, 0, 0, 0}, {-5, 5, -0.05f, -5});
    s.scene.instances[3].world = glm::translate(glm::mat4(1.0f), glm::vec3(40.0f, 0.0f, -5.0f));
    EXPECT_EQ(s.order(perspective()), (std::vector<int>{2, 0}));
    EXPECT_EQ(s.order(perspective(), DrawGroups::Opaque, {.cullOutsideView = false}), (std::vector<int>{1, 2, 0, 3}));
    // From inside box 0 looking at +x: box 0 (round the eye) and the one at x = 40 are in view.
    const ViewSetup right = perspective(glm::lookAt(glm::dvec3(0, 0, -5), glm::dvec3(1, 0, -5), glm::dvec3(0, 1, 0)));
    EXPECT_EQ(s.order(right), (std::vector<int>{0, 3}));
}

TEST(DrawOrder, BoxOutsideFrustumAgainstEachPlane) {
    const glm::dmat4 toClip = glm::dmat4(vulkanPerspective(1.0472f, 1.0f, 0.1f, 100.0f));
    const auto box = [&](glm::vec3 c, float r) { return boxOutsideFrustum(toClip, c - glm::vec3(r), c + glm::vec3(r)); };
    EXPECT_FALSE(box({0, 0, -10}, 1));        // ahead
    EXPECT_TRUE(box({0, 0, 10}, 1));          // behind the eye
    EXPECT_TRUE(box({0, 0, -0.01f}, 0.005f)); // before the near plane
    EXPECT_TRUE(box({0, 0, -200}, 1));        // past the far plane
    // The half-angle is 30 degrees: the boxes span z -9 .. -11, where the view reaches
    // x = +-5.20 .. +-6.35.
    EXPECT_FALSE(box({7.0f, 0, -10}, 1)); // its left side at 6.0 is inside at z = -11
    EXPECT_TRUE(box({7.5f, 0, -10}, 1));  // at 6.5 it is outside everywhere
    EXPECT_TRUE(box({-7.5f, 0, -10}, 1));
    EXPECT_TRUE(box({0, 7.5f, -10}, 1));
    EXPECT_TRUE(box({0, -7.5f, -10}, 1));
    EXPECT_FALSE(box({0, 0, 0}, 50)); // round the eye: corners on both sides of every plane
}

} // namespace
} // namespace obscura::test
