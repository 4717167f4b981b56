// The Phong map: a sphere map of the first light's highlight (shaders/phong_map.comp; CPU
// reference reference::phongMapTexel).
#include "render/gpu_types.h"
#include "render/maps/map_kind.h"

namespace obscura {
namespace {

uint32_t writePhongMapParams(const MapBuildInputs& in, void* out) {
    gpu::PhongMapParams p{};
    for (int c = 0; c < 3; ++c) p.eyeToWorld[c] = glm::vec4(in.eyeToWorld[c], 0.0f);
    p.lightDirection = glm::vec4(in.lightDirection, 0.0f);
    if (in.environment) p.specularShininess = glm::vec4(in.environment->phongSpecular, in.environment->phongShininess);
    p.sizes = glm::ivec4(int(in.plan.size), in.plan.samples, 0, 0);
    return copyParams(p, out);
}

} // namespace

const MapKind kPhongMapKind = {
    .name = "phongMap",
    .shader = "phong_map.comp",
    .environmentField = "phongMap",
    .size = &scene::EnvironmentExtension::phongMapSize,
    .shape = MapKind::Shape::Square,
    .followsViewRotation = true,
    .followsLight = true,
    .writeParams = writePhongMapParams,
};

} // namespace obscura
