#pragma once
// The maps Obscura builds with compute passes, computed on the CPU instead, by each kind's
// double-precision twin of its shader (reference::mapReferenceOf, tools/cpu_reference/maps/), in
// the texel format the scene asks for: what FixedFunctionGl needs (Options::generatedMaps) to draw
// a scene that samples a generated map, as a GL program would upload a map it made itself.
#include <map>

#include "gl_reference.h"

namespace obscura::gl_reference {

// Every generated map the scene's materials sample (sphereMap, cubeMap, phongMap, stripes), for
// the camera `view` (the sphere and Phong maps depend on it). Throws std::invalid_argument for
// what has no CPU twin here: an environment source other than the procedural sky (for the
// sphere and cube maps), or "rayTraced".
std::map<scene::GeneratedMap, MapImages> referenceMaps(const scene::Scene& scene, const ViewSetup& view);

} // namespace obscura::gl_reference
