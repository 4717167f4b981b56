#pragma once
// Meshes, images and cameras made in code instead of loaded (the tests' and the bench's
// spheres, planes and texture patterns): counter-clockwise fronts, bounds set, uv and tangents
// filled in.
#include <cstdint>
#include <functional>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace obscura::scene {

// Sets the bounds of a primitive whose vertices are filled in and marks its texcoords present.
Primitive finishPrimitive(Primitive p);
// A UV sphere about the origin: `slices` around y, `stacks` from +y down; uv (i/slices, j/stacks),
// tangents along increasing u. The pole rows have no degenerate triangles.
Primitive uvSphere(float radius, int slices, int stacks);
// A grid of cells x cells quads spanning origin + [0,1] edgeU + [0,1] edgeV, normal along
// edgeU x edgeV (the front), uv (0,0) at the origin, tangents along edgeU.
Primitive gridQuad(glm::vec3 origin, glm::vec3 edgeU, glm::vec3 edgeV, int cells);

// An 8-bit RGBA image whose texel (x, y) (row 0 first) is texel(x, y).
Image rgba8Image(uint32_t width, uint32_t height, const std::function<glm::u8vec4(uint32_t x, uint32_t y)>& texel);
// The same for a float (high dynamic range) image.
Image rgba32fImage(uint32_t width, uint32_t height, const std::function<glm::vec4(uint32_t x, uint32_t y)>& texel);

// A perspective camera at `eye` looking at `target`, +y up.
Camera cameraLookingAt(glm::vec3 eye, glm::vec3 target, float yfov, float znear, float zfar);

} // namespace obscura::scene
