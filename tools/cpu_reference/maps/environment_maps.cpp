// The sphere map and the cube map of the procedural sky on the CPU (reference::sphereMapTexel,
// reference::cubeMapTexel), and the image-based light's source cube, which GL is never given.
#include "map_reference.h"

namespace obscura::reference {
namespace {

std::vector<scene::Image> sphereMapImages(const scene::Scene& scene, const ViewSetup& view) {
    requireProceduralSky(scene, scene::GeneratedMap::SphereMap);
    const MapTexels t = mapTexelsOf(scene, scene::GeneratedMap::SphereMap);
    const glm::dmat3 eyeToWorld = glm::transpose(glm::dmat3(view.view)); // r_world = R_view^-1 r_eye
    return {mapImage(t.size, t.size, t.format,
                     [&](int i, int j) { return sphereMapTexel(i, j, t.size, t.samples, eyeToWorld, t.sun); })};
}

std::vector<scene::Image> cubeMapImages(const scene::Scene& scene, const ViewSetup&) {
    requireProceduralSky(scene, scene::GeneratedMap::CubeMap);
    const MapTexels t = mapTexelsOf(scene, scene::GeneratedMap::CubeMap);
    std::vector<scene::Image> faces;
    for (int f = 0; f < 6; ++f)
        faces.push_back(
            mapImage(t.size, t.size, t.format, [&](int i, int j) { return cubeMapTexel(f, i, j, t.size, t.samples, t.sun); }));
    return faces;
}

} // namespace

const MapReference kSphereMapReference = {.images = sphereMapImages};
const MapReference kCubeMapReference = {.images = cubeMapImages};
const MapReference kIblSourceReference = {.without = "belongs to the pbr lighting mode, which GL does not draw"};

} // namespace obscura::reference
