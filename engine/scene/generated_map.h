#pragma once
// A kind of generated map (a map a compute pass builds) as scenes name and configure it: the
// scene layer's part of the kind. The kinds are the lines of scene/generated_maps.def; each
// kind's part here is a GeneratedMapScene defined in its own file in scene/maps/.
#include <any>
#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "scene/texgen_mode.h"

namespace obscura::scene {

enum class GeneratedMap {
#define OBSCURA_GENERATED_MAP(Id) Id,
#include "scene/generated_maps.def"
#undef OBSCURA_GENERATED_MAP
};
constexpr size_t kGeneratedMapCount = 0
#define OBSCURA_GENERATED_MAP(Id) +1
#include "scene/generated_maps.def"
#undef OBSCURA_GENERATED_MAP
    ;

// One kind's settings in a scene: what OBSCURA_environment says of it (docs/scene-format.md), or
// the kind's defaults.
struct GeneratedMapSettings {
    bool requested = false; // the scene gives the kind's object (the pbr mode's maps: always, their defaults)
    int size = 0;           // N: N x N, six N x N faces, or N x 1
    int samples = 0;        // samples a texel; 0: OBSCURA_environment's `samples` (k x k supersamples)
    std::any own;           // the kind's own settings type (scene/maps/phong_map.h, ...), or empty
    template <class Own> const Own& as() const { return std::any_cast<const Own&>(own); }
};

// Who asks for a kind: a material's OBSCURA_texgen source, or the pbr lighting mode.
enum class MapUse { Texgen, PbrLighting };

struct GeneratedMapScene {
    const char* name; // OBSCURA_texgen's source.generated, and the map's name in plans and dumps
    MapUse use;
    const char* environmentField; // the object of OBSCURA_environment that holds its settings
    // Reads the kind's settings from the OBSCURA_environment object (checked against its schema
    // already; an empty object gives the defaults), setting `own` always.
    void (*readSettings)(const nlohmann::json& environment, GeneratedMapSettings& out);
    // The texgen that looks it up as GL does (s, t, r, q): a sphere map's SPHERE_MAP on s and t,
    // a cube map's REFLECTION_MAP on s, t and r. All None for the maps no texgen samples.
    std::array<TexgenMode, 4> texgenModes;
};

#define OBSCURA_GENERATED_MAP(Id) extern const GeneratedMapScene k##Id##Scene;
#include "scene/generated_maps.def"
#undef OBSCURA_GENERATED_MAP

const GeneratedMapScene& sceneKindOf(GeneratedMap kind);
const char* toString(GeneratedMap kind);
// A name OBSCURA_texgen's source.generated may give (the kinds of MapUse::Texgen).
std::optional<GeneratedMap> generatedMapFromString(const std::string& name);
// Every kind's settings read from an OBSCURA_environment object, indexed by GeneratedMap; an
// empty object gives every kind's defaults.
std::array<GeneratedMapSettings, kGeneratedMapCount> readGeneratedMapSettings(const nlohmann::json& environment);
std::array<GeneratedMapSettings, kGeneratedMapCount> defaultGeneratedMapSettings();

// readSettings' common step for a kind with an object of its own holding `size` (default 256):
// marks it requested and reads the size; returns the object, or null where the scene has none.
const nlohmann::json* readSizedObject(const nlohmann::json& environment, const char* field, GeneratedMapSettings& out);

} // namespace obscura::scene
