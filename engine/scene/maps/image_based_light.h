#pragma once
// The pbr lighting mode's image-based light as OBSCURA_environment.imageBasedLight configures it
// (docs/scene-format.md, "pbr"): one object for its four kinds (scene/maps/image_based_light.cpp).
#include "scene/obscura_extensions.h"

namespace obscura::scene {

struct ImageBasedLightSettings {
    int sourceSize = 128;    // the environment cube the others are filtered from (mipmapped)
    int specularSize = 128;  // the GGX-prefiltered cube, one mip level per roughness step
    int irradianceSize = 32; // the diffuse irradiance cube
    int brdfTableSize = 64;  // the split-sum table over (N.V, roughness)
    int samples = 64;        // importance samples per texel of the specular and irradiance maps
    int brdfSamples = 256;   // importance samples per texel of the BRDF table
};

// The four kinds' settings in `env` from `settings`, as a scene's imageBasedLight object would
// give them (a scene made in code).
void setImageBasedLight(EnvironmentExtension& env, const ImageBasedLightSettings& settings);

} // namespace obscura::scene
