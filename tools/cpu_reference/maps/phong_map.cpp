// The Phong map on the CPU (reference::phongMapTexel), for the first light as the view sees it.
#include "map_reference.h"
#include "render/maps/map_passes.h"
#include "scene/maps/phong_map.h"

namespace obscura::reference {
namespace {

std::vector<scene::Image> phongMapImages(const scene::Scene& scene, const ViewSetup& view) {
    const MapTexels t = mapTexelsOf(scene, scene::GeneratedMap::PhongMap);
    const auto& own = t.settings.as<scene::PhongMapSettings>();
    const glm::dvec3 light = eyeLightDirection(view, scene.lights);
    return {mapImage(t.size, t.size, t.format, [&](int i, int j) {
        return phongMapTexel(i, j, t.size, t.samples, light, glm::dvec3(own.specular), own.shininess);
    })};
}

} // namespace

const MapReference kPhongMapReference = {.images = phongMapImages};

} // namespace obscura::reference
