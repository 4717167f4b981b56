#pragma once
// OBSCURA_texture_shading as a GL program does it: the lookup table is an ordinary texture
// (computed here on the CPU, tools/cpu_reference/map_reference), and the program computes (s, t) per
// vertex from the first light and passes them with glTexCoord; GL interpolates them (Gouraud).
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace obscura::gl_reference {

// The table of docs/scene-format.md: texel (i, j), row 0 first, at s = (i + 1/2)/N,
// t = (j + 1/2)/N, RGBA32F (alpha 1).
scene::Image shadingTableImage(const scene::TextureShadingExtension& ts);

// (s, t) at an eye-space point with an eye-space normal (normalized here; zero: (0, 0, 1)) for
// the first light (eye space: directional `w = 0` towards the light, or a position), as
// shaders/lighting.glsl's textureShadingCoordinates: s = N.L, Phong t = V.R (0 where N.L <= 0),
// Seeliger t = N.V, both clamped to [0, 1].
glm::vec2 textureShadingCoordinates(const glm::dvec3& P, const glm::dvec3& normal, const glm::dvec4& firstLight,
                                    scene::ShadingModel model);

// The first light in eye space (the headlight (0, 0, 1, 0) when the scene has none).
glm::dvec4 firstLightInEye(const std::vector<scene::Light>& lights, const glm::dmat4& view);

} // namespace obscura::gl_reference
