#include "effect_toggles.h"

#include <algorithm>
#include <sstream>

namespace obscura::view {
namespace {

using scene::GeneratedMap;
using scene::TexgenMode;
using scene::TextureSourceKind;

bool anyMaterial(const scene::Scene& s, bool (*test)(const scene::Material&)) {
    return std::any_of(s.materials.begin(), s.materials.end(), test);
}

bool usesGeneratedEnvironment(const scene::Material& m) {
    return m.texgen &&
           (m.texgen->source.generatedKind(GeneratedMap::SphereMap) || m.texgen->source.generatedKind(GeneratedMap::CubeMap));
}

// Sphere map <-> cube map for one material: the texgen modes change with the map, as a GL
// program changes glTexGen when it switches GL_SPHERE_MAP for GL_REFLECTION_MAP.
void switchEnvironmentMap(scene::TexgenExtension& tg) {
    const bool sphere = tg.source.generated == GeneratedMap::SphereMap;
    scene::sampleGeneratedMap(tg, sphere ? GeneratedMap::CubeMap : GeneratedMap::SphereMap);
}

} // namespace

EffectToggles::EffectToggles(const scene::Scene& s) {
    if (anyMaterial(s, [](const scene::Material& m) { return bool(m.baseColorTexture); }))
        toggles_.push_back({Effect::BaseColorTextures, 'T', "base colour textures"});
    if (anyMaterial(s, [](const scene::Material& m) { return m.texgen.has_value(); }))
        toggles_.push_back({Effect::Texgen, 'G', "texgen (OBSCURA_texgen)"});
    if (anyMaterial(s, [](const scene::Material& m) { return m.bump.has_value(); }))
        toggles_.push_back({Effect::Bump, 'B', "bump mapping (OBSCURA_bump)"});
    if (anyMaterial(s, [](const scene::Material& m) { return m.textureShading.has_value(); })) {
        toggles_.push_back({Effect::TextureShading, 'X', "texture shading (OBSCURA_texture_shading)"});
        toggles_.push_back({Effect::ShadingEvaluation, 'V', "texture shading evaluated per vertex/pixel"});
    }
    if (s.environment && s.environment->map(GeneratedMap::SphereMap).requested &&
        s.environment->map(GeneratedMap::CubeMap).requested && anyMaterial(s, usesGeneratedEnvironment))
        toggles_.push_back({Effect::EnvironmentMap, 'E', "environment: sphere map <-> cube map"});
    toggles_.push_back({Effect::Msaa, 'M', "MSAA 4x"});
    // Lit materials (or the glTF default material, which is lit) light per pixel or as GL does.
    const bool anyLit = s.materials.empty() || anyMaterial(s, [](const scene::Material& m) { return !m.unlit; });
    if (anyLit) toggles_.push_back({Effect::Lighting, 'O', "lighting: fragment -> gl -> pbr"});
    sceneLighting_ = defaultLightingMode(s);
}

bool EffectToggles::flip(char key) {
    for (auto& t : toggles_)
        if (t.key == key) {
            if (t.effect == Effect::Lighting) {
                t.presses = (t.presses + 1) % 3;
                t.flipped = t.presses != 0;
            } else {
                t.flipped = !t.flipped;
            }
            return true;
        }
    return false;
}

int EffectToggles::pressesOf(Effect e) const {
    for (const auto& t : toggles_)
        if (t.effect == e) return t.presses;
    return 0;
}

bool EffectToggles::isFlipped(Effect e) const {
    for (const auto& t : toggles_)
        if (t.effect == e) return t.flipped;
    return false;
}

scene::Scene EffectToggles::apply(const scene::Scene& original) const {
    scene::Scene s = original;
    for (auto& m : s.materials) {
        if (isFlipped(Effect::BaseColorTextures)) m.baseColorTexture = {};
        if (isFlipped(Effect::EnvironmentMap) && usesGeneratedEnvironment(m)) switchEnvironmentMap(*m.texgen);
        if (isFlipped(Effect::Texgen)) m.texgen.reset();
        if (isFlipped(Effect::Bump)) m.bump.reset();
        if (m.textureShading && isFlipped(Effect::ShadingEvaluation))
            m.textureShading->evaluate =
                m.textureShading->evaluate == scene::Evaluate::Vertex ? scene::Evaluate::Fragment : scene::Evaluate::Vertex;
        if (isFlipped(Effect::TextureShading)) m.textureShading.reset();
    }
    return s;
}

PlanOptions EffectToggles::planOptions(PlanOptions base) const {
    if (isFlipped(Effect::Msaa)) base.samples = base.samples > 1 ? 1 : 4;
    // Each press of the key: fragment -> gl -> pbr -> fragment, from the mode given or the scene's.
    if (const int presses = pressesOf(Effect::Lighting)) {
        LightingMode mode = base.lighting.value_or(sceneLighting_);
        for (int i = 0; i < presses; ++i)
            mode = mode == LightingMode::Fragment ? LightingMode::Gl
                   : mode == LightingMode::Gl     ? LightingMode::Pbr
                                                  : LightingMode::Fragment;
        base.lighting = mode;
    }
    return base;
}

std::string EffectToggles::describe() const {
    std::ostringstream out;
    for (const auto& t : toggles_) {
        const char* state = "";
        switch (t.effect) {
        case Effect::ShadingEvaluation: state = t.flipped ? "flipped" : "as in the scene"; break;
        case Effect::EnvironmentMap: state = t.flipped ? "swapped" : "as in the scene"; break;
        case Effect::Msaa:
        case Effect::Lighting: state = t.flipped ? (t.presses == 1 ? "next mode" : "mode after next") : "as given"; break;
        default: state = t.flipped ? "off" : "on"; break;
        }
        out << t.key << "  " << t.name << ": " << state << "\n";
    }
    return out.str();
}

} // namespace obscura::view
