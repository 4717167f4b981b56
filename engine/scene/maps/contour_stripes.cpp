// The contouring stripes as scenes name them (OBSCURA_environment.stripes): N x 1, white with one
// black stripe, looked up by a linear texgen the material gives. Compute pass:
// engine/render/maps/contour_stripes.cpp.
#include "scene/maps/contour_stripes.h"

#include <nlohmann/json.hpp>

#include "scene/generated_map.h"

namespace obscura::scene {
namespace {

void readContourStripesSettings(const nlohmann::json& env, GeneratedMapSettings& out) {
    ContourStripesSettings own;
    if (const nlohmann::json* s = readSizedObject(env, "stripes", out))
        if (s->contains("width")) own.width = float((*s)["width"].get<double>());
    out.own = own;
}

} // namespace

const GeneratedMapScene kContourStripesScene = {
    .name = "stripes",
    .use = MapUse::Texgen,
    .environmentField = "stripes",
    .readSettings = readContourStripesSettings,
    .texgenModes = {TexgenMode::ObjectLinear, TexgenMode::None, TexgenMode::None, TexgenMode::None},
};

} // namespace obscura::scene
