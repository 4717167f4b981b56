#pragma once
// The cube's faces as directions: what the scene cube's face views are built from and what the
// map references (tools/cpu_reference/map_reference.h) sample through. shaders/cube_direction.glsl
// is its GLSL twin.
#include <glm/glm.hpp>

namespace obscura {

// Direction through face coordinate (sc, tc) in [-1, 1] of cube face `face` (+X -X +Y -Y +Z -Z),
// as the Vulkan spec's "Cube Map Face Selection" table maps it; not normalised.
glm::dvec3 cubeDirection(int face, glm::dvec2 c);

} // namespace obscura
