// The scene layer's loop over the table of kinds (scene/generated_maps.def).
#include "scene/generated_map.h"

#include <nlohmann/json.hpp>

namespace obscura::scene {

const GeneratedMapScene& sceneKindOf(GeneratedMap kind) {
    switch (kind) {
#define OBSCURA_GENERATED_MAP(Id)                                                                                                \
    case GeneratedMap::Id:                                                                                                       \
        return k##Id##Scene;
#include "scene/generated_maps.def"
#undef OBSCURA_GENERATED_MAP
    }
    return kSphereMapScene; // not reached: the switch names every kind
}

const char* toString(GeneratedMap kind) { return sceneKindOf(kind).name; }

std::optional<GeneratedMap> generatedMapFromString(const std::string& name) {
    for (size_t i = 0; i < kGeneratedMapCount; ++i) {
        const GeneratedMapScene& kind = sceneKindOf(GeneratedMap(i));
        if (kind.use == MapUse::Texgen && name == kind.name) return GeneratedMap(i);
    }
    return std::nullopt;
}

std::array<GeneratedMapSettings, kGeneratedMapCount> readGeneratedMapSettings(const nlohmann::json& environment) {
    std::array<GeneratedMapSettings, kGeneratedMapCount> settings;
    for (size_t i = 0; i < kGeneratedMapCount; ++i) sceneKindOf(GeneratedMap(i)).readSettings(environment, settings[i]);
    return settings;
}

std::array<GeneratedMapSettings, kGeneratedMapCount> defaultGeneratedMapSettings() {
    return readGeneratedMapSettings(nlohmann::json::object());
}

const nlohmann::json* readSizedObject(const nlohmann::json& environment, const char* field, GeneratedMapSettings& out) {
    if (!environment.contains(field)) return nullptr;
    const nlohmann::json& object = environment[field];
    out.requested = true;
    out.size = object.contains("size") ? int(object["size"].get<double>()) : 256;
    return &object;
}

} // namespace obscura::scene
