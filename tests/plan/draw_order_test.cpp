// The order the scene's draws are recorded in (render/scene_draws.h orderDraws): opaque ones
// front to back, so the depth test rejects the fragments they hide before those are shaded,
// then blended ones back to front; each group alone where the scene pass asks for one. The
// expected orders are worked out by hand from the draws' eye-space depths.
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "render/scene_draws.h"
#include "scene/gltf_loader.h"
#include "support/image_compare.h"

namespace obscura::test {
namespace {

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
            draws.push_back(d);
        }
    }
    std::vector<int> order(const ViewSetup& view, DrawGroups groups = DrawGroups::OpaqueAndBlended) const {
        std::vector<int> out;
        DrawFilter filter;
        filter.groups = groups;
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
    const ViewSetup ahead;                                                      // the eye at the origin, looking down -z
    // Opaque nearest first: 1 and 5 (z -2, one pipeline, the scene's order), 0 (-5), 4 (-9);
    // blended farthest first: 3 (-8), 2 (-3).
    EXPECT_EQ(s.order(ahead), (std::vector<int>{1, 5, 0, 4, 3, 2}));
    EXPECT_EQ(s.order(ahead, DrawGroups::Opaque), (std::vector<int>{1, 5, 0, 4}));
    EXPECT_EQ(s.order(ahead, DrawGroups::Blended), (std::vector<int>{3, 2}));

    // The eye turned round (looking down +z, from z = -10): the depths follow the view.
    ViewSetup behind;
    behind.view = glm::lookAt(glm::dvec3(0, 0, -10), glm::dvec3(0, 0, 0), glm::dvec3(0, 1, 0));
    EXPECT_EQ(s.order(behind), (std::vector<int>{4, 0, 1, 5, 2, 3}));
}

TEST(DrawOrder, EqualDepthsGroupByPipeline) {
    // Four opaque draws at one depth, materials 1 0 1 0: grouped by pipeline, each group in
    // the scene's order.
    const DrawScene s({1, 0, 1, 0}, {-4, -4, -4, -4});
    const bool untexturedFirst = s.plan.pipelineOf(1) < s.plan.pipelineOf(0);
    EXPECT_EQ(s.order(ViewSetup{}), untexturedFirst ? (std::vector<int>{0, 2, 1, 3}) : (std::vector<int>{1, 3, 0, 2}));
}

} // namespace
} // namespace obscura::test
