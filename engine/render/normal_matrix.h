#pragma once
// The matrix that takes normals from object to eye space, as the mesh vertex shader uses it.
#include <glm/glm.hpp>

namespace obscura {

// The inverse transpose of m, times the exact power of two that puts its largest element in
// [0.5, 1) (m unchanged if it has no finite non-zero element). Every shader normalises the
// normals it takes from this matrix, and a power of two changes no normalised result (scaling
// by it is exact in float); it keeps the eye-space normals of tiny or huge transforms in the
// moderate range the fragment shader's normalisation takes (shaders/common_math.glsl,
// normalizeModerate).
glm::dmat3 normalMatrixOf(const glm::dmat3& m);

} // namespace obscura
