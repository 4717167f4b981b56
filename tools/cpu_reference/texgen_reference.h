#pragma once
// A CPU reference of OpenGL 2.1 texture-coordinate generation (spec section 2.12.4) in double
// precision, with exactly the guards and limits of shaders/texgen.glsl. The texgen tests
// compare the GLSL include against it; the bench reuses it. Knows nothing of Vulkan.
//
// Float32 semantics where the shader's decisions depend on them: safeNormalize takes a vector
// whose largest component is below FLT_MIN (zero or float32-denormal only) as unnormalisable,
// as shaders/common_math.glsl does, whether or not the device flushes denormals.
#include <array>

#include <glm/glm.hpp>

#include "scene/obscura_extensions.h"

namespace obscura::texgen {

using scene::TexgenMode;

struct TexgenVertex {
    glm::dvec4 objectPosition{0, 0, 0, 1}; // (xo, yo, zo, wo)
    glm::dvec4 eyePosition{0, 0, 0, 1};    // (xe, ye, ze, we) = M (xo, yo, zo, wo)
    glm::dvec3 eyeNormal{0, 0, 1};         // after the normal matrix, not yet normalised
    glm::dvec2 texcoord{0};                // TEXCOORD_0, used where a coordinate is not generated
};

struct TexgenModes {
    std::array<TexgenMode, 4> mode{}; // s, t, r, q
};

// The planes as the shader receives them: object planes for OBJECT_LINEAR, eye planes already
// multiplied by M^-1 (eyePlane below) for EYE_LINEAR; ignored by the other modes.
using TexgenPlanes = std::array<glm::dvec4, 4>;

// common_math.glsl safeNormalize: vectors whose largest |component| is below FLT_MIN (zero or
// float32 denormals only) or non-finite give `fallback`; otherwise v / |v|.
glm::dvec3 safeNormalize(glm::dvec3 v, glm::dvec3 fallback);

// n' = n / |n|; zero or unnormalisable normals: (0, 0, 1), facing the eye.
glm::dvec3 unitNormal(glm::dvec3 n);
// u = e / |e| with e = (xe, ye, ze) / we (we != 0); at the eye: (0, 0, -1).
glm::dvec3 eyeDirection(glm::dvec4 eyePosition);
// r = u - 2 n' (n'.u)
glm::dvec3 reflection(glm::dvec3 u, glm::dvec3 unitNormal);
// m = 2 sqrt(rx^2 + ry^2 + (rz+1)^2)
double sphereMapM(glm::dvec3 r);
// (s, t) = r.xy / m + 1/2; as m -> 0 (m^2 <= 1e-12): the rim point along (rx, ry), or (1, 1/2)
// when rx = ry = 0 (|rxy| <= 1e-30); clamped to [0, 1].
glm::dvec2 sphereMap(glm::dvec3 r);

// GL 2.1 2.12.4: glTexGen(GL_EYE_PLANE, p) stores p M^-1, M the modelview in force then.
// Throws std::domain_error when M is not invertible (|det M| <= 1e-300 or non-finite).
glm::dvec4 eyePlane(glm::dvec4 plane, const glm::dmat4& modelViewWhenSpecified);

// One coordinate (component 0..3 = s, t, r, q) and all four, before the texture matrix.
double generateCoordinate(TexgenMode mode, int component, const glm::dvec4& plane, const TexgenVertex& v);
glm::dvec4 generate(const TexgenModes& modes, const TexgenPlanes& planes, const TexgenVertex& v);

// texgenProject: (s/q, t/q) with |q| < 1e-20 held at +-1e-20 (sign of q, +0 and -0 positive)
// and the quotient clamped to +-1e6.
glm::dvec2 project(glm::dvec4 tc);
// texgenCubeDirection: the cube lookup direction (s,t,r)/q up to a positive factor: (s,t,r)
// negated for q < 0, kept for q >= 0.
glm::dvec3 cubeDirection(glm::dvec4 tc);

// The float32 constants the shader compares against, as doubles.
constexpr double kSphereMapM2Limit = double(1e-12f);
constexpr double kRimDirectionLimit = double(1e-30f);
constexpr double kProjectQLimit = double(1e-20f);
constexpr double kProjectClamp = double(1e6f);

} // namespace obscura::texgen
