// The contouring stripes on the CPU (reference::contourStripeTexel): N x 1, repeated along s.
#include "map_reference.h"
#include "scene/maps/contour_stripes.h"

namespace obscura::reference {
namespace {

std::vector<scene::Image> contourStripesImages(const scene::Scene& scene, const ViewSetup&) {
    const MapTexels t = mapTexelsOf(scene, scene::GeneratedMap::ContourStripes);
    const double width = t.settings.as<scene::ContourStripesSettings>().width;
    return {
        mapImage(t.size, 1, t.format, [&](int i, int) { return glm::dvec3(contourStripeTexel(i, t.size, t.samples, width)); })};
}

} // namespace

const MapReference kContourStripesReference = {
    .images = contourStripesImages,
    .glSampler = scene::Sampler{9729, 9987, 10497, 33071}, // trilinear, repeat along s (the contract's stripes)
};

} // namespace obscura::reference
