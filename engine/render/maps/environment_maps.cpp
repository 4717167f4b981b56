// Sphere map and cube map from the environment (shaders/sphere_map.comp, shaders/cube_map.comp;
// CPU references reference::sphereMapTexel and reference::cubeMapTexel), and the same cube as the
// source the pbr mode's image-based light is filtered from (image_based_light.cpp).
#include "render/gpu_types.h"
#include "render/maps/map_kind.h"

namespace obscura {
namespace {

uint32_t writeEnvironmentParams(const MapBuildInputs& in, void* out) {
    gpu::EnvironmentMapParams p{};
    for (int c = 0; c < 3; ++c) p.eyeToWorld[c] = glm::vec4(in.eyeToWorld[c], 0.0f);
    p.sunDirection = glm::vec4(in.sunDirection, 0.0f);
    p.sizes = glm::ivec4(int(in.size), in.samples, 0, 0);
    return copyParams(p, out);
}

} // namespace

const MapKind kSphereMapKind = {
    .shader = "sphere_map.comp",
    .shape = MapKind::Shape::Square,
    .samplesEnvironment = true,
    .followsViewRotation = true, // a sphere map is built for the camera's rotation, as in GL
    .writeParams = writeEnvironmentParams,
};

const MapKind kCubeMapKind = {
    .shader = "cube_map.comp",
    .shape = MapKind::Shape::Cube,
    .samplesEnvironment = true,
    .writeParams = writeEnvironmentParams, // world-fixed: eyeToWorld unused
};

// The image-based light's source: the environment as a cube with its mip chain (downsampled by
// the mip pass), which ibl_specular.comp and ibl_irradiance.comp read at the level of each
// sample's solid angle. Always RGBA16F: the sky's sun (10) does not fit an 8-bit texel.
const MapKind kIblSourceKind = {
    .shader = "cube_map.comp",
    .format = scene::MapFormat::RGBA16F,
    .shape = MapKind::Shape::Cube,
    .samplesEnvironment = true,
    .writeParams = writeEnvironmentParams,
};

} // namespace obscura
