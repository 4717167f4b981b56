#pragma once
// GL fixed-function state for one draw, from the scene's values: lights (glLight,
// glLightModel), a material (glMaterial), texgen (glTexGen with its eye planes) and the
// texture environment. The formulas are the contract's (docs/scene-format.md, "Lighting of
// plain glTF materials" and OBSCURA_texgen), given to GL as a GL 2.1 program would.
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace obscura::gl_reference {

constexpr size_t kMaxGlLights = 8; // GL 2.1's guaranteed GL_MAX_LIGHTS

// Loads the lights under the view (the modelview a program has when it places world lights);
// the first 8 of `lights`, or the white headlight (0, 0, 1) in eye space when there is none.
void setLights(const std::vector<scene::Light>& lights, const glm::dmat4& view);

// GL's material parameters from metallic-roughness, `base` = baseColorFactor x vertex colour.
struct GlMaterial {
    glm::vec4 ambient, diffuse, specular, emission;
    float shininess;
};
GlMaterial glMaterialOf(const scene::Material& m, const glm::vec4& vertexColor);
void setMaterial(const GlMaterial& m); // glMaterial on GL_FRONT_AND_BACK
// Lighting on for lit materials (two-sided for double-sided ones), off for unlit ones and
// texture shading (whose table replaces lighting).
void setLightingFor(const scene::Material& m);

// Texgen of one material on the active texture unit. `eyePlaneModelview` is the modelview
// under which the eye planes are given (the view for "world", identity for "eye").
void setTexgen(const scene::TexgenExtension& tg, const glm::dmat4& eyePlaneModelview);
void disableTexgen();
unsigned glTexEnvMode(scene::Combine c);

} // namespace obscura::gl_reference
