// Every scene in scenes/ rendered offscreen and compared with its golden (metric in
// support/image_compare.h). Regenerate with OBSCURA_UPDATE_GOLDENS=1 and review by eye.
#include <gtest/gtest.h>

#include "support/image_compare.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {

struct GoldenCase {
    const char* scene;
    const char* golden;
    ColorMode color = ColorMode::Srgb;
};

class GoldenScene : public GpuTest, public ::testing::WithParamInterface<GoldenCase> {};

TEST_P(GoldenScene, MatchesGolden) {
    const GoldenCase& c = GetParam();
    RenderSettings settings;
    settings.color = c.color;
    Rendered r = render(std::string("scenes/") + c.scene, settings);
    EXPECT_TRUE(matchesGolden(c.golden, r.image));
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenScene,
                         ::testing::Values(GoldenCase{"showcase.gltf", "showcase"}),
                         [](const auto& info) { return std::string(info.param.golden); });

} // namespace
} // namespace obscura::test
