// The contouring stripe texture: N x 1, white with one black stripe, repeated
// (shaders/contour_stripes.comp; CPU reference reference::contourStripeTexel).
#include "render/gpu_types.h"
#include "render/maps/map_kind.h"
#include "scene/maps/contour_stripes.h"

namespace obscura {
namespace {

uint32_t writeContourStripesParams(const MapBuildInputs& in, void* out) {
    gpu::ContourStripesParams p{};
    p.stripeWidth = glm::vec4(in.settings->as<scene::ContourStripesSettings>().width, 0.0f, 0.0f, 0.0f);
    p.sizes = glm::ivec4(int(in.size), in.samples, 0, 0);
    return copyParams(p, out);
}

} // namespace

const MapKind kContourStripesKind = {
    .shader = "contour_stripes.comp",
    .format = scene::MapFormat::RGBA8, // black and white: 8 bits are exact
    .shape = MapKind::Shape::Row,
    .wrapU = VK_SAMPLER_ADDRESS_MODE_REPEAT, // contours repeat along s
    .localSizeX = 64,
    .localSizeY = 1,
    .writeParams = writeContourStripesParams,
};

} // namespace obscura
