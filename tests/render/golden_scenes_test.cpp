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
    LightingMode lighting = LightingMode::Fragment;
};

// Readable test names in ctest's list instead of the parameter's bytes.
void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.golden; }

class GoldenScene : public GpuTest, public ::testing::WithParamInterface<GoldenCase> {};

TEST_P(GoldenScene, MatchesGolden) {
    const GoldenCase& c = GetParam();
    RenderSettings settings;
    settings.color = c.color;
    settings.lighting = c.lighting;
    Rendered r = render(std::string("scenes/") + c.scene, settings);
    EXPECT_TRUE(matchesGolden(c.golden, r.image));
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, GoldenScene,
    ::testing::Values(GoldenCase{"showcase.gltf", "showcase"}, GoldenCase{"gltf_plain.gltf", "gltf_plain"},
                      GoldenCase{"texgen_object_linear_contours.gltf", "texgen_object_linear_contours"},
                      GoldenCase{"texgen_eye_linear_world.gltf", "texgen_eye_linear_world"},
                      GoldenCase{"texgen_sphere_map_chrome.gltf", "texgen_sphere_map_chrome"},
                      GoldenCase{"texgen_cube_reflection_normal.gltf", "texgen_cube_reflection_normal"},
                      GoldenCase{"texgen_projective.gltf", "texgen_projective"},
                      GoldenCase{"texgen_texture_environment.gltf", "texgen_texture_environment"},
                      GoldenCase{"texgen_texture_environment.gltf", "texgen_texture_environment_legacy", ColorMode::Legacy},
                      GoldenCase{"effect_bump_mapping.gltf", "effect_bump_mapping"},
                      GoldenCase{"effect_texture_shading.gltf", "effect_texture_shading"},
                      GoldenCase{"effect_gouraud_lighting.gltf", "effect_gouraud_lighting"},
                      GoldenCase{"effect_gouraud_lighting.gltf", "effect_gouraud_lighting_gl", ColorMode::Srgb, LightingMode::Gl},
                      GoldenCase{"effect_skin_seeliger.gltf", "effect_skin_seeliger"},
                      GoldenCase{"effect_phong_map.gltf", "effect_phong_map"},
                      GoldenCase{"effect_environment_maps.gltf", "effect_environment_maps"},
                      GoldenCase{"effect_sphere_cube_rim.gltf", "effect_sphere_cube_rim"},
                      // effects on decoded meshes (tools/dev/make-compressed-corpus.sh)
                      GoldenCase{"effect_compressed_texgen.glb", "effect_compressed_texgen"},
                      GoldenCase{"effect_compressed_texture_shading.glb", "effect_compressed_texture_shading"}),
    [](const auto& info) { return std::string(info.param.golden); });

} // namespace
} // namespace obscura::test
