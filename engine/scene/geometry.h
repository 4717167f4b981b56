#pragma once
// Mesh processing done at load time: triangle lists from strips and fans, normals where
// glTF leaves them to us, and per-vertex tangents from the UV parameterisation.
#include <cstdint>
#include <vector>

#include "scene/scene.h"

namespace obscura::scene {

// glTF modes 4 (TRIANGLES), 5 (TRIANGLE_STRIP), 6 (TRIANGLE_FAN) to a triangle list.
std::vector<uint32_t> triangulate(const std::vector<uint32_t>& indices, int mode);

// Missing NORMAL (glTF): flat normals. Unshares the vertices so each face has its own.
void makeFlatNormals(Primitive& primitive);

// Replaces zero-length or unnormalisable normals by the sum of the adjacent face normals
// (the face normal where only one face uses the vertex). Returns how many were replaced.
size_t repairZeroNormals(Primitive& primitive);

// dS/du, dS/dv per vertex (Lengyel's method, summed over adjacent triangles), stored as the
// glTF tangent (xyz = dS/du direction, w = handedness sign of dS/dv). Degenerate UV triangles
// (zero UV area) contribute nothing; vertices left without a tangent get one perpendicular to
// the normal, so the tangent frame is always finite.
void computeTangents(Primitive& primitive);

} // namespace obscura::scene
