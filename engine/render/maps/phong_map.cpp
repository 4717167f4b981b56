// The Phong map: a sphere map of the first light's highlight (shaders/phong_map.comp; CPU
// reference reference::phongMapTexel).
#include "render/gpu_types.h"
#include "render/maps/map_kind.h"
#include "scene/maps/phong_map.h"

namespace obscura {
namespace {

uint32_t writePhongMapParams(const MapBuildInputs& in, void* out) {
    gpu::PhongMapParams p{};
    for (int c = 0; c < 3; ++c) p.eyeToWorld[c] = glm::vec4(in.eyeToWorld[c], 0.0f);
    p.lightDirection = glm::vec4(in.lightDirection, 0.0f);
    const auto& own = in.settings->as<scene::PhongMapSettings>();
    p.specularShininess = glm::vec4(own.specular, own.shininess);
    p.sizes = glm::ivec4(int(in.size), in.samples, 0, 0);
    return copyParams(p, out);
}

} // namespace

const MapKind kPhongMapKind = {
    .shader = "phong_map.comp",
    .shape = MapKind::Shape::Square,
    .followsViewRotation = true,
    .followsLight = true,
    .writeParams = writePhongMapParams,
};

} // namespace obscura
