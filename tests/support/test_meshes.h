#pragma once
// Meshes built in code for the differential tests (counter-clockwise fronts, bounds set).
#include "scene/scene.h"

namespace obscura::test {

// Bounds and the texcoord flag of a primitive whose vertices are filled in.
scene::Primitive finishPrimitive(scene::Primitive p);
// A UV sphere about the origin: `slices` around y, `stacks` from +y down; uv (i/slices, j/stacks).
scene::Primitive uvSphere(float radius, int slices, int stacks);
// A grid of cells x cells quads spanning origin + [0,1] edgeU + [0,1] edgeV, normal along
// edgeU x edgeV (the front), uv (0,0) at the origin.
scene::Primitive gridQuad(glm::vec3 origin, glm::vec3 edgeU, glm::vec3 edgeV, int cells);

} // namespace obscura::test
