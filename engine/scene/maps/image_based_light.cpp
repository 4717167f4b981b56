// The pbr lighting mode's image-based light as scenes configure it
// (OBSCURA_environment.imageBasedLight, docs/scene-format.md "pbr"): the source cube, the
// GGX-prefiltered specular cube, the irradiance cube and the BRDF table, each with its defaults.
// No texgen samples them; the planner asks for them for pbr materials. Compute passes:
// engine/render/maps/image_based_light.cpp and environment_maps.cpp.
#include "scene/maps/image_based_light.h"

#include <nlohmann/json.hpp>

namespace obscura::scene {
namespace {

ImageBasedLightSettings readImageBasedLight(const nlohmann::json& env) {
    ImageBasedLightSettings s;
    if (!env.contains("imageBasedLight")) return s;
    const nlohmann::json& ibl = env["imageBasedLight"];
    auto field = [&](const char* key, int& out) {
        if (ibl.contains(key)) out = int(ibl[key].get<double>());
    };
    field("sourceSize", s.sourceSize);
    field("specularSize", s.specularSize);
    field("irradianceSize", s.irradianceSize);
    field("brdfTableSize", s.brdfTableSize);
    field("samples", s.samples);
    field("brdfSamples", s.brdfSamples);
    return s;
}

// The pbr mode always has its maps: requested, with the scene's settings or the defaults.
GeneratedMapSettings imageBasedLightMap(int size, int samples) { return {true, size, samples, {}}; }

// The source cube is supersampled 4 x 4 a texel, so the sky's sun disc (2 degrees, a few texels
// wide) keeps its energy to a few percent.
GeneratedMapSettings sourceOf(const ImageBasedLightSettings& s) { return imageBasedLightMap(s.sourceSize, 4); }
GeneratedMapSettings specularOf(const ImageBasedLightSettings& s) { return imageBasedLightMap(s.specularSize, s.samples); }
GeneratedMapSettings irradianceOf(const ImageBasedLightSettings& s) { return imageBasedLightMap(s.irradianceSize, s.samples); }
GeneratedMapSettings brdfTableOf(const ImageBasedLightSettings& s) { return imageBasedLightMap(s.brdfTableSize, s.brdfSamples); }

} // namespace

void setImageBasedLight(EnvironmentExtension& env, const ImageBasedLightSettings& settings) {
    env.map(GeneratedMap::IblSource) = sourceOf(settings);
    env.map(GeneratedMap::SpecularEnvironment) = specularOf(settings);
    env.map(GeneratedMap::Irradiance) = irradianceOf(settings);
    env.map(GeneratedMap::BrdfTable) = brdfTableOf(settings);
}

const GeneratedMapScene kIblSourceScene = {
    .name = "iblSource",
    .use = MapUse::PbrLighting,
    .environmentField = "imageBasedLight",
    .readSettings = [](const nlohmann::json& env, GeneratedMapSettings& out) { out = sourceOf(readImageBasedLight(env)); },
    .texgenModes = {},
};

const GeneratedMapScene kSpecularEnvironmentScene = {
    .name = "specularEnvironment",
    .use = MapUse::PbrLighting,
    .environmentField = "imageBasedLight",
    .readSettings = [](const nlohmann::json& env, GeneratedMapSettings& out) { out = specularOf(readImageBasedLight(env)); },
    .texgenModes = {},
};

const GeneratedMapScene kIrradianceScene = {
    .name = "irradiance",
    .use = MapUse::PbrLighting,
    .environmentField = "imageBasedLight",
    .readSettings = [](const nlohmann::json& env, GeneratedMapSettings& out) { out = irradianceOf(readImageBasedLight(env)); },
    .texgenModes = {},
};

const GeneratedMapScene kBrdfTableScene = {
    .name = "brdfTable",
    .use = MapUse::PbrLighting,
    .environmentField = "imageBasedLight",
    .readSettings = [](const nlohmann::json& env, GeneratedMapSettings& out) { out = brdfTableOf(readImageBasedLight(env)); },
    .texgenModes = {},
};

} // namespace obscura::scene
