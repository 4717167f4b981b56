#include "reference_maps.h"

#include <stdexcept>

#include "map_reference.h"

namespace obscura::gl_reference {

std::map<scene::GeneratedMap, MapImages> referenceMaps(const scene::Scene& s, const ViewSetup& view) {
    std::map<scene::GeneratedMap, MapImages> out;
    for (const auto& m : s.materials) {
        if (m.texgen && m.texgen->source.kind == scene::TextureSourceKind::RayTraced)
            throw std::invalid_argument("gl_reference::referenceMaps: \"rayTraced\" is not a map GL can be given");
        if (!m.texgen || m.texgen->source.kind != scene::TextureSourceKind::Generated) continue;
        const scene::GeneratedMap map = m.texgen->source.generated;
        if (out.count(map)) continue;
        const reference::MapReference& kind = reference::mapReferenceOf(map);
        if (!kind.images)
            throw std::invalid_argument(std::string("gl_reference::referenceMaps: \"") + scene::toString(map) + "\" " +
                                        kind.without);
        out[map] = MapImages{kind.images(s, view), kind.glSampler};
    }
    return out;
}

} // namespace obscura::gl_reference
