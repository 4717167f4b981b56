// The pbr lighting mode's image-based light, the split-sum approximation's three maps
// (docs/scene-format.md, "pbr"): the GGX-prefiltered specular cube (shaders/ibl_specular.comp),
// the diffuse irradiance (shaders/ibl_irradiance.comp), both filtered from kIblSourceKind's cube
// (environment_maps.cpp), and the BRDF table (shaders/brdf_table.comp). The truth they are
// measured against is the BRDF integrated over the environment numerically
// (tools/cpu_reference/pbr_reference.h).
#include "render/gpu_types.h"
#include "render/maps/map_kind.h"

namespace obscura {
namespace {

uint32_t writeImageBasedLightParams(const MapBuildInputs& in, void* out) {
    gpu::ImageBasedLightParams p{};
    const int levels = int(std::max(in.levels, 1u));
    // Level i of m holds roughness i / (m - 1); a one-level map holds roughness 0.
    const float roughness = levels > 1 ? float(in.level) / float(levels - 1) : 0.0f;
    p.roughnessSource = glm::vec4(roughness, float(in.inputSize), 0.0f, 0.0f);
    p.sizes = glm::ivec4(int(std::max(in.size >> in.level, 1u)), in.samples, int(in.level), levels);
    return copyParams(p, out);
}

} // namespace

const MapKind kSpecularEnvironmentKind = {
    .shader = "ibl_specular.comp",
    .format = scene::MapFormat::RGBA16F,
    .shape = MapKind::Shape::Cube,
    .input = scene::GeneratedMap::IblSource,
    .buildsEachLevel = true, // level i: roughness i / (levels - 1)
    .writeParams = writeImageBasedLightParams,
};

const MapKind kIrradianceKind = {
    .shader = "ibl_irradiance.comp",
    .format = scene::MapFormat::RGBA16F,
    .shape = MapKind::Shape::Cube,
    .mipmapped = false,
    .input = scene::GeneratedMap::IblSource,
    .writeParams = writeImageBasedLightParams,
};

const MapKind kBrdfTableKind = {
    .shader = "brdf_table.comp",
    .format = scene::MapFormat::RGBA16F,
    .shape = MapKind::Shape::Square,
    .mipmapped = false, // looked up at exact (N.V, roughness)
    .writeParams = writeImageBasedLightParams,
};

} // namespace obscura
