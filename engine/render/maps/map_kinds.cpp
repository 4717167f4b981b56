// The render layer's loop over the table of kinds (scene/generated_maps.def).
#include "render/maps/map_kind.h"

namespace obscura {

const MapKind& mapKindOf(scene::GeneratedMap kind) {
    switch (kind) {
#define OBSCURA_GENERATED_MAP(Id)                                                                                                \
    case scene::GeneratedMap::Id:                                                                                                \
        return k##Id##Kind;
#include "scene/generated_maps.def"
#undef OBSCURA_GENERATED_MAP
    }
    return kSphereMapKind; // not reached: the switch names every kind
}

const MapKind* builtMapKindOf(const scene::TextureSource& source) {
    return source.kind == scene::TextureSourceKind::Generated ? &mapKindOf(source.generated) : nullptr;
}

} // namespace obscura
