// The table of map kinds: the one place that lists them.
#include "render/maps/map_kind.h"

#include "util/error.h"

namespace obscura {

const MapKind& mapKindOf(scene::GeneratedMap kind) {
    switch (kind) {
    case scene::GeneratedMap::SphereMap: return kSphereMapKind;
    case scene::GeneratedMap::CubeMap: return kCubeMapKind;
    case scene::GeneratedMap::PhongMap: return kPhongMapKind;
    case scene::GeneratedMap::ContourStripes: return kContourStripesKind;
    case scene::GeneratedMap::IblSource: return kIblSourceKind;
    case scene::GeneratedMap::SpecularEnvironment: return kSpecularEnvironmentKind;
    case scene::GeneratedMap::Irradiance: return kIrradianceKind;
    case scene::GeneratedMap::BrdfTable: return kBrdfTableKind;
    case scene::GeneratedMap::RayTraced: break; // traced per pixel: no map
    }
    throw DeviceError(std::string("no map kind for \"") + scene::toString(kind) + "\"");
}

const MapKind* builtMapKindOf(const scene::TextureSource& source) {
    if (source.kind != scene::TextureSourceKind::Generated || source.generated == scene::GeneratedMap::RayTraced) return nullptr;
    return &mapKindOf(source.generated);
}

const MapKind& shadingTableKind() { return kShadingTableKind; }

} // namespace obscura
