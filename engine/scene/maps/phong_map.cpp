// The Phong map as scenes name it: a sphere map of the first light's highlight
// (OBSCURA_environment.phongMap). Compute pass: engine/render/maps/phong_map.cpp.
#include "scene/maps/phong_map.h"

#include <nlohmann/json.hpp>

#include "scene/generated_map.h"

namespace obscura::scene {
namespace {

void readPhongMapSettings(const nlohmann::json& env, GeneratedMapSettings& out) {
    PhongMapSettings own;
    if (const nlohmann::json* p = readSizedObject(env, "phongMap", out)) {
        if (p->contains("shininess")) own.shininess = float((*p)["shininess"].get<double>());
        if (p->contains("specular"))
            for (int c = 0; c < 3; ++c) own.specular[c] = float((*p)["specular"][c].get<double>());
    }
    out.own = own;
}

} // namespace

const GeneratedMapScene kPhongMapScene = {
    .name = "phongMap",
    .use = MapUse::Texgen,
    .environmentField = "phongMap",
    .readSettings = readPhongMapSettings,
    .texgenModes = {TexgenMode::SphereMap, TexgenMode::SphereMap, TexgenMode::None, TexgenMode::None},
};

} // namespace obscura::scene
