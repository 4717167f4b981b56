#pragma once
// One kind of generated map as the render layer builds it: the kind's part in this layer (its
// compute pass), defined in the kind's own file in render/maps/ as k<Id>Kind, for each line of
// scene/generated_maps.def (DEVELOPERS.md, "Adding a kind of generated map"). MapPasses builds
// every kind through this interface alone; the texture-shading table is one more MapKind, built
// once per table of the plan rather than per kind.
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
    uint32_t size = 0;                                     // N (level 0)
    int samples = 1;                                       // samples a texel (PlannedMap::samples)
    const scene::GeneratedMapSettings* settings = nullptr; // the kind's settings in the scene (generated maps only)
    const PlannedShadingTable* table = nullptr;            // texture-shading tables only
    glm::mat3 eyeToWorld{1};                               // the current view's rotation, inverted
    glm::vec3 sunDirection{0};                             // world, unit: the analytic sky's sun
    glm::vec3 lightDirection{0};                           // eye, unit: towards the first light
    uint32_t level = 0, levels = 1;                        // the mip level built (kinds built a level at a time)
    uint32_t inputSize = 0;                                // the face size of the map it is filtered from (MapKind::input)
};

constexpr uint32_t kMaxMapParamsBytes = 128; // the guaranteed push-constant minimum

struct MapKind {
    enum class Shape { Square, Cube, Row }; // N x N, six N x N faces, N x 1
    const char* shader;                     // the compute shader in shaders/
    std::optional<scene::MapFormat> format; // a fixed texel format; unset: the environment's `format`
    Shape shape = Shape::Square;
    bool samplesEnvironment = false; // binds the environment source, compiled with ENV_SOURCE
    bool mipmapped = true;           // tables are looked up at exact (s, t): no mips
    VkSamplerAddressMode wrapU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    // The kind it is filtered from (bound at BINDING_MAP_ENVIRONMENT, all its mip levels) instead
    // of the environment; the plan builds that one first, and this one is rebuilt when it is.
    std::optional<scene::GeneratedMap> input;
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

const MapKind& mapKindOf(scene::GeneratedMap kind);
// The kind of map a texgen source samples when a compute pass builds it; null for a texture, a
// cube texture or a ray-traced source.
const MapKind* builtMapKindOf(const scene::TextureSource& source);
extern const MapKind kShadingTableKind; // shading_table.cpp

#define OBSCURA_GENERATED_MAP(Id) extern const MapKind k##Id##Kind;
#include "scene/generated_maps.def"
#undef OBSCURA_GENERATED_MAP

} // namespace obscura
