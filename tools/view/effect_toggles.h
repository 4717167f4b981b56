#pragma once
// Switches for the effects a scene uses, applied to a copy of the scene (the engine is not
// told anything): the viewer rebuilds the render plan and the renderer from the edited copy,
// so every toggle exercises the same planning path as a scene file that says the same.
#include <string>
#include <vector>

#include "render/render_plan.h"
#include "scene/scene.h"

namespace obscura::view {

enum class Effect {
    BaseColorTextures, // off: materials drop baseColorTexture
    Texgen,            // off: materials drop OBSCURA_texgen
    Bump,              // off: materials drop OBSCURA_bump
    TextureShading,    // off: materials drop OBSCURA_texture_shading
    ShadingEvaluation, // flips OBSCURA_texture_shading evaluate vertex <-> fragment
    EnvironmentMap,    // flips generated sphereMap <-> cubeMap (when the environment defines both)
    Msaa,              // 1x <-> 4x (a plan option)
    Lighting,          // lighting mode fragment -> gl -> pbr -> fragment (a plan option)
};

struct EffectToggle {
    Effect effect;
    char key; // the letter that flips it
    std::string name;
    bool flipped = false; // false: as the scene file says
    int presses = 0;      // Lighting: steps through the three modes, modulo 3
};

class EffectToggles {
public:
    // Lists only the toggles that change something in this scene.
    explicit EffectToggles(const scene::Scene& scene);
    const std::vector<EffectToggle>& toggles() const { return toggles_; }
    // Flips the toggle bound to `key` (an upper-case letter); false if none is.
    bool flip(char key);
    // The scene with every flipped toggle applied, and the plan options to build it with.
    scene::Scene apply(const scene::Scene& original) const;
    PlanOptions planOptions(PlanOptions base) const;
    // One line per toggle: key, name, state.
    std::string describe() const;

private:
    bool isFlipped(Effect e) const;
    int pressesOf(Effect e) const;
    std::vector<EffectToggle> toggles_;
    LightingMode sceneLighting_ = LightingMode::Fragment; // the scene's default mode
};

} // namespace obscura::view
