// The sphere map and the cube map of the environment as scenes name them (OBSCURA_environment's
// sphereMap and cubeMap), and the cube the pbr mode's image-based light is filtered from.
// Compute passes: engine/render/maps/environment_maps.cpp.
#include <nlohmann/json.hpp>

#include "scene/generated_map.h"

namespace obscura::scene {

const GeneratedMapScene kSphereMapScene = {
    .name = "sphereMap",
    .use = MapUse::Texgen,
    .environmentField = "sphereMap",
    .readSettings = [](const nlohmann::json& env, GeneratedMapSettings& out) { readSizedObject(env, "sphereMap", out); },
    .texgenModes = {TexgenMode::SphereMap, TexgenMode::SphereMap, TexgenMode::None, TexgenMode::None},
};

const GeneratedMapScene kCubeMapScene = {
    .name = "cubeMap",
    .use = MapUse::Texgen,
    .environmentField = "cubeMap",
    .readSettings = [](const nlohmann::json& env, GeneratedMapSettings& out) { readSizedObject(env, "cubeMap", out); },
    .texgenModes = {TexgenMode::ReflectionMap, TexgenMode::ReflectionMap, TexgenMode::ReflectionMap, TexgenMode::None},
};

} // namespace obscura::scene
