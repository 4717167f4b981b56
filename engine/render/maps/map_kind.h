#pragma once
// One kind of generated map: what the engine needs to know to build it, in one struct, so a
// new kind is its own file (its MapKind, beside its compute shader in shaders/, its push-constant
// struct in shaders/shader_interface.h and its CPU reference in
// tools/cpu_reference/map_reference.h) plus one line in map_kinds.cpp. MapPasses builds every
// kind through this interface alone.
#include <cstdint>
#include <cstring>
#include <optional>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "render/render_plan.h"
#include "scene/scene.h"
#include "vk/shader_compiler.h"

namespace obscura {

// What a map's parameters may be computed from, at build time.
struct MapBuildInputs {
    const PlannedMap& plan;
    const PlannedShadingTable* table = nullptr;               // texture-shading tables only
    const scene::EnvironmentExtension* environment = nullptr; // the scene's OBSCURA_environment
    glm::mat3 eyeToWorld{1};                                  // the current view's rotation, inverted
    glm::vec3 sunDirection{0};                                // world, unit: the analytic sky's sun
    glm::vec3 lightDirection{0};                              // eye, unit: towards the first light
    uint32_t level = 0, levels = 1;                           // the mip level built (kinds built a level at a time)
    uint32_t inputSize = 0;                                   // the face size of the map it samples (samplesInput)
};

constexpr uint32_t kMaxMapParamsBytes = 128; // the guaranteed push-constant minimum

struct MapKind {
    enum class Shape { Square, Cube, Row }; // N x N, six N x N faces, N x 1
    const char* name;
    const char* shader; // the compute shader in shaders/
    // Its size: the field of OBSCURA_environment (docs/scene-format.md) and where the loader keeps it.
    const char* environmentField = nullptr;
    int scene::EnvironmentExtension::*size = nullptr;
    std::optional<scene::MapFormat> format; // a fixed texel format; unset: the environment's `format`
    Shape shape = Shape::Square;
    bool samplesEnvironment = false; // binds the environment source, compiled with ENV_SOURCE
    bool mipmapped = true;           // tables are looked up at exact (s, t): no mips
    VkSamplerAddressMode wrapU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    // Samples the map PlannedMap::input names (bound at BINDING_MAP_ENVIRONMENT, all its mip
    // levels) instead of the environment; rebuilt when that map is.
    bool samplesInput = false;
    // Each mip level is written by its own dispatch (writeParams sees MapBuildInputs::level), not
    // downsampled from level 0.
    bool buildsEachLevel = false;
    bool followsViewRotation = false;        // rebuilt when the camera turns
    bool followsLight = false;               // rebuilt when the first light moves
    uint32_t localSizeX = 8, localSizeY = 8; // the shader's workgroup size
    // Extra defines of the kind's shader (beyond MAP_FORMAT and ENV_SOURCE); may be null.
    void (*addDefines)(const MapBuildInputs& in, ShaderDefines& defines) = nullptr;
    // Writes the kind's push-constant struct (shader_interface.h) to `out`; returns its size.
    uint32_t (*writeParams)(const MapBuildInputs& in, void* out) = nullptr;
};

// writeParams' last step: the kind's struct copied out, its size returned.
template <class Params> uint32_t copyParams(const Params& params, void* out) {
    static_assert(sizeof(Params) <= kMaxMapParamsBytes, "push constants must fit the 128-byte minimum");
    std::memcpy(out, &params, sizeof(Params));
    return sizeof(Params);
}

// The kinds of scene::GeneratedMap that are maps (not RayTraced), and the texture-shading table.
const MapKind& mapKindOf(scene::GeneratedMap kind);
// The kind of map a texgen source samples when a compute pass builds it; null for a texture, a
// cube texture or a ray-traced source.
const MapKind* builtMapKindOf(const scene::TextureSource& source);
const MapKind& shadingTableKind();

// Each kind's entry, defined in its own file (environment_maps.cpp, phong_map.cpp, ...), listed in map_kinds.cpp.
extern const MapKind kSphereMapKind, kCubeMapKind, kPhongMapKind, kContourStripesKind, kShadingTableKind;
extern const MapKind kIblSourceKind, kSpecularEnvironmentKind, kIrradianceKind, kBrdfTableKind; // image_based_light.cpp

} // namespace obscura
